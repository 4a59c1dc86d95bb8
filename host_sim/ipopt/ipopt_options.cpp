#include "host_sim/ipopt/ipopt_options.hpp"

#include <stdexcept>
#include <string>

namespace rocket::ipopt {

void configure_ipopt(Ipopt::IpoptApplication& app, const IpoptOptions& o) {
  Ipopt::OptionsList& opt = *app.Options();
  opt.SetStringValue("linear_solver", o.linear_solver);
  if (o.linear_solver == "mumps") opt.SetIntegerValue("mumps_mem_percent", o.mumps_mem_percent);
  opt.SetStringValue("hessian_approximation", "exact");
  opt.SetStringValue("nlp_scaling_method", o.nlp_scaling_method);
  opt.SetNumericValue("tol", o.tol);
  opt.SetNumericValue("constr_viol_tol", o.constr_viol_tol);
  opt.SetNumericValue("compl_inf_tol", o.compl_inf_tol);
  opt.SetNumericValue("dual_inf_tol", o.dual_inf_tol);
  opt.SetIntegerValue("acceptable_iter", 0);  // no "acceptable" termination
  opt.SetIntegerValue("max_iter", o.max_iter);
  opt.SetIntegerValue("print_level", o.print_level);
  opt.SetNumericValue("bound_relax_factor", o.bound_relax_factor);
  if (o.warm_start) {
    opt.SetNumericValue("bound_push", o.warm_bound_push);
    opt.SetNumericValue("bound_frac", o.warm_bound_push);
    opt.SetNumericValue("mu_init", o.warm_mu_init);
  }
  if (!o.output_file.empty()) {
    opt.SetStringValue("output_file", o.output_file);
    opt.SetIntegerValue("file_print_level", 5);
  }
  if (app.Initialize(std::string()) != Ipopt::Solve_Succeeded) {  // no ipopt.opt: options are all here
    throw std::runtime_error("Ipopt: initialization failed (options)");
  }
}

}  // namespace rocket::ipopt
