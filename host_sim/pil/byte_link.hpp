// A bidirectional byte stream to the flight target (TcpLink to the emulator's UART; a scripted peer in tests).
#pragma once

#include <cstddef>
#include <cstdint>

namespace rocket::sim::pil {

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  virtual void write_all(const std::uint8_t* data, std::size_t n) = 0;
  // Up to cap bytes; 0 on timeout. Throws std::runtime_error when the peer closed.
  virtual std::size_t read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms) = 0;
};

}  // namespace rocket::sim::pil
