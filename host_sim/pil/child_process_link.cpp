#include "host_sim/pil/child_process_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace rocket::sim::pil {

ChildProcessLink::ChildProcessLink(const std::string& executable) {
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pil twin: pipe: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw std::runtime_error(std::string("pil twin: pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  char* argv[] = {const_cast<char*>(executable.c_str()), nullptr};
  const int rc = ::posix_spawn(&pid_, executable.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
  if (rc != 0) {
    pid_ = -1;
    ::close(to_child_);
    ::close(from_child_);
    throw std::runtime_error("pil twin: cannot start '" + executable + "': " + std::strerror(rc));
  }
  ::signal(SIGPIPE, SIG_IGN);  // a twin that died shows as a closed link, not as a signal here
}

ChildProcessLink::~ChildProcessLink() {
  if (to_child_ >= 0) ::close(to_child_);  // EOF on its stdin ends the flight loop
  if (from_child_ >= 0) ::close(from_child_);
  if (pid_ > 0) {
    int status = 0;
    for (int i = 0; i < 200; ++i) {  // up to 2 s, then it is killed
      if (::waitpid(pid_, &status, WNOHANG) == pid_) return;
      ::usleep(10000);
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
  }
}

void ChildProcessLink::write_all(const std::uint8_t* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(to_child_, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error("pil twin: the twin closed its input");
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

std::size_t ChildProcessLink::read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms) {
  pollfd p{from_child_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready <= 0) return 0;
  const ssize_t n = ::read(from_child_, buf, cap);
  if (n <= 0) throw std::runtime_error("pil twin: the twin closed its output");
  return static_cast<std::size_t>(n);
}

}  // namespace rocket::sim::pil
