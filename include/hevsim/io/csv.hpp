#pragma once
/// @file
/// A strict CSV reader for numeric tables with a header line: every error
/// names the file, the line and the offending text.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <hevsim/core/error.hpp>

namespace hevsim::io {

/// A numeric CSV file: its header names and rows of finite numbers.
struct csv_table {
  std::string path;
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
}  // namespace detail

/// Reads a CSV file whose first non-comment line is a header. Lines that
/// start with '#' are comments; blank lines are skipped.
/// @throws data_error if the file cannot be read, is empty, has an empty or
/// duplicated header name, a row with a different number of fields than the
/// header, or a field that is not a finite number (naming file, line, column
/// and the text).
[[nodiscard]] inline csv_table read_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw data_error(hevsim::detail::concat(path, ": cannot open file"));
  csv_table t;
  t.path = path;
  std::string line;
  std::size_t n = 0;
  while (std::getline(f, line)) {
    ++n;
    const std::string s = detail::trim(line);
    if (s.empty() || s[0] == '#') continue;
    auto fields = detail::split(s);
    if (t.header.empty()) {
      for (std::size_t j = 0; j < fields.size(); ++j) {
        if (fields[j].empty())
          throw data_error(hevsim::detail::concat(path, ": line ", n, ": header column ", j + 1, " is empty"));
        for (std::size_t q = 0; q < j; ++q)
          if (fields[q] == fields[j])
            throw data_error(hevsim::detail::concat(path, ": line ", n, ": header column '", fields[j], "' repeated"));
      }
      t.header = std::move(fields);
      t.header_line = n;
      continue;
    }
    if (fields.size() != t.header.size())
      throw data_error(hevsim::detail::concat(path, ": line ", n, ": ", fields.size(), " fields, header has ",
                                              t.header.size()));
    std::vector<double> row(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const std::string& txt = fields[j];
      char* end = nullptr;
      errno = 0;
      const double v = txt.empty() ? NAN : std::strtod(txt.c_str(), &end);
      if (txt.empty() || end != txt.c_str() + txt.size() || errno == ERANGE || !std::isfinite(v))
        throw data_error(hevsim::detail::concat(path, ": line ", n, ": column '", t.header[j],
                                                "': not a finite number: '", txt, "'"));
      row[j] = v;
    }
    t.rows.push_back(std::move(row));
    t.line_of_row.push_back(n);
  }
  if (t.header.empty()) throw data_error(hevsim::detail::concat(path, ": empty file (no header)"));
  return t;
}

}  // namespace hevsim::io
