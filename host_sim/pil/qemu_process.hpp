// The emulated flight target as a child process (qemu-system-arm), ended when this object goes.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace rocket::sim::pil {

class QemuProcess {
 public:
  QemuProcess() = default;
  ~QemuProcess();
  QemuProcess(const QemuProcess&) = delete;
  QemuProcess& operator=(const QemuProcess&) = delete;

  // Starts `qemu-system-arm` (from PATH) for `machine` with the image's UART 0 connected as a client to
  // 127.0.0.1:port, -icount shift=0 (virtual time = instructions) and semihosting. The emulator's stdout
  // goes to stderr. Throws std::runtime_error.
  void start(const std::string& machine, const std::string& elf, int port);
  void stop();
  // True while the child runs; sets exit_status when it ended.
  bool running(int* exit_status = nullptr);

 private:
  pid_t pid_ = -1;
};

}  // namespace rocket::sim::pil
