// Ipopt's own derivative checker (derivative_test = second-order) on a TNLP (the OCP of any horizon), at
// its starting point, with no iterations. Its cost grows like n^2 m (about 5 minutes were not enough for the
// shipped N = 100, n = 1400, m = 1200), so the test suite checks short horizons built from the same
// template, the same RK4 and the same generated derivatives.
// Internal to host_sim/ipopt and its tests (includes Ipopt's headers).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include <IpIpoptApplication.hpp>

#include "host_sim/ipopt/ipopt_solver.hpp"
#include <IpTNLP.hpp>

namespace rocket::ipopt {

// Runs the checker on `tnlp` (heap-allocated and reference-counted like every Ipopt TNLP, its problem
// instance already set) at its starting point; the log goes to `log_file` and is read back.
// relative_tol: derivative_test_tol; perturbation: derivative_test_perturbation (relative).
inline DerivativeTestResult run_derivative_checker(const Ipopt::SmartPtr<Ipopt::TNLP>& tnlp,
                                                   const std::string& log_file, const IpoptOptions& options,
                                                   double relative_tol = 1e-4, double perturbation = 1e-6) {
  DerivativeTestResult result;
  // A separate application: the checker's options must not leak into the reference solves.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  Ipopt::OptionsList& opt = *app->Options();
  opt.SetStringValue("linear_solver", options.linear_solver);
  opt.SetStringValue("derivative_test", "second-order");
  opt.SetStringValue("derivative_test_print_all", "no");
  opt.SetNumericValue("derivative_test_tol", relative_tol);
  opt.SetNumericValue("derivative_test_perturbation", perturbation);
  opt.SetNumericValue("point_perturbation_radius", 0.0);
  opt.SetIntegerValue("max_iter", 0);
  opt.SetIntegerValue("print_level", 0);
  opt.SetNumericValue("bound_push", options.warm_bound_push);
  opt.SetNumericValue("bound_frac", options.warm_bound_push);
  opt.SetStringValue("output_file", log_file);
  opt.SetIntegerValue("file_print_level", 5);
  if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded) return result;
  app->OptimizeTNLP(tnlp);
  app = nullptr;  // closes the log file
  result.ran = true;
  std::ifstream in(log_file);
  std::stringstream text;
  text << in.rdbuf();
  result.log = text.str();
  if (result.log.find("No errors detected by derivative checker.") != std::string::npos) {
    result.errors = 0;
  } else {
    const std::string key = "Derivative checker detected ";
    const std::size_t at = result.log.find(key);
    if (at != std::string::npos) result.errors = std::stoi(result.log.substr(at + key.size()));
  }
  return result;
}

}  // namespace rocket::ipopt
