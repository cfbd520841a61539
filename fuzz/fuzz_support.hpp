#pragma once
// Shared by the libFuzzer targets: hand the input bytes to a loader as a
// stream. A data_error is the expected outcome for almost every input; any
// other exception escapes and libFuzzer reports it as a crash, as it does a
// sanitizer finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <hevsim/core/error.hpp>

namespace hevsim_fuzz {

template <class Load>
int run(const std::uint8_t* data, std::size_t size, Load&& load) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    load(in);
  } catch (const hevsim::data_error&) {
  }
  return 0;
}

}  // namespace hevsim_fuzz
