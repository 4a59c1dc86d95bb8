#include "host_sim/ipopt/fuel_optimal_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "firmware/model/rk4_integrator.hpp"
#include "host_sim/ipopt/fuel_optimal_tnlp.hpp"
#include "host_sim/ipopt/ipopt_options.hpp"

namespace rocket::ipopt {

IpoptOptions fuel_optimal_ipopt_options() {
  IpoptOptions o;
  o.tol = 1e-9;
  o.constr_viol_tol = 1e-9;
  o.compl_inf_tol = 1e-9;
  o.dual_inf_tol = 1e-6;
  o.max_iter = 3000;
  o.warm_start = false;
  o.bound_relax_factor = 0.0;
  return o;
}

FuelOptimalResult solve_fuel_optimal(const FuelOptimalProblem& problem, const FuelOptimalTrajectory& guess,
                                     const IpoptOptions& o) {
  Ipopt::SmartPtr<FuelOptimalTnlp> tnlp = new FuelOptimalTnlp(problem);
  tnlp->set_guess(guess);
  // No console journal: Ipopt's banner and log never reach stdout (--json).
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  configure_ipopt(*app, o);

  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus rs = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  const auto t1 = std::chrono::steady_clock::now();

  FuelOptimalResult r;
  r.problem = problem.name;
  r.attempts = 1;
  r.wall_s = std::chrono::duration<double>(t1 - t0).count();
  r.status = to_status_string(static_cast<int>(rs));
  r.solved = rs == Ipopt::Solve_Succeeded && tnlp->has_solution();
  r.variables = tnlp->n();
  r.constraints = tnlp->m();
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (Ipopt::IsValid(stats)) {
    r.iterations = stats->IterationCount();
    double complementarity = 0.0;
    stats->Infeasibilities(r.dual_inf, r.constr_viol, complementarity, r.kkt_error);
  }
  if (tnlp->has_solution()) {
    r.trajectory = tnlp->solution();
  } else {
    r.trajectory = guess;
    r.trajectory.x[0] = problem.x0;
  }
  const FuelOptimalTrajectory& t = r.trajectory;
  r.fuel_impulse = t.fuel_impulse();
  r.touchdown_t = t.T;
  r.momentum_bound = momentum_bound(problem, t);
  const model::ModelParams<double> params = model::model_parameters(problem.vehicle);
  const double h = t.interval();
  r.max_defect = 0.0;
  r.min_corner_height = model::lowest_point_height(t.x[0], problem.vehicle);
  for (std::size_t k = 0; k < t.u.size(); ++k) {
    const model::State<double> next = model::rk4_step<kFuelOptimalSubsteps>(t.x[k], t.u[k], params, h);
    r.max_defect = std::max(r.max_defect, (next - t.x[k + 1]).cwiseAbs().maxCoeff());
    r.min_corner_height = std::min(r.min_corner_height, model::lowest_point_height(t.x[k], problem.vehicle));
  }
  return r;
}

}  // namespace rocket::ipopt
