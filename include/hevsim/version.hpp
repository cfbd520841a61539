#pragma once
/// @file
/// The library's version (kept equal to the CMake project version).

namespace hevsim {

inline constexpr int version_major = 0;
inline constexpr int version_minor = 1;
inline constexpr int version_patch = 0;

/// "major.minor.patch".
inline const char* version_string() noexcept { return "0.1.0"; }

}  // namespace hevsim
