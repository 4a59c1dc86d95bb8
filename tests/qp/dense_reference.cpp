// Dense reference methods for the QP-solver tests (see dense_reference.hpp).
#include "tests/qp/dense_reference.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rocket::qp::test {

DenseQp build_dense(const DynOcp& d) {
  const int NX = d.nx, NU = d.nu, NZ = NX + NU, N = d.N, NBX = d.nbx, NG = d.ng;
  auto iu = [&](int k) { return k * NZ; };            // u_k
  auto ix = [&](int k) { return (k - 1) * NZ + NU; };  // x_k, k >= 1
  const double big = 1e20;
  auto sk = [](int k) { return static_cast<std::size_t>(k); };

  // Inequality rows a'y + a0 in [lo, hi] collected first; slacks counted.
  struct Row {
    Eigen::VectorXd a;
    double a0, lo, hi;
    bool soft;
    double Zl, Zu, zl, zu;
  };
  std::vector<Row> rows;
  const int n_ocp = N * NZ;
  for (int k = 0; k <= N; ++k) {
    if (k < N)
      for (int i = 0; i < NU; ++i) {
        Row r{Eigen::VectorXd::Zero(n_ocp), 0.0, d.lbu[sk(k)](i), d.ubu[sk(k)](i), false, 0, 0, 0, 0};
        r.a(iu(k) + i) = 1.0;
        rows.push_back(r);
      }
    if (k > 0)
      for (int i = 0; i < NBX; ++i) {
        Row r{Eigen::VectorXd::Zero(n_ocp), 0.0, d.lbx[sk(k)](i), d.ubx[sk(k)](i), d.soft_bx[sk(i)],
              d.Zl_bx[sk(k)](i), d.Zu_bx[sk(k)](i), d.zl_bx[sk(k)](i), d.zu_bx[sk(k)](i)};
        r.a(ix(k) + d.idxbx[sk(i)]) = 1.0;
        rows.push_back(r);
      }
    for (int i = 0; i < NG; ++i) {
      Row r{Eigen::VectorXd::Zero(n_ocp), 0.0, d.lg[sk(k)](i), d.ug[sk(k)](i), d.soft_g[sk(i)],
            d.Zl_g[sk(k)](i), d.Zu_g[sk(k)](i), d.zl_g[sk(k)](i), d.zu_g[sk(k)](i)};
      const Eigen::MatrixXd Ck = d.C[sk(k)];
      if (k == 0)
        r.a0 = Ck.row(i).dot(Eigen::VectorXd(d.x0));
      else
        r.a.segment(ix(k), NX) = Ck.row(i).transpose();
      if (k < N) r.a.segment(iu(k), NU) = Eigen::MatrixXd(d.D[sk(k)]).row(i).transpose();
      rows.push_back(r);
    }
  }
  int nslack = 0, nin = 0;
  for (const Row& r : rows) {
    const bool hl = r.lo > -big, hu = r.hi < big;
    nin += (hl ? 1 : 0) + (hu ? 1 : 0);
    if (r.soft) nslack += (hl ? 1 : 0) + (hu ? 1 : 0);
  }
  const int n = n_ocp + nslack;
  DenseQp qp;
  qp.n_ocp = n_ocp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.g = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < N; ++k) {
    qp.H.block(iu(k), iu(k), NU, NU) = d.R[sk(k)];
    qp.g.segment(iu(k), NU) = d.r[sk(k)];
    if (k == 0) {
      qp.g.segment(iu(0), NU) += d.S[0] * d.x0;
    } else {
      qp.H.block(iu(k), ix(k), NU, NX) = d.S[sk(k)];
      qp.H.block(ix(k), iu(k), NX, NU) = d.S[sk(k)].transpose();
      qp.H.block(ix(k), ix(k), NX, NX) = d.Q[sk(k)];
      qp.g.segment(ix(k), NX) = d.q[sk(k)];
    }
  }
  qp.H.block(ix(N), ix(N), NX, NX) = d.Q[sk(N)];
  qp.g.segment(ix(N), NX) = d.q[sk(N)];

  qp.Aeq = Eigen::MatrixXd::Zero(N * NX, n);
  qp.beq = Eigen::VectorXd::Zero(N * NX);
  for (int k = 0; k < N; ++k) {
    qp.Aeq.block(k * NX, ix(k + 1), NX, NX) = Eigen::MatrixXd::Identity(NX, NX);
    qp.Aeq.block(k * NX, iu(k), NX, NU) = -d.B[sk(k)];
    qp.beq.segment(k * NX, NX) = d.b[sk(k)];
    if (k == 0)
      qp.beq.segment(0, NX) += d.A[0] * d.x0;
    else
      qp.Aeq.block(k * NX, ix(k), NX, NX) = -d.A[sk(k)];
  }

  qp.Gin = Eigen::MatrixXd::Zero(nin + nslack, n);
  qp.hin = Eigen::VectorXd::Zero(nin + nslack);
  int ri = 0, si = n_ocp;
  for (const Row& r : rows) {
    const bool hl = r.lo > -big, hu = r.hi < big;
    if (hl) {  // -(a'y) - s <= a0 - lo
      qp.Gin.row(ri).head(n_ocp) = -r.a.transpose();
      qp.hin(ri) = r.a0 - r.lo;
      if (r.soft) {
        qp.Gin(ri, si) = -1.0;
        qp.H(si, si) += r.Zl;
        qp.g(si) += r.zl;
        ++si;
      }
      ++ri;
    }
    if (hu) {  // a'y - s <= hi - a0
      qp.Gin.row(ri).head(n_ocp) = r.a.transpose();
      qp.hin(ri) = r.hi - r.a0;
      if (r.soft) {
        qp.Gin(ri, si) = -1.0;
        qp.H(si, si) += r.Zu;
        qp.g(si) += r.zu;
        ++si;
      }
      ++ri;
    }
  }
  for (int j = n_ocp; j < n; ++j) {  // s >= 0
    qp.Gin(ri, j) = -1.0;
    ++ri;
  }
  return qp;
}

// Solution of the equality-constrained part (inequalities ignored): [H Aeq'; Aeq 0].
Eigen::VectorXd dense_eq_solve(const DenseQp& qp, Eigen::VectorXd* pi_dense) {
  const Eigen::Index n = qp.H.rows(), m = qp.Aeq.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = qp.H;
  K.topRightCorner(n, m) = qp.Aeq.transpose();
  K.bottomLeftCorner(m, n) = qp.Aeq;
  Eigen::VectorXd rhs(n + m);
  rhs << -qp.g, qp.beq;
  const Eigen::VectorXd sol = K.partialPivLu().solve(rhs);
  if (pi_dense) *pi_dense = sol.tail(m);
  return sol.head(n);
}

// Dense primal-dual IPM (Mehrotra predictor-corrector); returns y. converged is set when the
// residuals fell below 1e-11 (relative to the data).
Eigen::VectorXd dense_ipm(const DenseQp& qp, bool* converged, int* iterations) {
  const Eigen::Index n = qp.H.rows(), me = qp.Aeq.rows(), mi = qp.Gin.rows();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n), pi = Eigen::VectorXd::Zero(me);
  Eigen::VectorXd t = (qp.hin - qp.Gin * y).cwiseMax(1.0);
  Eigen::VectorXd lam = Eigen::VectorXd::Constant(mi, 1.0);
  const double scale = std::max({1.0, qp.g.lpNorm<Eigen::Infinity>(), qp.hin.lpNorm<Eigen::Infinity>(),
                                 qp.beq.lpNorm<Eigen::Infinity>()});
  bool ok = false;
  int it = 0;
  for (; it < 300; ++it) {
    const Eigen::VectorXd rd = qp.H * y + qp.g + qp.Aeq.transpose() * pi + qp.Gin.transpose() * lam;
    const Eigen::VectorXd re = qp.Aeq * y - qp.beq;
    const Eigen::VectorXd rp = qp.Gin * y + t - qp.hin;
    const double mu = mi > 0 ? lam.dot(t) / static_cast<double>(mi) : 0.0;
    if (rd.lpNorm<Eigen::Infinity>() < 1e-11 * scale && re.lpNorm<Eigen::Infinity>() < 1e-11 * scale &&
        rp.lpNorm<Eigen::Infinity>() < 1e-11 * scale && mu < 1e-13 * scale) {
      ok = true;
      break;
    }
    const Eigen::VectorXd sig = lam.cwiseQuotient(t);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + me, n + me);
    K.topLeftCorner(n, n) = qp.H + qp.Gin.transpose() * sig.asDiagonal() * qp.Gin;
    K.topRightCorner(n, me) = qp.Aeq.transpose();
    K.bottomLeftCorner(me, n) = qp.Aeq;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
    auto direction = [&](const Eigen::VectorXd& rc, Eigen::VectorXd& dy, Eigen::VectorXd& dpi, Eigen::VectorXd& dt,
                         Eigen::VectorXd& dlam) {
      Eigen::VectorXd rhs(n + me);
      rhs.head(n) = -rd - qp.Gin.transpose() * ((-rc + lam.cwiseProduct(rp)).cwiseQuotient(t));
      rhs.tail(me) = -re;
      const Eigen::VectorXd s = lu.solve(rhs);
      dy = s.head(n);
      dpi = s.tail(me);
      dt = -rp - qp.Gin * dy;
      dlam = (-rc - lam.cwiseProduct(dt)).cwiseQuotient(t);
    };
    auto max_step = [&](const Eigen::VectorXd& dt, const Eigen::VectorXd& dlam) {
      double a = 1.0;
      for (Eigen::Index i = 0; i < mi; ++i) {
        if (dt(i) < 0) a = std::min(a, -t(i) / dt(i));
        if (dlam(i) < 0) a = std::min(a, -lam(i) / dlam(i));
      }
      return a;
    };
    Eigen::VectorXd dy, dpi, dt, dlam;
    direction(lam.cwiseProduct(t), dy, dpi, dt, dlam);
    const double aa = max_step(dt, dlam);
    const double mu_aff =
        mi > 0 ? (lam + aa * dlam).dot(t + aa * dt) / static_cast<double>(mi) : 0.0;
    const double sigma = mu > 0 ? std::pow(std::min(1.0, mu_aff / mu), 3) : 0.0;
    const double target = std::max(sigma * mu, 1e-14 * scale);  // no needless ill-conditioning
    const Eigen::VectorXd rc =
        lam.cwiseProduct(t) + dlam.cwiseProduct(dt) - Eigen::VectorXd::Constant(mi, target);
    direction(rc, dy, dpi, dt, dlam);
    const double a = std::min(1.0, 0.99 * max_step(dt, dlam));
    y += a * dy;
    pi += a * dpi;
    t += a * dt;
    lam += a * dlam;
  }
  if (converged) *converged = ok;
  if (iterations) *iterations = it;
  return y;
}

// Max relative deviation of the primal trajectories of a solution from a dense y.
double primal_deviation(const DynSol& s, const Eigen::VectorXd& y) {
  const int NX = s.nx, NU = s.nu, NZ = NX + NU, N = s.N;
  const double scale = std::max(1.0, y.head(N * NZ).template lpNorm<Eigen::Infinity>());
  double dev = 0.0;
  for (int k = 0; k < N; ++k) {
    dev = std::max(dev, (s.u[static_cast<std::size_t>(k)] - y.segment(k * NZ, NU)).template lpNorm<Eigen::Infinity>());
    dev = std::max(dev, (s.x[static_cast<std::size_t>(k + 1)] - y.segment(k * NZ + NU, NX)).template lpNorm<Eigen::Infinity>());
  }
  return dev / scale;
}

KktErrors kkt_errors(const DynOcp& d, const DynSol& s) {
  const int NX = d.nx, NU = d.nu, N = d.N, NBX = d.nbx, NG = d.ng;
  const double big = 1e20;
  auto sk = [](int k) { return static_cast<std::size_t>(k); };
  double st = 0, st_scale = 1, pr = 0, pr_scale = 1, du = 0, co = 0;
  std::vector<double> lam_all;
  KktErrors e;
  // one side: value = row - lb + s (lower) or ub - row + s (upper), multiplier lam, slack s
  auto side = [&](double value, double lam, double slack, bool present, bool soft, double Z, double z) {
    if (!present) {
      du = std::max(du, std::fabs(lam));
      return;
    }
    pr = std::max(pr, std::max(0.0, -value));
    du = std::max(du, std::max(0.0, -lam));
    co = std::max(co, std::fabs(lam * value));
    lam_all.push_back(lam);
    if (soft) {
      const double nu = z + Z * slack - lam;
      du = std::max(du, std::max(0.0, -nu));
      pr = std::max(pr, std::max(0.0, -slack));
      co = std::max(co, std::fabs(nu * slack));
      st_scale = std::max({st_scale, std::fabs(z), std::fabs(Z * slack), std::fabs(lam)});
      if (slack > 1e-6) ++e.violated_soft;
    } else {
      pr = std::max(pr, std::fabs(slack));
    }
  };
  for (int k = 0; k <= N; ++k) {
    const Eigen::VectorXd& x = s.x[sk(k)];
    Eigen::VectorXd u = Eigen::VectorXd::Zero(NU);
    if (k < N) u = s.u[sk(k)];
    Eigen::VectorXd yg = s.lam_lg[sk(k)] - s.lam_ug[sk(k)];
    // rows
    Eigen::VectorXd gr = d.C[sk(k)] * x;
    if (k < N) gr += d.D[sk(k)] * u;
    pr_scale = std::max(pr_scale, gr.template lpNorm<Eigen::Infinity>());
    if (k < N) {
      const Eigen::VectorXd t1 = d.R[sk(k)] * u, t2 = d.S[sk(k)] * x, t3 = d.B[sk(k)].transpose() * s.pi[sk(k)];
      const Eigen::VectorXd t4 = s.lam_lbu[sk(k)] - s.lam_ubu[sk(k)], t5 = d.D[sk(k)].transpose() * yg;
      st = std::max(st, (t1 + t2 + d.r[sk(k)] + t3 - t4 - t5).template lpNorm<Eigen::Infinity>());
      st_scale = std::max({st_scale, t1.template lpNorm<Eigen::Infinity>(), t2.template lpNorm<Eigen::Infinity>(),
                           d.r[sk(k)].template lpNorm<Eigen::Infinity>(), t3.template lpNorm<Eigen::Infinity>(),
                           t4.template lpNorm<Eigen::Infinity>(), t5.template lpNorm<Eigen::Infinity>()});
      const Eigen::VectorXd ax = d.A[sk(k)] * x + d.B[sk(k)] * u;
      pr = std::max(pr, (ax + d.b[sk(k)] - s.x[sk(k + 1)]).template lpNorm<Eigen::Infinity>());
      pr_scale = std::max({pr_scale, ax.template lpNorm<Eigen::Infinity>(), d.b[sk(k)].template lpNorm<Eigen::Infinity>(),
                           s.x[sk(k + 1)].template lpNorm<Eigen::Infinity>()});
      for (int i = 0; i < NU; ++i) {
        const double lo = d.lbu[sk(k)](i), hi = d.ubu[sk(k)](i);
        side(u(i) - lo, s.lam_lbu[sk(k)](i), 0.0, lo > -big, false, 0, 0);
        side(hi - u(i), s.lam_ubu[sk(k)](i), 0.0, hi < big, false, 0, 0);
        if (lo > -big) pr_scale = std::max(pr_scale, std::fabs(lo));
        if (hi < big) pr_scale = std::max(pr_scale, std::fabs(hi));
      }
    }
    if (k > 0) {
      Eigen::VectorXd t1 = d.Q[sk(k)] * x, t2 = Eigen::VectorXd::Zero(NX),
                                   t3 = Eigen::VectorXd::Zero(NX), t4 = -s.pi[sk(k - 1)],
                                   t5 = Eigen::VectorXd::Zero(NX), t6 = d.C[sk(k)].transpose() * yg;
      if (k < N) {
        t2 = d.S[sk(k)].transpose() * u;
        t3 = d.A[sk(k)].transpose() * s.pi[sk(k)];
      }
      for (int i = 0; i < NBX; ++i) t5(d.idxbx[sk(i)]) += s.lam_lbx[sk(k)](i) - s.lam_ubx[sk(k)](i);
      st = std::max(st, (t1 + t2 + d.q[sk(k)] + t3 + t4 - t5 - t6).template lpNorm<Eigen::Infinity>());
      for (const auto* t : {&t1, &t2, &t3, &t4, &t5, &t6})
        st_scale = std::max(st_scale, t->template lpNorm<Eigen::Infinity>());
      st_scale = std::max(st_scale, d.q[sk(k)].template lpNorm<Eigen::Infinity>());
      for (int i = 0; i < NBX; ++i) {
        const double row = x(d.idxbx[sk(i)]), lo = d.lbx[sk(k)](i), hi = d.ubx[sk(k)](i);
        const bool soft = d.soft_bx[sk(i)];
        const double sl = s.sl_bx[sk(k)](i), su = s.su_bx[sk(k)](i);
        side(row - lo + sl, s.lam_lbx[sk(k)](i), sl, lo > -big, soft, d.Zl_bx[sk(k)](i), d.zl_bx[sk(k)](i));
        side(hi - row + su, s.lam_ubx[sk(k)](i), su, hi < big, soft, d.Zu_bx[sk(k)](i), d.zu_bx[sk(k)](i));
        pr_scale = std::max(pr_scale, std::fabs(row));
        if (lo > -big) pr_scale = std::max(pr_scale, std::fabs(lo));
        if (hi < big) pr_scale = std::max(pr_scale, std::fabs(hi));
      }
    }
    for (int i = 0; i < NG; ++i) {
      const double lo = d.lg[sk(k)](i), hi = d.ug[sk(k)](i);
      const bool soft = d.soft_g[sk(i)];
      const double sl = s.sl_g[sk(k)](i), su = s.su_g[sk(k)](i);
      side(gr(i) - lo + sl, s.lam_lg[sk(k)](i), sl, lo > -big, soft, d.Zl_g[sk(k)](i), d.zl_g[sk(k)](i));
      side(hi - gr(i) + su, s.lam_ug[sk(k)](i), su, hi < big, soft, d.Zu_g[sk(k)](i), d.zu_g[sk(k)](i));
      if (lo > -big) pr_scale = std::max(pr_scale, std::fabs(lo));
      if (hi < big) pr_scale = std::max(pr_scale, std::fabs(hi));
    }
  }
  e.stationarity = st / st_scale;
  e.primal = pr / pr_scale;
  e.dual = du / st_scale;
  e.complementarity = co / st_scale;
  for (double l : lam_all)
    if (l > 1e-6 * st_scale) ++e.active;
  return e;
}

}  // namespace rocket::qp::test
