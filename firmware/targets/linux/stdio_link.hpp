#pragma once
// The byte link of the Linux image: frames on stdin / stdout (a serial device, a pipe or a socket
// redirected there), timeouts with poll().

#include <poll.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>

namespace rocket::targets::linux_board {

class StdioLink {
 public:
  bool read_byte(std::uint8_t& b, std::uint32_t timeout_ms) {
    if (pos_ == len_) {
      pollfd p{STDIN_FILENO, POLLIN, 0};
      const int ready = poll(&p, 1, timeout_ms == 0U ? -1 : static_cast<int>(timeout_ms));
      if (ready <= 0) return false;
      const ssize_t n = ::read(STDIN_FILENO, buf_, sizeof buf_);
      if (n <= 0) {
        eof_ = true;
        return false;
      }
      len_ = static_cast<std::size_t>(n);
      pos_ = 0;
    }
    b = buf_[pos_++];
    return true;
  }
  void write(const std::uint8_t* data, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(STDOUT_FILENO, data, n);
      if (w <= 0) return;
      data += w;
      n -= static_cast<std::size_t>(w);
    }
  }
  bool eof() const { return eof_; }

 private:
  std::uint8_t buf_[256]{};
  std::size_t len_ = 0;
  std::size_t pos_ = 0;
  bool eof_ = false;
};

}  // namespace rocket::targets::linux_board
