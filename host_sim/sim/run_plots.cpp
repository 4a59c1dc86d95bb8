#include "host_sim/sim/run_plots.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

extern char** environ;  // NOLINT: POSIX, passed on to the child unchanged

#ifndef ROCKET_PLOT_PYTHON
#define ROCKET_PLOT_PYTHON ""
#endif
#ifndef ROCKET_PLOT_SCRIPT
#define ROCKET_PLOT_SCRIPT ""
#endif

namespace rocket::sim {

PlotCommand default_plot_command() { return PlotCommand{ROCKET_PLOT_PYTHON, ROCKET_PLOT_SCRIPT}; }

namespace {

// Lines of `text` without empty ones.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (!line.empty()) {
      out.push_back(line);
    }
  }
  return out;
}

PlotResult not_written(const std::string& why) {
  PlotResult r;
  r.warning = "plots not written: " + why;
  return r;
}

// Both pipe ends, closed on destruction.
struct Pipe {
  int fd[2] = {-1, -1};
  bool open() { return pipe(fd) == 0; }
  void close_end(int i) {
    if (fd[i] >= 0) {
      close(fd[i]);
      fd[i] = -1;
    }
  }
  ~Pipe() {
    close_end(0);
    close_end(1);
  }
};

// Reads both pipes until the child closes them (poll: neither can fill up and stall the child).
void drain(int out_fd, int err_fd, std::string& out, std::string& err) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* sinks[2] = {&out, &err};
  int open_fds = 2;
  char buf[4096];
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) {
        continue;
      }
      return;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) {
        continue;
      }
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        fds[i].fd = -1;  // EOF or error: stop watching
        --open_fds;
      }
    }
  }
}

}  // namespace

PlotResult write_run_plots(const std::string& dir, const PlotCommand& command) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (command.python.empty()) {
    return not_written("no python3 with matplotlib was found when rocketsim was configured (install "
                       "python3-matplotlib and re-run cmake)");
  }
  if (!fs::exists(command.python, ec)) {
    return not_written("python interpreter " + command.python + " does not exist");
  }
  if (command.script.empty() || !fs::exists(command.script, ec)) {
    return not_written("plot script '" + command.script + "' does not exist");
  }

  Pipe out_pipe;
  Pipe err_pipe;
  if (!out_pipe.open() || !err_pipe.open()) {
    return not_written(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe.fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe.fd[1], STDERR_FILENO);
  for (const int fd : {out_pipe.fd[0], out_pipe.fd[1], err_pipe.fd[0], err_pipe.fd[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  std::vector<std::string> args = {command.python, "-B", command.script, dir, "--out", dir};
  std::vector<char*> argv;
  for (std::string& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawn_rc = posix_spawn(&pid, command.python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_rc != 0) {
    return not_written("cannot run " + command.python + ": " + std::strerror(spawn_rc));
  }
  out_pipe.close_end(1);
  err_pipe.close_end(1);
  std::string out;
  std::string err;
  drain(out_pipe.fd[0], err_pipe.fd[0], out, err);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      return not_written(std::string("waitpid: ") + std::strerror(errno));
    }
  }

  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    PlotResult r;
    r.written = true;
    r.files = lines_of(out);
    return r;
  }
  const std::vector<std::string> err_lines = lines_of(err);
  const std::string detail = err_lines.empty() ? std::string("no message") : err_lines.back();
  if (WIFSIGNALED(status)) {
    return not_written(command.script + " killed by signal " + std::to_string(WTERMSIG(status)) + " (" + detail +
                       ")");
  }
  return not_written(detail + " (exit " + std::to_string(WEXITSTATUS(status)) + ")");
}

}  // namespace rocket::sim
