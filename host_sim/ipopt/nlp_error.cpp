#include "host_sim/ipopt/nlp_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace rocket::ipopt {

namespace {

constexpr double kBoundInf = 1e19;          // Ipopt's nlp_lower_bound_inf / nlp_upper_bound_inf (defaults)
constexpr double kScalingMaxGradient = 100.0;  // nlp_scaling_max_gradient (default)
constexpr double kScalingMinValue = 1e-8;   // nlp_scaling_min_value (default)
constexpr double kSMax = 100.0;             // s_max of the optimality error scaling

std::size_t at(Ipopt::Index i) { return static_cast<std::size_t>(i); }

bool finite_all(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

// The Jacobian of g at x as (row, col, value) triplets in C indexing; false if a callback fails.
bool jacobian(Ipopt::TNLP& nlp, const std::vector<double>& x, Ipopt::Index m, Ipopt::Index nnz,
              Ipopt::TNLP::IndexStyleEnum style, std::vector<Ipopt::Index>& rows, std::vector<Ipopt::Index>& cols,
              std::vector<double>& values) {
  const auto n = static_cast<Ipopt::Index>(x.size());
  rows.assign(at(nnz), 0);
  cols.assign(at(nnz), 0);
  values.assign(at(nnz), 0.0);
  if (!nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr)) return false;
  if (!nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data())) return false;
  if (style == Ipopt::TNLP::FORTRAN_STYLE) {
    for (Ipopt::Index e = 0; e < nnz; ++e) {
      --rows[at(e)];
      --cols[at(e)];
    }
  }
  for (Ipopt::Index e = 0; e < nnz; ++e) {
    if (rows[at(e)] < 0 || rows[at(e)] >= m || cols[at(e)] < 0 || cols[at(e)] >= n) return false;
  }
  return true;
}

// Ipopt's gradient-based scaling at x: objective factor df, row factors dc (equality and inequality rows).
bool gradient_scaling(Ipopt::TNLP& nlp, const std::vector<double>& x, Ipopt::Index m, Ipopt::Index nnz,
                      Ipopt::TNLP::IndexStyleEnum style, double& df, std::vector<double>& dc) {
  const auto n = static_cast<Ipopt::Index>(x.size());
  std::vector<double> grad(x.size(), 0.0);
  if (!nlp.eval_grad_f(n, x.data(), true, grad.data())) return false;
  double grad_max = 0.0;
  for (const double v : grad) grad_max = std::fmax(grad_max, std::fabs(v));
  df = grad_max > kScalingMaxGradient ? std::fmax(kScalingMaxGradient / grad_max, kScalingMinValue) : 1.0;
  std::vector<Ipopt::Index> rows;
  std::vector<Ipopt::Index> cols;
  std::vector<double> values;
  if (!jacobian(nlp, x, m, nnz, style, rows, cols, values)) return false;
  std::vector<double> row_max(at(m), 0.0);
  for (std::size_t e = 0; e < values.size(); ++e) {
    row_max[at(rows[e])] = std::fmax(row_max[at(rows[e])], std::fabs(values[e]));
  }
  dc.assign(at(m), 1.0);
  for (Ipopt::Index i = 0; i < m; ++i) {
    const double r = row_max[at(i)];
    if (r > kScalingMaxGradient) dc[at(i)] = std::fmax(kScalingMaxGradient / r, kScalingMinValue);
  }
  return std::isfinite(df) && finite_all(dc);
}

NlpError failed() {
  const double inf = std::numeric_limits<double>::infinity();
  NlpError e;
  e.dual_inf = e.constr_viol = e.complementarity = e.error = inf;
  e.passed = false;
  return e;
}

}  // namespace

NlpError nlp_error(Ipopt::TNLP& nlp, const TnlpPoint& p, const IpoptOptions& options) {
  Ipopt::Index n = 0;
  Ipopt::Index m = 0;
  Ipopt::Index nnz_jac = 0;
  Ipopt::Index nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style = Ipopt::TNLP::C_STYLE;
  if (!nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style)) return failed();
  if (p.x.size() != at(n) || p.z_l.size() != at(n) || p.z_u.size() != at(n) || p.lambda.size() != at(m)) {
    return failed();
  }
  if (!finite_all(p.x) || !finite_all(p.z_l) || !finite_all(p.z_u) || !finite_all(p.lambda)) return failed();
  std::vector<double> x_l(at(n));
  std::vector<double> x_u(at(n));
  std::vector<double> g_l(at(m));
  std::vector<double> g_u(at(m));
  if (!nlp.get_bounds_info(n, x_l.data(), x_u.data(), m, g_l.data(), g_u.data())) return failed();

  // NLP scaling (objective df, rows dc) at the starting point, as Ipopt computes it before iterating.
  double df = 1.0;
  std::vector<double> dc(at(m), 1.0);
  if (options.nlp_scaling_method == "gradient-based") {
    std::vector<double> start(at(n), 0.0);
    if (!nlp.get_starting_point(n, true, start.data(), false, nullptr, nullptr, m, false, nullptr)) return failed();
    if (!gradient_scaling(nlp, start, m, nnz_jac, style, df, dc)) return failed();
  } else if (options.nlp_scaling_method != "none") {
    return failed();
  }

  std::vector<double> grad(at(n), 0.0);
  std::vector<double> g(at(m), 0.0);
  if (!nlp.eval_grad_f(n, p.x.data(), true, grad.data())) return failed();
  if (!nlp.eval_g(n, p.x.data(), false, m, g.data())) return failed();
  std::vector<Ipopt::Index> rows;
  std::vector<Ipopt::Index> cols;
  std::vector<double> values;
  if (!jacobian(nlp, p.x, m, nnz_jac, style, rows, cols, values)) return failed();
  if (!finite_all(grad) || !finite_all(g) || !finite_all(values)) return failed();

  // x-gradient of the Lagrangian: grad f + J' lambda - z_L + z_U (bound multipliers clipped to >= 0).
  std::vector<double> grad_lag = grad;
  for (std::size_t e = 0; e < values.size(); ++e) grad_lag[at(cols[e])] += values[e] * p.lambda[at(rows[e])];
  double dual_x = 0.0;  // max |x-gradient of the Lagrangian|
  double dual_s = 0.0;  // max |s-gradient of the Lagrangian|
  double viol = 0.0;
  double compl_max = 0.0;
  double viol_scaled = 0.0;
  double dual_s_scaled = 0.0;  // the s-part of the scaled dual infeasibility
  double sum_bound = 0.0;      // scaled |z_L|_1 + |z_U|_1 + |v_L|_1 + |v_U|_1
  double sum_y = 0.0;          // scaled |y_c|_1 + |y_d|_1
  long count_bound = 0;
  for (Ipopt::Index j = 0; j < n; ++j) {
    const std::size_t sj = at(j);
    const bool has_l = x_l[sj] > -kBoundInf;
    const bool has_u = x_u[sj] < kBoundInf;
    const double zl = has_l ? std::fmax(0.0, p.z_l[sj]) : 0.0;
    const double zu = has_u ? std::fmax(0.0, p.z_u[sj]) : 0.0;
    grad_lag[sj] += -zl + zu;
    double xp = p.x[sj];  // x projected onto its bounds
    if (has_l) {
      viol = std::fmax(viol, x_l[sj] - xp);
      xp = std::fmax(xp, x_l[sj]);
    }
    if (has_u) {
      viol = std::fmax(viol, xp - x_u[sj]);
      xp = std::fmin(xp, x_u[sj]);
    }
    if (has_l) {
      compl_max = std::fmax(compl_max, (xp - x_l[sj]) * zl);
      sum_bound += df * zl;
      ++count_bound;
    }
    if (has_u) {
      compl_max = std::fmax(compl_max, (x_u[sj] - xp) * zu);
      sum_bound += df * zu;
      ++count_bound;
    }
    dual_x = std::fmax(dual_x, std::fabs(grad_lag[sj]));
  }
  viol_scaled = viol;  // the variables are not scaled
  for (Ipopt::Index i = 0; i < m; ++i) {
    const std::size_t si = at(i);
    const double lam = p.lambda[si];
    sum_y += df * std::fabs(lam) / dc[si];
    if (g_l[si] == g_u[si]) {  // equality row (Ipopt's c)
      const double v = std::fabs(g[si] - g_l[si]);
      viol = std::fmax(viol, v);
      viol_scaled = std::fmax(viol_scaled, dc[si] * v);
      continue;
    }
    // inequality row (Ipopt's d(x) = s): s = d(x) projected onto [d_L, d_U]
    const bool has_l = g_l[si] > -kBoundInf;
    const bool has_u = g_u[si] < kBoundInf;
    double s = g[si];
    if (has_l) s = std::fmax(s, g_l[si]);
    if (has_u) s = std::fmin(s, g_u[si]);
    const double v = std::fabs(g[si] - s);
    viol = std::fmax(viol, v);
    viol_scaled = std::fmax(viol_scaled, dc[si] * v);
    const double vl = has_l ? std::fmax(0.0, -lam) : 0.0;
    const double vu = has_u ? std::fmax(0.0, lam) : 0.0;
    const double r = std::fabs(lam - vu + vl);  // s-gradient of the Lagrangian
    dual_s = std::fmax(dual_s, r);
    dual_s_scaled = std::fmax(dual_s_scaled, df / dc[si] * r);
    if (has_l) {
      compl_max = std::fmax(compl_max, (s - g_l[si]) * vl);
      sum_bound += df * vl / dc[si];
      ++count_bound;
    }
    if (has_u) {
      compl_max = std::fmax(compl_max, (g_u[si] - s) * vu);
      sum_bound += df * vu / dc[si];
      ++count_bound;
    }
  }

  NlpError e;
  e.dual_inf = std::fmax(dual_x, dual_s);
  e.constr_viol = viol;
  e.complementarity = compl_max;
  e.s_c = count_bound == 0 ? 1.0 : std::fmax(kSMax, sum_bound / static_cast<double>(count_bound)) / kSMax;
  const long count_all = count_bound + m;
  e.s_d = count_all == 0 ? 1.0
                         : std::fmax(kSMax, (sum_y + sum_bound) / static_cast<double>(count_all)) / kSMax;
  const double dual_scaled = std::fmax(df * dual_x, dual_s_scaled);
  e.error = std::fmax(std::fmax(dual_scaled / e.s_d, viol_scaled), df * compl_max / e.s_c);
  if (!std::isfinite(e.error)) return failed();
  e.passed = e.error <= options.tol && e.dual_inf <= options.dual_inf_tol && e.constr_viol <= options.constr_viol_tol &&
             e.complementarity <= options.compl_inf_tol;
  return e;
}

}  // namespace rocket::ipopt
