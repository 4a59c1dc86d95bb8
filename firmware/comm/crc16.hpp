#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor); check("123456789") = 0x29B1.

#include <cstddef>
#include <cstdint>

namespace rocket::comm {

inline constexpr std::uint16_t kCrcInit = 0xFFFFU;

constexpr std::uint16_t crc16_update(std::uint16_t crc, std::uint8_t byte) {
  crc = static_cast<std::uint16_t>(crc ^ static_cast<std::uint16_t>(byte << 8));
  for (int i = 0; i < 8; ++i) {
    const std::uint32_t shifted = static_cast<std::uint32_t>(crc) << 1U;
    crc = static_cast<std::uint16_t>((crc & 0x8000U) != 0U ? shifted ^ 0x1021U : shifted);
  }
  return crc;
}

constexpr std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc = kCrcInit) {
  for (std::size_t i = 0; i < n; ++i) crc = crc16_update(crc, data[i]);
  return crc;
}

}  // namespace rocket::comm
