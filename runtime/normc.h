// The `.normc` file: a Network, flat and versioned. Layout (little endian):
//
//   header  "NORMC\x1a\n\0"  u32 version  u32 flags(0)  u64 payload bytes  u64 FNV-1a-64 of payload
//   payload every array of the Network in a fixed order: u32 count, then the
//           records field by field; strings as u32 length + bytes.
//
// Position independent (indices, no pointers). Reading checks the magic,
// the version, the length and the checksum, bounds-checks every read, and
// then validates the network's indices (Network::validate), so a damaged or
// hostile file gives an error, never undefined behaviour.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/network.h"

namespace norm::rt {

inline constexpr std::uint32_t kNormcVersion = 2;  // 2: join tests carry an offset

std::vector<std::uint8_t> write_normc(const Network& net);
// Returns false with `error` set ("truncated: ...", "bad magic", ...).
bool read_normc(const std::vector<std::uint8_t>& bytes, Network& out, std::string& error);

}  // namespace norm::rt
