// rocketsim pil: the landing with the controller in the Cortex-M7 image under qemu-system-arm, the host
// plant in lockstep over the UART link; then the same controller natively for comparison.
#include "host_sim/cli/pil_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <vector>

#include "firmware/mpc/sqp_status.hpp"
#include "firmware/targets/common/target_formulation.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/human_summary.hpp"
#include "host_sim/pil/child_process_link.hpp"
#include "host_sim/pil/native_twin.hpp"
#include "host_sim/pil/pil_controller.hpp"
#include "host_sim/pil/qemu_process.hpp"
#include "host_sim/pil/target_fault_scenarios.hpp"
#include "host_sim/pil/tcp_link.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/sim/simulator.hpp"

#ifndef ROCKET_SOURCE_DIR
#define ROCKET_SOURCE_DIR "."
#endif

namespace rocket::sim::cli {
namespace {

constexpr double kAssumedCpi = 1.5;       // cycles per instruction assumed for a real Cortex-M7 (docs/targets.md)
constexpr double kCoreHz = 480.0e6;       // [Hz] e.g. STM32H7
constexpr int kReplyTimeoutMs = 30000;    // per tick (the emulator is slow, not the target)

std::string default_firmware() {
  if (const char* env = std::getenv("ROCKET_PIL_FIRMWARE")) return env;
  return std::string(ROCKET_SOURCE_DIR) + "/build/cortex-m7/firmware/targets/rocket_pil_mps2";
}

// The fault-scenario image: --faults-firmware, $ROCKET_PIL_FAULTS_FIRMWARE, else target_faults beside the PIL
// image. Empty: not run ("none", or the default image is not built).
std::string faults_firmware(const PilOptions& opt, const std::string& elf) {
  std::string path = opt.faults_firmware;
  if (path.empty()) {
    if (const char* env = std::getenv("ROCKET_PIL_FAULTS_FIRMWARE")) path = env;
  }
  if (path == "none") return "";
  if (!path.empty()) {
    if (!std::ifstream(path).good()) {
      throw CommandError(kExitBadInput, "--faults-firmware: no image at '" + path + "'");
    }
    return path;
  }
  const std::string beside = elf.substr(0, elf.find_last_of('/') + 1) + "target_faults";
  return std::ifstream(beside).good() ? beside : "";
}

// The native twin executable (host_sim/CMakeLists.txt: rocket_pil_twin, the Linux flight loop with the
// target's arithmetic): $ROCKET_PIL_TWIN, else beside this rocketsim. Empty when there is none.
std::string twin_executable() {
  if (const char* env = std::getenv("ROCKET_PIL_TWIN")) return env;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  std::string dir(self, static_cast<std::size_t>(n));
  dir = dir.substr(0, dir.find_last_of('/'));
  const std::string path = dir + "/rocket_pil_twin";
  return ::access(path.c_str(), X_OK) == 0 ? path : "";
}

// The twin as a controller: the twin executable over its stdin / stdout (bit-identical to the target by
// construction), or, without one, the same controller compiled into rocketsim (host arithmetic).
struct Twin {
  std::unique_ptr<pil::ChildProcessLink> link;
  std::unique_ptr<Controller> controller;
  std::string kind;  // "process" or "in_process"
};
Twin make_twin() {
  Twin t;
  const std::string exe = twin_executable();
  if (!exe.empty()) {
    t.link = std::make_unique<pil::ChildProcessLink>(exe);
    t.controller = std::make_unique<pil::PilController>(*t.link, "native-twin", kReplyTimeoutMs);
    t.kind = "process";
  } else {
    t.controller = pil::make_native_twin();
    t.kind = "in_process";
  }
  return t;
}

// The target controller with the native twin fed the same measurements alongside (shadow): separates
// round-off (libm, compiler) from closed-loop amplification in the comparison.
class ShadowedTarget final : public Controller {
 public:
  ShadowedTarget(Controller& target, Controller& shadow) : target_(target), shadow_(shadow) {}
  void reset(const Scenario& s) override {
    target_.reset(s);
    shadow_.reset(s);
  }
  ControllerOutput step(double t, const Vec6& measurement) override {
    ControllerOutput out = target_.step(t, measurement);
    const ControllerOutput ref = shadow_.step(t, measurement);
    const double dt = std::fabs(out.thrust - ref.thrust), dn = std::fabs(out.nozzle - ref.nozzle);
    max_thrust_diff_ = std::max(max_thrust_diff_, dt);
    max_nozzle_diff_ = std::max(max_nozzle_diff_, dn);
    // Beyond round-off: 1e-6 of the input ranges (600 N, 0.8 rad).
    if (first_divergence_tick_ < 0 && (dt > 6e-4 || dn > 8e-7)) first_divergence_tick_ = tick_;
    if (out.status != ref.status) {
      ++status_mismatches_;
      if (first_status_mismatch_tick_ < 0) first_status_mismatch_tick_ = tick_;
    }
    ++tick_;
    return out;
  }
  bool prepare(double t, ControllerOutput& out) override {
    ControllerOutput shadow_out;
    (void)shadow_.prepare(t, shadow_out);
    return target_.prepare(t, out);  // the target prepares on its own after each command
  }
  std::string name() const override { return target_.name(); }
  double max_thrust_diff() const { return max_thrust_diff_; }  // [N]
  double max_nozzle_diff() const { return max_nozzle_diff_; }  // [rad]
  int status_mismatches() const { return status_mismatches_; }
  int first_divergence_tick() const { return first_divergence_tick_; }          // -1: none
  int first_status_mismatch_tick() const { return first_status_mismatch_tick_; }  // -1: none

 private:
  Controller& target_;
  Controller& shadow_;
  double max_thrust_diff_ = 0.0;
  double max_nozzle_diff_ = 0.0;
  int status_mismatches_ = 0;
  int first_divergence_tick_ = -1;
  int first_status_mismatch_tick_ = -1;
  int tick_ = 0;
};

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int run_pil(const PilOptions& opt) {
  if (opt.target != "cortex-m7") throw CommandError(kExitBadInput, "--target: unknown target '" + opt.target + "'");
  const Scenario scenario = opt.scenario_file.empty() ? reference_scenario() : load_scenario(opt.scenario_file);
  const std::string elf = opt.firmware.empty() ? default_firmware() : opt.firmware;
  if (!std::ifstream(elf).good()) {
    throw CommandError(kExitBadInput, "--firmware: no target image at '" + elf +
                                          "' (build it: cmake --preset cortex-m7 && cmake --build --preset cortex-m7)");
  }

  // The PIL run.
  pil::TcpLink link;
  const int port = link.listen_loopback();
  pil::QemuProcess qemu;
  qemu.start("mps2-an500", elf, port);
  link.accept_one(20000);
  std::cerr << "rocketsim pil: target " << opt.target << " (" << elf << ") connected on 127.0.0.1:" << port << "\n";
  pil::PilController target(link, opt.target, kReplyTimeoutMs);
  Twin shadow = make_twin();
  ShadowedTarget shadowed(target, *shadow.controller);
  std::unique_ptr<Plant> plant = make_plant(opt.plant, scenario);
  SimulationOptions sim_opt;
  sim_opt.controller_name = "rti";
  sim_opt.plant_name = opt.plant;
  sim_opt.scenario_file = opt.scenario_file;
  SimulationResult pil_run;
  try {
    pil_run = simulate(scenario, shadowed, *plant, sim_opt);
  } catch (const std::runtime_error& e) {
    throw CommandError(kExitRuntimeError, e.what());
  }
  qemu.stop();

  // The native twin in a closed loop of its own: the same flight code and arithmetic on the host.
  Twin twin = make_twin();
  std::unique_ptr<Plant> plant2 = make_plant(opt.plant, scenario);
  const SimulationResult native = simulate(scenario, *twin.controller, *plant2, sim_opt);

  const std::size_t n = std::min(pil_run.log.size(), native.log.size());
  double max_diff = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    max_diff = std::max(max_diff, (pil_run.log[i].state - native.log[i].state).cwiseAbs().maxCoeff());
  }
  std::vector<double> instr, instr_feedback;
  for (const auto& t : target.telemetry()) {
    instr.push_back(static_cast<double>(t.cost_total));
    instr_feedback.push_back(static_cast<double>(t.cost_feedback));
  }
  const double feedback_median = median_of(instr_feedback);
  const double feedback_max = instr_feedback.empty() ? 0.0 : *std::max_element(instr_feedback.begin(), instr_feedback.end());
  const double instr_median = median_of(instr);
  const double instr_max = instr.empty() ? 0.0 : *std::max_element(instr.begin(), instr.end());
  const double instr_max_after_first =
      instr.size() < 2 ? 0.0 : *std::max_element(instr.begin() + 1, instr.end());
  std::uint32_t stack_used = 0;
  for (const auto& t : target.telemetry()) stack_used = std::max(stack_used, t.stack_used);
  const comm::TelemetryMsg last = target.telemetry().empty() ? comm::TelemetryMsg{} : target.telemetry().back();

  nlohmann::ordered_json j = to_json(pil_run.report);
  j["target"] = opt.target;
  j["instructions_per_tick"] = {{"median", instr_median}, {"max", instr_max},
                                {"max_after_first_tick", instr_max_after_first}};
  // Measurement to command (the command frame goes out before the preparation of the next tick).
  j["instructions_per_feedback"] = {{"median", feedback_median}, {"max", feedback_max}};
  // The pre-flight solve (Initialize message, before the first tick; not a control tick).
  const comm::TelemetryMsg& pre = target.preflight();
  const auto pre_status = static_cast<mpc::SqpStatus>(pre.sqp_status);
  j["preflight"] = {{"instructions", pre.cost_total},
                    {"sqp_status", mpc::to_string(pre_status)},
                    {"usable", mpc::usable(pre_status)},
                    {"sqp_iterations", pre.sqp_iterations},
                    {"qp_iterations", pre.qp_iterations},
                    {"estimated_ms_480mhz", static_cast<double>(pre.cost_total) * kAssumedCpi / kCoreHz * 1e3}};
  j["max_state_diff_vs_native"] = max_diff;
  j["ticks_compared"] = n;
  j["same_input_command_diff"] = {{"thrust_N", shadowed.max_thrust_diff()},
                                  {"nozzle_rad", shadowed.max_nozzle_diff()},
                                  {"status_mismatches", shadowed.status_mismatches()},
                                  {"first_divergence_tick", shadowed.first_divergence_tick()},
                                  {"first_status_mismatch_tick", shadowed.first_status_mismatch_tick()}};
  j["native"] = {{"outcome", to_string(native.report.outcome)}, {"ticks", native.report.ticks}, {"twin", twin.kind}};
  j["formulation"] = {{"horizon", targets::kTargetHorizon}, {"substeps", targets::kTargetSubsteps},
                      {"interval", targets::target_landing_config<double>().interval}};
  const double cycles = instr_median * kAssumedCpi;
  j["estimated_ms_per_tick_480mhz"] = {{"cpi", kAssumedCpi},
                                       {"median", cycles / kCoreHz * 1e3},
                                       {"max_after_first_tick", instr_max_after_first * kAssumedCpi / kCoreHz * 1e3}};
  j["target_stack_bytes"] = stack_used;
  j["link_errors"] = {{"target", {{"frames_ok", last.frames_ok}, {"bad_crc", last.bad_crc},
                                  {"bad_length", last.bad_length}, {"bad_type", last.bad_type},
                                  {"bad_sequence", last.bad_sequence}, {"truncated", last.truncated}}},
                      {"host", {{"bad_crc", target.host_errors().bad_crc},
                                {"bad_length", target.host_errors().bad_length},
                                {"bad_type", target.host_errors().bad_type},
                                {"bad_sequence", target.host_errors().bad_sequence}}}};
  j["target_replies"] = {{"missed", target.missed_replies()}, {"link_lost", target.link_lost()}};
  // The tick contract's fault scenarios on the same emulated core (the target_faults image).
  const std::string faults_elf = faults_firmware(opt, elf);
  if (faults_elf.empty()) {
    j["fault_scenarios"] = nullptr;
  } else {
    std::cerr << "rocketsim pil: fault scenarios (" << faults_elf << ")\n";
    pil::TargetFaultRun faults;
    try {
      faults = pil::run_target_fault_scenarios("mps2-an500", faults_elf);
    } catch (const std::runtime_error& e) {
      throw CommandError(kExitRuntimeError, e.what());
    }
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::uint64_t worst = 0;
    for (const auto& s : faults.scenarios) {
      rows.push_back({{"name", s.name}, {"worst_tick", s.worst_tick}, {"worst_instructions", s.worst_instructions},
                      {"reinit_ticks", s.reinit_ticks}, {"recovered", s.recovered}});
      worst = std::max(worst, s.worst_instructions);
    }
    j["fault_scenarios"] = {{"image", faults_elf}, {"passed", faults.exit_status == 0},
                            {"worst_instructions", worst}, {"scenarios", rows}};
  }
  if (opt.json) {
    std::cout << j.dump(2) << std::endl;
  } else {
    print_human_summary(std::cout, pil_run.report);
    std::cout << "target " << opt.target << ": instructions per tick median " << instr_median << ", max " << instr_max
              << " (after the first tick " << instr_max_after_first << "); pre-flight solve " << pre.cost_total
              << " instructions; max state difference vs native " << max_diff << "\n";
  }
  if (target.link_lost()) {
    throw CommandError(kExitRuntimeError, "the target stopped answering (" + std::to_string(target.missed_replies()) +
                                              " ticks without a reply; the report above flew the held command)");
  }
  return kExitOk;
}

}  // namespace rocket::sim::cli
