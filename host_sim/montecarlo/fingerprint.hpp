// Build fingerprint of the running program: FNV-1a 64 over the bytes of its executable (/proc/self/exe), so
// shards of one campaign can be checked to come from the same binary.
#pragma once

#include <string>
#include <string_view>

namespace rocket::sim::mc {

// Hex FNV-1a 64 of `bytes`.
std::string fnv1a64_hex(std::string_view bytes);

// "fnv1a64:<hex>" of the executable; "unknown" when it cannot be read.
std::string binary_fingerprint();

}  // namespace rocket::sim::mc
