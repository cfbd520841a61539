#pragma once
/// @file
/// A strict reader for CSV files of text fields with a header line (RFC 4180
/// quoting: a field in double quotes may hold commas, and "" is one quote).
/// Numbers are read from a field by name when asked for, so that every
/// error names the file, the line, the column and the text.
#include <cstddef>
#include <fstream>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <hevsim/core/error.hpp>
#include <hevsim/io/csv.hpp>

namespace hevsim::io {

/// A CSV file of text fields: its header names and rows of fields.
struct text_table {
  std::string path;  ///< the file, or the display name given for a stream
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line_of_row;  ///< 1-based file line where each row starts

  /// Index of column `name`, or -1.
  [[nodiscard]] int column(const std::string& name) const noexcept {
    for (std::size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return static_cast<int>(j);
    return -1;
  }
  /// Index of column `name`. @throws data_error naming the file if there is none.
  [[nodiscard]] std::size_t require_column(const std::string& name) const {
    const int j = column(name);
    if (j < 0) throw data_error(hevsim::detail::concat(path, ": no column '", name, "'"));
    return static_cast<std::size_t>(j);
  }
};

/// One row of a text_table, read field by field with errors that say where.
class text_row {
 public:
  text_row(const text_table& t, std::size_t i) : t_(t), i_(i) {}

  [[nodiscard]] std::size_t line() const noexcept { return t_.line_of_row[i_]; }
  /// The field of column `name` as written (trimmed); empty if blank.
  [[nodiscard]] const std::string& text(const std::string& name) const { return t_.rows[i_][t_.require_column(name)]; }
  /// The field as a finite number. @throws data_error if blank or not a number.
  [[nodiscard]] double number(const std::string& name) const {
    const std::optional<double> v = optional_number(name);
    if (!v) throw error(name, "is blank");
    return *v;
  }
  /// The field as a finite number, or nothing if blank. @throws data_error if not a number.
  [[nodiscard]] std::optional<double> optional_number(const std::string& name) const {
    const std::string& s = text(name);
    if (s.empty()) return std::nullopt;
    double v = 0.0;
    if (!detail::parse_finite(s, v)) throw error(name, "is not a finite number");
    return v;
  }
  /// A data_error naming the file, line, column and field text: "`what`".
  [[nodiscard]] data_error error(const std::string& name, const std::string& what) const {
    return data_error(hevsim::detail::concat(t_.path, ": line ", line(), ": column '", name, "' (",
                                             detail::quoted(t_.rows[i_][t_.require_column(name)]), ") ", what));
  }

 private:
  const text_table& t_;
  std::size_t i_;
};

/// Reads CSV text whose first line is a header; `source` names the text in
/// messages. A quoted field may span lines. Blank lines are skipped.
/// @throws data_error if the text is empty, a header name is empty or
/// repeated, a quote is not closed, text follows a closing quote, or a row
/// has another number of fields than the header (naming the source and line).
[[nodiscard]] inline text_table read_text_csv(std::istream& in, const std::string& source) {
  using hevsim::detail::concat;
  text_table t;
  t.path = source;
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (detail::trim(line).empty()) continue;
    const std::size_t first_line = line_no;
    std::vector<std::string> fields;
    std::string cur;
    bool quoted = false, was_quoted = false;
    for (std::size_t i = 0;; ++i) {
      if (i == line.size()) {
        if (!quoted) break;
        // A quoted field goes on to the next line.
        if (!std::getline(in, line))
          throw data_error(concat(source, ": line ", first_line, ": a quoted field is not closed"));
        ++line_no;
        cur += '\n';
        i = static_cast<std::size_t>(-1);
        continue;
      }
      const char ch = line[i];
      if (quoted) {
        if (ch != '"') cur += ch;
        else if (i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
        else quoted = false;
      } else if (ch == '"' && detail::trim(cur).empty() && !was_quoted) {
        quoted = was_quoted = true;
        cur.clear();
      } else if (ch == ',') {
        fields.push_back(was_quoted ? cur : detail::trim(cur));
        cur.clear();
        was_quoted = false;
      } else if (was_quoted && ch != ' ' && ch != '\t' && ch != '\r') {
        throw data_error(concat(source, ": line ", line_no, ": text after a closing quote (",
                                detail::quoted(line.substr(i)), ")"));
      } else if (!was_quoted) {
        cur += ch;
      }
    }
    fields.push_back(was_quoted ? cur : detail::trim(cur));
    if (!have_header) {
      for (std::size_t j = 0; j < fields.size(); ++j) {
        if (fields[j].empty()) throw data_error(concat(source, ": line ", first_line, ": header column ", j + 1, " is empty"));
        for (std::size_t k = 0; k < j; ++k)
          if (fields[k] == fields[j])
            throw data_error(concat(source, ": line ", first_line, ": header column '", fields[j], "' is repeated"));
      }
      t.header = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != t.header.size())
      throw data_error(concat(source, ": line ", first_line, ": ", fields.size(), " fields, the header has ",
                              t.header.size()));
    t.rows.push_back(std::move(fields));
    t.line_of_row.push_back(first_line);
  }
  if (!have_header) throw data_error(concat(source, ": no header line (the file is empty)"));
  return t;
}

/// Reads a CSV file of text fields (see the stream overload).
/// @throws data_error if the file cannot be opened or is malformed.
[[nodiscard]] inline text_table read_text_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw data_error(hevsim::detail::concat(path, ": cannot open"));
  reject_utf8_bom(f, path);
  return read_text_csv(f, path);
}

}  // namespace hevsim::io
