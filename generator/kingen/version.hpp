// The kingen version, and the format version of the headers it generates.
#pragma once

namespace kingen {

inline constexpr const char* version = "0.1.0";
// Bumped whenever generated headers change their API; generated code checks it (see emit/cpp_header).
inline constexpr int generated_format = 2;
// The only spec format version this kingen reads (the spec's `kingen:` key).
inline constexpr int spec_format = 1;

}  // namespace kingen
