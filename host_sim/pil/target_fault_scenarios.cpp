#include "host_sim/pil/target_fault_scenarios.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rocket::sim::pil {

std::optional<TargetFaultScenario> parse_target_fault_line(const std::string& line) {
  char name[64] = {0};
  char unit[32] = {0};
  char recovered[8] = {0};
  int tick = 0, reinit = 0;
  unsigned long long cost = 0;
  const int n = std::sscanf(line.c_str(), "fault %63[^:]: worst tick %d cost %llu (%31[^)]), %d re-initialization ticks, recovered %7s",
                            name, &tick, &cost, unit, &reinit, recovered);
  if (n != 6 || std::strcmp(unit, "instructions") != 0) return std::nullopt;
  const std::string rec(recovered);
  if (rec != "yes" && rec != "no") return std::nullopt;
  TargetFaultScenario s;
  s.name = name;
  s.worst_tick = tick;
  s.worst_instructions = cost;
  s.reinit_ticks = reinit;
  s.recovered = rec == "yes";
  return s;
}

TargetFaultRun run_target_fault_scenarios(const std::string& machine, const std::string& elf) {
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error(std::string("target faults: pipe: ") + std::strerror(errno));
  const std::string semi = "enable=on,target=native,arg=target_faults";
  std::vector<std::string> args = {"qemu-system-arm", "-M", machine, "-nographic", "-monitor", "none", "-serial", "none",
                                   "-icount", "shift=0", "-semihosting-config", semi, "-kernel", elf};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("target faults: fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(out[1], STDERR_FILENO);  // QEMU's semihosting console writes to stderr
    ::close(out[0]);
    ::close(out[1]);
    ::execvp(argv[0], argv.data());
    std::_Exit(127);
  }
  ::close(out[1]);
  TargetFaultRun run;
  std::string pending;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(out[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buf, static_cast<std::size_t>(n));
    std::size_t eol;
    while ((eol = pending.find('\n')) != std::string::npos) {
      if (auto s = parse_target_fault_line(pending.substr(0, eol))) run.scenarios.push_back(*s);
      pending.erase(0, eol + 1);
    }
  }
  ::close(out[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (run.exit_status == 127 && run.scenarios.empty()) {
    throw std::runtime_error("target faults: could not run qemu-system-arm (scripts/install-deps.sh cross)");
  }
  if (run.scenarios.empty()) {
    throw std::runtime_error("target faults: '" + elf + "' reported no fault scenario (exit " +
                             std::to_string(run.exit_status) + ")");
  }
  return run;
}

}  // namespace rocket::sim::pil
