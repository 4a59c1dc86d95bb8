// A flight executable run as a child process, its frames on the child's stdin / stdout (the Linux flight
// loop, firmware/targets/linux/flight_main.cpp): the PIL run's native twin. Closing the link closes the
// child's stdin, which ends its loop.
#pragma once

#include <sys/types.h>

#include <string>

#include "host_sim/pil/byte_link.hpp"

namespace rocket::sim::pil {

class ChildProcessLink final : public ByteLink {
 public:
  // Starts `executable` (no arguments). Throws std::runtime_error when it cannot be started.
  explicit ChildProcessLink(const std::string& executable);
  ~ChildProcessLink() override;
  ChildProcessLink(const ChildProcessLink&) = delete;
  ChildProcessLink& operator=(const ChildProcessLink&) = delete;

  void write_all(const std::uint8_t* data, std::size_t n) override;
  std::size_t read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms) override;

 private:
  pid_t pid_ = -1;
  int to_child_ = -1;    // the child's stdin
  int from_child_ = -1;  // the child's stdout
};

}  // namespace rocket::sim::pil
