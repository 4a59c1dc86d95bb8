#include "host_sim/cli/verify_command.hpp"

#include "host_sim/cli/commands.hpp"

#if ROCKET_HAVE_IPOPT
#include <iostream>

#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/verify/verify.hpp"
#endif

namespace rocket::sim::cli {

#if ROCKET_HAVE_IPOPT

int run_verify_command(const VerifyCommandOptions& opt) {
  const Scenario scenario = opt.scenario_file.empty() ? reference_scenario() : load_scenario(opt.scenario_file);
  verify::VerifyOptions vo;
  vo.max_samples = opt.samples;
  vo.envelope_random = opt.random;
  vo.trajectory_every = opt.every;
  vo.envelope_lead = opt.lead;
  vo.closed_loop = opt.closed_loop;
  vo.sqp_kkt_tolerance = opt.sqp_tol;
  if (!opt.quiet) vo.progress = [](const std::string& line) { std::cerr << line << std::endl; };
  const verify::VerifyReport report = verify::run_verify(scenario, vo);
  if (opt.json) {
    std::cout << verify::to_json(report).dump() << std::endl;
  } else {
    std::cout << verify::to_table(report);
  }
  const bool all_agree = report.agree == static_cast<int>(report.samples.size());
  return (opt.require_agree && !all_agree) ? kExitNotLanded : kExitOk;
}

#else

int run_verify_command(const VerifyCommandOptions&) {
  throw CommandError(kExitNotImplemented, "rocketsim verify: not implemented yet in this build (built without Ipopt; install coinor-libipopt-dev)");
}

#endif

}  // namespace rocket::sim::cli
