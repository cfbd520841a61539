#pragma once
/// @file
/// The library's error type and its debug assertion.
#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hevsim {

/// Thrown when data or parameters are unusable: the message names the
/// source (file or table), the line or field, and the offending value.
class data_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// Builds a data_error message from parts: concat("file ", f, ": line ", n).
template <class... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream os;
  os.precision(17);
  (os << ... << parts);
  return os.str();
}
}  // namespace detail

}  // namespace hevsim

/// Developer assumption, checked in debug builds only.
#define HEVSIM_ASSERT(cond, msg) assert((cond) && (msg))
