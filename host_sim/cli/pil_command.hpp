// rocketsim pil: the reference landing with the controller on the emulated flight target (docs/targets.md).
#pragma once

#include <string>

namespace rocket::sim::cli {

struct PilOptions {
  std::string target = "cortex-m7";
  std::string scenario_file;  // empty: built-in reference scenario
  std::string firmware;       // target image; empty: $ROCKET_PIL_FIRMWARE, else build/cortex-m7/.../rocket_pil_mps2
  bool json = false;
  std::string plant = "rk4";  // simulated truth of the PIL landing and of its native twin
  // The fault-scenario image (target_faults); empty: $ROCKET_PIL_FAULTS_FIRMWARE, else target_faults beside
  // the PIL image; "none": not run. A missing default image is reported as not run, a missing named one is an error.
  std::string faults_firmware;
};

// Runs the PIL landing and its native twin; returns the exit code. Throws CommandError on bad input or
// when the target cannot be started.
int run_pil(const PilOptions& options);

}  // namespace rocket::sim::cli
