// Host end of the PIL serial link: a TCP loopback listener that the emulator's UART connects to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "host_sim/pil/byte_link.hpp"

namespace rocket::sim::pil {

class TcpLink final : public ByteLink {
 public:
  TcpLink() = default;
  ~TcpLink() override;
  TcpLink(const TcpLink&) = delete;
  TcpLink& operator=(const TcpLink&) = delete;

  // Listens on 127.0.0.1 at an ephemeral port; returns the port. Throws std::runtime_error.
  int listen_loopback();
  // Waits up to timeout_ms for the emulator to connect. Throws std::runtime_error on timeout.
  void accept_one(int timeout_ms);
  void write_all(const std::uint8_t* data, std::size_t n) override;
  std::size_t read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms) override;

 private:
  int listen_fd_ = -1;
  int fd_ = -1;
};

}  // namespace rocket::sim::pil
