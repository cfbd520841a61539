#pragma once
/// @file
/// A strict CSV reader for numeric tables with a header line: every error
/// names the file, the line and the offending text.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <string>
#include <vector>

#include <hevsim/core/error.hpp>

namespace hevsim::io {

/// Throws if a file just opened as `f` starts with a UTF-8 byte-order mark
/// (bytes EF BB BF), which every loader refuses rather than reading it as
/// part of the first header name or JSON token; otherwise leaves `f` at the
/// start. Every path overload of the loaders calls it.
/// @throws data_error "PATH: starts with a UTF-8 byte-order mark ...".
inline void reject_utf8_bom(std::istream& f, const std::string& path) {
  char b[3] = {};
  f.read(b, 3);
  if (f.gcount() == 3 && b[0] == '\xEF' && b[1] == '\xBB' && b[2] == '\xBF')
    throw data_error(hevsim::detail::concat(
        path, ": starts with a UTF-8 byte-order mark (bytes EF BB BF); save it as UTF-8 without a BOM"));
  f.clear();
  f.seekg(0);
}

/// A numeric CSV file: its header names and rows of finite numbers.
struct csv_table {
  std::string path;  ///< the file, or the display name given for a stream
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> line_of_row;  ///< 1-based file line of each row
  std::size_t header_line = 0;           ///< 1-based file line of the header

  /// Index of column `name`, or -1.
  [[nodiscard]] int column(const std::string& name) const noexcept {
    for (std::size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return static_cast<int>(j);
    return -1;
  }
};

namespace detail {
inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(trim(cur));
  return out;
}
/// Offending text for a message, quoted and cut short: a damaged file can
/// hold a "field" of megabytes.
inline std::string quoted(const std::string& text) {
  constexpr std::size_t max_chars = 40;
  return text.size() <= max_chars ? "'" + text + "'" : "'" + text.substr(0, max_chars) + "...'";
}
/// The field as a finite number, or false.
inline bool parse_finite(const std::string& txt, double& v) {
  if (txt.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(txt.c_str(), &end);
  return end == txt.c_str() + txt.size() && errno != ERANGE && std::isfinite(v);
}
}  // namespace detail

/// Reads CSV text whose first non-comment line is a header; `source` names
/// the text in messages (a file path, or any display name). Lines that
/// start with '#' are comments; blank lines are skipped.
/// @throws data_error if the text is empty, the header has an empty or
/// duplicated name or is a row of numbers (no header), a row has a
/// different number of fields than the header, or a field is not a finite
/// number (naming the source, line, column and the text).
[[nodiscard]] inline csv_table read_csv(std::istream& in, const std::string& source) {
  using hevsim::detail::concat;
  csv_table t;
  t.path = source;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string s = detail::trim(line);
    if (s.empty() || s[0] == '#') continue;
    auto fields = detail::split(s);
    if (t.header.empty()) {
      bool all_numbers = true;
      for (const std::string& f : fields) {
        double ignored = 0.0;
        all_numbers = all_numbers && detail::parse_finite(f, ignored);
      }
      if (all_numbers)
        throw data_error(concat(source, ": line ", n, ": header missing: the first line holds numbers ",
                                detail::quoted(s), ", not column names"));
      for (std::size_t j = 0; j < fields.size(); ++j) {
        if (fields[j].empty())
          throw data_error(concat(source, ": line ", n, ": header column ", j + 1, " is empty"));
        for (std::size_t q = 0; q < j; ++q)
          if (fields[q] == fields[j])
            throw data_error(concat(source, ": line ", n, ": header column ", detail::quoted(fields[j]), " repeated"));
      }
      t.header = std::move(fields);
      t.header_line = n;
      continue;
    }
    if (fields.size() != t.header.size())
      throw data_error(concat(source, ": line ", n, ": ", fields.size(), " fields, header has ", t.header.size()));
    std::vector<double> row(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j)
      if (!detail::parse_finite(fields[j], row[j]))
        throw data_error(concat(source, ": line ", n, ": column '", t.header[j], "': not a finite number: ",
                                detail::quoted(fields[j])));
    t.rows.push_back(std::move(row));
    t.line_of_row.push_back(n);
  }
  if (t.header.empty()) throw data_error(concat(source, ": empty file (no header)"));
  return t;
}

/// Reads a CSV file (see the stream overload for the format).
/// @throws data_error if the file cannot be opened, or as the stream overload.
[[nodiscard]] inline csv_table read_csv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw data_error(hevsim::detail::concat(path, ": cannot open file"));
  reject_utf8_bom(f, path);
  return read_csv(f, path);
}

}  // namespace hevsim::io
