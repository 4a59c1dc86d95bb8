// The host end of the target's fault-scenario report (host_sim/pil/target_fault_scenarios.cpp): the line
// format of tests/targets/test_faults.cpp, and the emulator run through a stand-in qemu-system-arm.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "host_sim/pil/target_fault_scenarios.hpp"

namespace rocket::sim::pil {
namespace {

TEST(TargetFaultLine, ParsesTheImagesReport) {
  const auto s = parse_target_fault_line(
      "fault qp_failure_run: worst tick 75 cost 3760360 (instructions), 50 re-initialization ticks, recovered yes");
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->name, "qp_failure_run");
  EXPECT_EQ(s->worst_tick, 75);
  EXPECT_EQ(s->worst_instructions, 3760360U);
  EXPECT_EQ(s->reinit_ticks, 50);
  EXPECT_TRUE(s->recovered);
  const auto n = parse_target_fault_line(
      "fault reset: worst tick 60 cost 10 (instructions), 0 re-initialization ticks, recovered no");
  ASSERT_TRUE(n.has_value());
  EXPECT_FALSE(n->recovered);
}

TEST(TargetFaultLine, RejectsOtherLines) {
  EXPECT_FALSE(parse_target_fault_line("fault scenarios: worst tick cost 3910080 (instructions), limit 4000000"));
  EXPECT_FALSE(parse_target_fault_line("fault x: worst tick 1 cost 2 (ns), 0 re-initialization ticks, recovered yes"));
  EXPECT_FALSE(parse_target_fault_line("fault x: worst tick 1 cost 2 (instructions), 0 re-initialization ticks"));
  EXPECT_FALSE(parse_target_fault_line("fault x: worst tick 1 cost 2 (instructions), 0 re-initialization ticks, recovered maybe"));
  EXPECT_FALSE(parse_target_fault_line(""));
}

// A stand-in emulator on PATH: prints `lines` and exits with `code`.
struct FakeQemu {
  FakeQemu(const std::string& lines, int code) {
    char tmpl[] = "/tmp/rocket_fake_qemu_XXXXXX";
    dir = ::mkdtemp(tmpl);
    const std::string exe = dir + "/qemu-system-arm";
    std::ofstream(exe) << "#!/bin/sh\ncat <<'EOT'\n" << lines << "EOT\nexit " << code << "\n";
    ::chmod(exe.c_str(), 0755);
    old_path = std::getenv("PATH");
    ::setenv("PATH", (dir + ":" + old_path).c_str(), 1);
  }
  ~FakeQemu() {
    ::setenv("PATH", old_path.c_str(), 1);
    std::remove((dir + "/qemu-system-arm").c_str());
    ::rmdir(dir.c_str());
  }
  std::string dir, old_path;
};

TEST(TargetFaultRun, CollectsEveryScenarioAndTheExitStatus) {
  FakeQemu q("boot\nfault a: worst tick 1 cost 100 (instructions), 0 re-initialization ticks, recovered yes\n"
             "fault b: worst tick 2 cost 200 (instructions), 3 re-initialization ticks, recovered no\n"
             "fault scenarios: worst tick cost 200 (instructions), limit 0\n",
             1);
  const TargetFaultRun r = run_target_fault_scenarios("mps2-an500", "image.elf");
  EXPECT_EQ(r.exit_status, 1);
  ASSERT_EQ(r.scenarios.size(), 2U);
  EXPECT_EQ(r.scenarios[1].name, "b");
  EXPECT_EQ(r.scenarios[1].worst_instructions, 200U);
  EXPECT_EQ(r.scenarios[1].reinit_ticks, 3);
}

TEST(TargetFaultRun, AnImageWithoutScenariosIsAnError) {
  FakeQemu q("nothing here\n", 0);
  EXPECT_THROW(run_target_fault_scenarios("mps2-an500", "image.elf"), std::runtime_error);
}

}  // namespace
}  // namespace rocket::sim::pil
