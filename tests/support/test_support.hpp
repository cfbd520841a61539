#pragma once
// Small helpers shared by the unit tests: capturing a data_error's message
// and per-test temporary directories for loader tests.
#include <Eigen/Core>

#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/core/results.hpp>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

namespace hevsim_test {

/// An Eigen vector from a braced list: vec({1.0, 2.0}).
inline Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index k = 0;
  for (double x : v) out[k++] = x;
  return out;
}

/// True if `text` contains `part`.
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// Runs `f` and returns the message of the hevsim::data_error it throws, or
/// an empty string if it throws nothing (other exceptions propagate).
template <class F>
std::string data_error_message(F&& f) {
  try {
    f();
  } catch (const hevsim::data_error& e) {
    return e.what();
  }
  return {};
}

/// A fresh, empty directory temp_directory_path()/hevsim_tests/<name>.
inline std::filesystem::path test_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "hevsim_tests" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes `text` to `path` and returns the path as a string.
inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return path.string();
}

/// A part's counter of a run by name ("engine.on"); the run must have it.
inline const hevsim::limit_counter& part_counter(const hevsim::run_result& r, const std::string& name) {
  const hevsim::named_counter* c = r.parts.counter(name);
  INFO("part counter '", name, "'");
  REQUIRE(c != nullptr);
  return c->counter;
}

}  // namespace hevsim_test
