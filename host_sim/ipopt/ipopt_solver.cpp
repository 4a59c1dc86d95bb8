#include "host_sim/ipopt/ipopt_solver.hpp"

#include <chrono>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "host_sim/ipopt/derivative_check.hpp"
#include "host_sim/ipopt/ipopt_options.hpp"
#include "host_sim/ipopt/landing_tnlp.hpp"
#include "host_sim/ipopt/nlp_error.hpp"

namespace rocket::ipopt {

std::string to_status_string(int application_return_status) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(application_return_status)) {
    case Ipopt::Solve_Succeeded: return "solved";
    case Ipopt::Solved_To_Acceptable_Level: return "acceptable";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search_direction_too_small";
    case Ipopt::Diverging_Iterates: return "diverging";
    case Ipopt::User_Requested_Stop: return "user_stop";
    case Ipopt::Feasible_Point_Found: return "feasible_point_found";
    case Ipopt::Maximum_Iterations_Exceeded: return "max_iterations";
    case Ipopt::Restoration_Failed: return "restoration_failed";
    case Ipopt::Error_In_Step_Computation: return "step_computation_error";
    case Ipopt::Maximum_CpuTime_Exceeded: return "max_cpu_time";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "too_few_degrees_of_freedom";
    case Ipopt::Invalid_Problem_Definition: return "invalid_problem";
    case Ipopt::Invalid_Option: return "invalid_option";
    case Ipopt::Invalid_Number_Detected: return "invalid_number";
    case Ipopt::Unrecoverable_Exception: return "unrecoverable_exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "non_ipopt_exception";
    case Ipopt::Insufficient_Memory: return "insufficient_memory";
    case Ipopt::Internal_Error: return "internal_error";
  }
  return "unknown";
}

struct IpoptLandingSolver::Impl {
  mpc::OcpConfig<double> config;
  IpoptOptions options;
  Ipopt::SmartPtr<LandingTnlp> tnlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;

  // No console journal: Ipopt's banner and log never reach stdout (JSON-emitting commands).
  Impl(const mpc::OcpConfig<double>& config_in, const IpoptOptions& o)
      : config(config_in), options(o), tnlp(new LandingTnlp(config_in)), app(new Ipopt::IpoptApplication(false)) {
    configure_ipopt(*app, o);
  }
};

IpoptLandingSolver::IpoptLandingSolver(const mpc::OcpConfig<double>& config, const IpoptOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}

IpoptLandingSolver::~IpoptLandingSolver() = default;

const mpc::OcpConfig<double>& IpoptLandingSolver::config() const { return impl_->config; }

int IpoptLandingSolver::variable_count() const { return impl_->tnlp->n(); }

int IpoptLandingSolver::constraint_count() const { return impl_->tnlp->m(); }

IpoptResult IpoptLandingSolver::solve(const State& x0, const StateTrajectory& x_guess, const InputTrajectory& u_guess) {
  Impl& im = *impl_;
  im.tnlp->set_problem(x0, x_guess, u_guess);
  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus rs = im.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(im.tnlp)));
  const auto t1 = std::chrono::steady_clock::now();
  IpoptResult r;
  r.solve_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
  r.return_status = static_cast<int>(rs);
  r.status = to_status_string(r.return_status);
  r.solved = rs == Ipopt::Solve_Succeeded;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = im.app->Statistics();
  if (Ipopt::IsValid(stats)) {
    r.iterations = stats->IterationCount();
    stats->Infeasibilities(r.dual_inf, r.constr_viol, r.complementarity, r.kkt_error);
  }
  if (im.tnlp->has_solution()) {
    r.x = im.tnlp->solution_states();
    r.u = im.tnlp->solution_inputs();
    r.objective = im.tnlp->solution_objective();
    auto m = std::make_shared<qp::OcpQpSolution<double, Dims::Qp>>();
    im.tnlp->solution_multipliers(*m);
    r.multipliers = std::move(m);
  } else {
    r.x = x_guess;
    r.x[0] = x0;
    r.u = u_guess;
    r.solved = false;
  }
  return r;
}

NlpError IpoptLandingSolver::nlp_error_at(const StateTrajectory& x, const InputTrajectory& u,
                                          const qp::OcpQpSolution<double, Dims::Qp>& m) {
  TnlpPoint p;
  impl_->tnlp->point_from(x, u, m, p);
  return nlp_error(*impl_->tnlp, p, impl_->options);
}

DerivativeTestResult IpoptLandingSolver::derivative_test(const State& x0, const StateTrajectory& x_guess,
                                                         const InputTrajectory& u_guess, const std::string& log_file,
                                                         double relative_tol, double perturbation) {
  impl_->tnlp->set_problem(x0, x_guess, u_guess);
  return run_derivative_checker(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(impl_->tnlp)), log_file, impl_->options,
                                relative_tol, perturbation);
}

}  // namespace rocket::ipopt
