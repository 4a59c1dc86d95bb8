#include "host_sim/pil/qemu_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>

extern char** environ;

namespace rocket::sim::pil {

QemuProcess::~QemuProcess() { stop(); }

void QemuProcess::start(const std::string& machine, const std::string& elf, int port) {
  const std::string chardev =
      "socket,id=u0,host=127.0.0.1,port=" + std::to_string(port) + ",server=off,nodelay=on";
  std::vector<std::string> args = {"qemu-system-arm", "-M", machine, "-nographic", "-monitor", "none",
                                   "-icount", "shift=0", "-chardev", chardev, "-serial", "chardev:u0",
                                   "-semihosting-config", "enable=on,target=native", "-kernel", elf};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, STDERR_FILENO, STDOUT_FILENO);  // keep our stdout clean (JSON)
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const int rc = posix_spawnp(&pid_, "qemu-system-arm", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error(std::string("pil: cannot start qemu-system-arm: ") + std::strerror(rc) +
                             " (scripts/install-deps.sh cross)");
  }
}

bool QemuProcess::running(int* exit_status) {
  if (pid_ < 0) return false;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    if (exit_status != nullptr) *exit_status = status;
    return false;
  }
  return true;
}

void QemuProcess::stop() {
  if (pid_ < 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

}  // namespace rocket::sim::pil
