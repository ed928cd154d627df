// SHA-256 (FIPS 180-4) of a byte buffer, as 64 lowercase hex digits; for the output manifest.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

std::string Sha256Hex(const std::uint8_t* data, std::size_t size);
inline std::string Sha256Hex(const std::vector<std::uint8_t>& bytes) {
  return Sha256Hex(bytes.data(), bytes.size());
}

}  // namespace unfurl
