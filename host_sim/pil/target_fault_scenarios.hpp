// The fault scenarios of the tick contract on the emulated Cortex-M7: the `target_faults` image
// (tests/targets/test_faults.cpp, built with the fault hook and its own model plant; never a flight
// image) run under qemu-system-arm with -icount, its report parsed into the worst tick of each scenario.
// rocketsim pil reports them beside the PIL landing (docs/tick-contract.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rocket::sim::pil {

struct TargetFaultScenario {
  std::string name;                   // e.g. "qp_failure_run"
  int worst_tick = -1;                // tick of the scenario with the largest cost
  std::uint64_t worst_instructions = 0;  // its instructions (QEMU -icount)
  int reinit_ticks = 0;               // ticks spent re-initializing under the safe law
  bool recovered = false;             // the last tick flew the controller's own solve
};

struct TargetFaultRun {
  int exit_status = -1;               // the image's: 0 when its own checks passed (bounds, recovery, cost limit)
  std::vector<TargetFaultScenario> scenarios;
};

// One report line of the image: "fault NAME: worst tick K cost C (instructions), R re-initialization ticks,
// recovered yes|no". Empty for any other line.
std::optional<TargetFaultScenario> parse_target_fault_line(const std::string& line);

// Runs the image on `machine` (e.g. "mps2-an500") and collects its scenarios. Throws std::runtime_error when
// the emulator cannot be started or the image reports no scenario.
TargetFaultRun run_target_fault_scenarios(const std::string& machine, const std::string& elf);

}  // namespace rocket::sim::pil
