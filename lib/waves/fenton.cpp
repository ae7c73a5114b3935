// SPDX-License-Identifier: Apache-2.0
// Rienecker & Fenton (1981) / Fenton (1988) Fourier approximation of steady waves; the equations
// are listed in include/seakeep/waves/fenton.hpp.
#include <seakeep/core/watchdog.hpp>
#include <seakeep/waves/fenton.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Dense>

#include "check.hpp"

namespace seakeep::waves {

double breaking_height(double length, double depth) noexcept {
  // Fenton (1990) rational fit; its small-λ/d limit 0.141063 λ is the deep-water limit.
  if (std::isinf(depth)) return 0.141063 * length;
  const double l = length / depth;
  const double num = 0.141063 * l + 0.0095721 * l * l + 0.0077829 * l * l * l;
  const double den = 1.0 + 0.0788340 * l + 0.0317567 * l * l + 0.0093407 * l * l * l;
  return depth * num / den;
}

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The collocation problem at one height. Unknowns x = [Y_0..Y_N, B_1..B_N, Ū, q, r, (s)], all made
/// dimensionless with the wavenumber k = s k0 and g; s (k/k0) is unknown only when T is given.
struct Problem {
  int n_terms = 0;
  double k0 = 0.0;       // reference wavenumber [1/m]
  double depth = 0.0;    // [m], +inf for deep water
  double height = 0.0;   // H of this step [m]
  double period = 0.0;   // T [s]; 0 when the length is given
  CurrentCriterion criterion = CurrentCriterion::eulerian;
  double current = 0.0;  // [m/s]
  double g = default_gravity;

  [[nodiscard]] bool solve_scale() const { return period > 0.0; }
  [[nodiscard]] bool deep() const { return std::isinf(depth); }
  [[nodiscard]] int size() const { return 2 * n_terms + 4 + (solve_scale() ? 1 : 0); }
  [[nodiscard]] int iy(int m) const { return m; }
  [[nodiscard]] int ib(int j) const { return n_terms + j; }
  [[nodiscard]] int iu() const { return 2 * n_terms + 1; }
  [[nodiscard]] int iq() const { return 2 * n_terms + 2; }
  [[nodiscard]] int ir() const { return 2 * n_terms + 3; }
  [[nodiscard]] int is() const { return 2 * n_terms + 4; }
  [[nodiscard]] double scale(const VectorXd& x) const { return solve_scale() ? x[is()] : 1.0; }

  /// Dimensionless phase speed c √(k/g) from the current criterion (Fenton 1988).
  [[nodiscard]] double celerity(const VectorXd& x) const {
    const double k = k0 * scale(x);
    const double cur = current * std::sqrt(k / g);
    if (criterion == CurrentCriterion::eulerian || deep()) return x[iu()] + cur;
    return x[iu()] - x[iq()] / (k * depth) + cur;
  }

  /// Residuals F(x) and, when jac is given, the Jacobian (analytic except the s column).
  void residual(const VectorXd& x, VectorXd& f, MatrixXd* jac) const {
    const int n = n_terms;
    const double s = scale(x);
    const double kd = deep() ? depth : k0 * s * depth;
    const double ubar = x[iu()];
    const double q = x[iq()];
    const double r = x[ir()];
    f.resize(size());
    if (jac != nullptr) jac->setZero(size(), size());
    for (int m = 0; m <= n; ++m) {
      const double xm = pi * m / n;
      const double y = x[iy(m)];
      double psi = 0.0, u = -ubar, v = 0.0, u_y = 0.0, v_y = 0.0;
      for (int j = 1; j <= n; ++j) {
        double cj, sj;
        basis(j, y, kd, cj, sj);
        const double b = x[ib(j)];
        const double cs = std::cos(j * xm), sn = std::sin(j * xm);
        psi += b * sj * cs;
        u += j * b * cj * cs;
        v += j * b * sj * sn;
        u_y += j * j * b * sj * cs;
        v_y += j * j * b * cj * sn;
      }
      const int rk = m;          // kinematic row
      const int rd = n + 1 + m;  // dynamic row
      f[rk] = -ubar * y + psi - q;
      f[rd] = 0.5 * (u * u + v * v) + y - r;
      if (jac == nullptr) continue;
      MatrixXd& J = *jac;
      J(rk, iy(m)) = u;
      J(rd, iy(m)) = u * u_y + v * v_y + 1.0;
      for (int j = 1; j <= n; ++j) {
        double cj, sj;
        basis(j, y, kd, cj, sj);
        const double cs = std::cos(j * xm), sn = std::sin(j * xm);
        J(rk, ib(j)) = sj * cs;
        J(rd, ib(j)) = u * j * cj * cs + v * j * sj * sn;
      }
      J(rk, iu()) = -y;
      J(rk, iq()) = -1.0;
      J(rd, iu()) = -u;
      J(rd, ir()) = -1.0;
    }
    const int rm = 2 * n + 2, rh = 2 * n + 3;
    double mean = x[iy(0)] + x[iy(n)];
    for (int m = 1; m < n; ++m) mean += 2.0 * x[iy(m)];
    f[rm] = mean;
    f[rh] = x[iy(0)] - x[iy(n)] - k0 * s * height;
    if (solve_scale()) f[is()] = celerity(x) * period * std::sqrt(g * k0 * s) - 2.0 * pi;
    if (jac == nullptr) return;
    MatrixXd& J = *jac;
    for (int m = 0; m <= n; ++m) J(rm, iy(m)) = (m == 0 || m == n) ? 1.0 : 2.0;
    J(rh, iy(0)) = 1.0;
    J(rh, iy(n)) = -1.0;
    if (solve_scale()) {
      const double tau = period * std::sqrt(g * k0 * s);
      J(is(), iu()) = tau;
      if (criterion == CurrentCriterion::mass_transport && !deep()) J(is(), iq()) = -tau / (kd);
      // The s column by central differences (s enters through kd, kH and the period only).
      const double h = 1e-7 * s;
      VectorXd xp = x, xm = x, fp, fm;
      xp[is()] += h;
      xm[is()] -= h;
      residual(xp, fp, nullptr);
      residual(xm, fm, nullptr);
      J.col(is()) = (fp - fm) / (2.0 * h);
    }
  }

  /// C_j = cosh j(kd+Y)/cosh jkd and S_j = sinh j(kd+Y)/cosh jkd with decaying exponentials only.
  static void basis(int j, double y, double kd, double& cj, double& sj) {
    const double e1 = std::exp(j * y);
    if (std::isinf(kd)) {
      cj = sj = e1;
      return;
    }
    const double e2 = std::exp(-j * (y + 2.0 * kd));
    const double inv = 1.0 / (1.0 + std::exp(-2.0 * j * kd));
    cj = (e1 + e2) * inv;
    sj = (e1 - e2) * inv;
  }

  /// The linear-theory solution of height H (the H → 0 limit of the unknowns when H = 0).
  [[nodiscard]] VectorXd linear(double h) const {
    VectorXd x = VectorXd::Zero(size());
    const double kd = deep() ? depth : k0 * depth;
    const double th = std::isinf(kd) ? 1.0 : std::tanh(kd);
    const double ka = 0.5 * k0 * h;
    for (int m = 0; m <= n_terms; ++m) x[iy(m)] = ka * std::cos(pi * m / n_terms);
    x[ib(1)] = ka / std::sqrt(th);
    const double cur = current * std::sqrt(k0 / g);
    x[iu()] = std::sqrt(th) - (solve_scale() ? cur : 0.0);
    x[iq()] = 0.0;
    x[ir()] = 0.5 * x[iu()] * x[iu()];
    if (solve_scale()) x[is()] = 1.0;
    return x;
  }
};

/// Newton's method; returns the number of iterations on success. Converged when the last step was
/// below 1e-9 (so the iteration is in its quadratic regime) and the residual is below 1e-12; a
/// step-size test alone would stall for large N, where the Jacobian's condition number (≈ 1e5 at
/// N = 32 near breaking) keeps rounding-level steps of ~1e-11 going.
std::optional<int> newton(const Problem& p, VectorXd& x, double& residual_norm) {
  VectorXd f;
  MatrixXd jac;
  constexpr int max_iterations = 40;  // a good start converges in 3-6; more means a bad start
  double last_step = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= max_iterations; ++it) {
    p.residual(x, f, &jac);
    if (!f.allFinite()) return std::nullopt;
    residual_norm = f.lpNorm<Eigen::Infinity>();
    if (last_step < 1e-9 && residual_norm < 1e-12) return it;
    if (it == max_iterations) break;
    const VectorXd dx = jac.partialPivLu().solve(f);
    if (!dx.allFinite()) return std::nullopt;
    x -= dx;
    if (p.solve_scale() && !(x[p.is()] > 0.0)) return std::nullopt;
    last_step = dx.lpNorm<Eigen::Infinity>();
  }
  return std::nullopt;
}

}  // namespace

FentonWave::FentonWave(const FentonParameters& parameters) : params_(parameters) {
  constexpr std::string_view owner = "FentonWave";
  const FentonParameters& P = params_;
  detail::require_positive(owner, "height", P.height, "m");
  detail::require_depth(owner, P.depth);
  detail::require_non_negative(owner, "period", P.period, "s");
  detail::require_non_negative(owner, "length", P.length, "m");
  SEAKEEP_VERIFY((P.period > 0.0) != (P.length > 0.0),
                 "FentonWave: give exactly one of period (= {} s) and length (= {} m); the other must "
                 "be 0",
                 P.period, P.length);
  SEAKEEP_VERIFY(P.criterion == CurrentCriterion::eulerian ||
                     P.criterion == CurrentCriterion::mass_transport,
                 "FentonWave: unknown current criterion {}; valid: eulerian, mass_transport",
                 static_cast<int>(P.criterion));
  detail::require_finite(owner, "current", P.current, "m/s");
  SEAKEEP_VERIFY(P.fourier_terms >= 2 && P.fourier_terms <= 64,
                 "FentonWave: fourier_terms = {} is invalid; valid: 2..64 (10-20 is usual; more for "
                 "waves near breaking or in shallow water)",
                 P.fourier_terms);
  SEAKEEP_VERIFY(P.height_steps >= 0 && P.height_steps <= 1000,
                 "FentonWave: height_steps = {} is invalid; valid: 0 (automatic) to 1000",
                 P.height_steps);
  detail::require_finite(owner, "heading", P.heading, "rad");
  detail::require_finite(owner, "phase", P.phase, "rad");
  detail::require_positive(owner, "gravity", P.gravity, "m/s^2");
  detail::require_positive(owner, "density", P.density, "kg/m^3");
  deep_ = std::isinf(P.depth);

  Problem prob;
  prob.n_terms = P.fourier_terms;
  prob.depth = P.depth;
  prob.period = P.period;
  prob.criterion = P.criterion;
  prob.current = P.current;
  prob.g = P.gravity;
  prob.k0 = P.length > 0.0 ? 2.0 * pi / P.length : waves::wavenumber(2.0 * pi / P.period, P.depth, P.gravity);
  const double length0 = 2.0 * pi / prob.k0;
  const double h_max0 = breaking_height(length0, P.depth);
  if (P.length > 0.0) {
    SEAKEEP_VERIFY(P.height <= h_max0,
                   "FentonWave: height H = {:.6g} m exceeds the breaking limit H_max = {:.6g} m "
                   "(H/H_max = {:.3f}) of a steady wave of length {:.6g} m in depth {} m (Fenton 1990)",
                   P.height, h_max0, P.height / h_max0, P.length, P.depth);
  }
  int steps = P.height_steps;
  // Automatic: steps of at most a tenth of the limiting height (a judgement, not a published rule:
  // Fenton 1988 only advises more steps for higher waves); it costs ≈ 4 Newton iterations a step.
  if (steps == 0) steps = std::max(1, static_cast<int>(std::ceil(10.0 * P.height / h_max0)));

  // Continuation in height: each converged solution, extrapolated linearly in H, starts the next;
  // a failed step is halved (up to 8 times) before giving up.
  VectorXd x_prev = prob.linear(0.0);  // the H = 0 limit
  double h_prev = 0.0;
  VectorXd x_prev2 = x_prev;
  double h_prev2 = 0.0;
  double dh = P.height / steps;
  double residual_norm = 0.0;
  int halvings = 0;
  while (h_prev < P.height * (1.0 - 1e-14)) {
    const double h = std::min(P.height, h_prev + dh);
    prob.height = h;
    const VectorXd guess =
        h_prev > 0.0 ? VectorXd(x_prev + (h - h_prev) / (h_prev - h_prev2) * (x_prev - x_prev2))
                     : prob.linear(h);
    VectorXd x = guess;
    const std::optional<int> its = newton(prob, x, residual_norm);
    if (!its) {
      if (++halvings > 8) {
        const double lam = 2.0 * pi / (prob.k0 * prob.scale(x_prev));
        throw WaveConvergenceError(fmt::format(
            "FentonWave: Newton's method did not converge at height {:.6g} m (target H = {:.6g} m, "
            "N = {} Fourier terms); the last converged height was {:.6g} m; the breaking limit for "
            "the length {:.6g} m reached there is H_max = {:.6g} m (Fenton 1990). Try more height "
            "steps or Fourier terms, or a lower wave",
            h, P.height, P.fourier_terms, h_prev, lam, breaking_height(lam, P.depth)));
      }
      dh *= 0.5;
      continue;
    }
    iterations_ += *its;
    ++steps_used_;
    const double lam = 2.0 * pi / (prob.k0 * prob.scale(x));
    const double h_max = breaking_height(lam, P.depth);
    SEAKEEP_VERIFY(h <= h_max * (1.0 + 1e-9),
                   "FentonWave: height {:.6g} m (target H = {:.6g} m) exceeds the breaking limit "
                   "H_max = {:.6g} m for the length {:.6g} m the wave has reached (Fenton 1990); the "
                   "last valid height was {:.6g} m",
                   h, P.height, h_max, lam, h_prev);
    x_prev2 = x_prev;
    h_prev2 = h_prev;
    x_prev = x;
    h_prev = h;
  }
  prob.height = P.height;
  const VectorXd& x = x_prev;
  residual_ = residual_norm;

  const int n = P.fourier_terms;
  const double s = prob.scale(x);
  k_ = prob.k0 * s;
  kd_ = deep_ ? P.depth : k_ * P.depth;
  sqrt_g_over_k_ = std::sqrt(P.gravity / k_);
  c_ = prob.celerity(x) * sqrt_g_over_k_;
  mean_speed_ = x[prob.iu()] * sqrt_g_over_k_;
  q_nd_ = x[prob.iq()];
  r_nd_ = x[prob.ir()];
  b_.resize(static_cast<std::size_t>(n));
  e_.resize(static_cast<std::size_t>(n));
  exp_m2jkd_.assign(static_cast<std::size_t>(n), 0.0);
  inv_norm_.assign(static_cast<std::size_t>(n), 1.0);
  for (int j = 1; j <= n; ++j) {
    const auto jj = static_cast<std::size_t>(j - 1);
    b_[jj] = x[prob.ib(j)];
    // Discrete cosine transform of the N+1 surface heights (trapezoidal weights ½ at the ends), as
    // Fenton's program prints it; the interpolant uses ½ E_N for cos NX (see e_eval_).
    double sum = 0.5 * (x[prob.iy(0)] + x[prob.iy(n)] * std::cos(j * pi));
    for (int m = 1; m < n; ++m) sum += x[prob.iy(m)] * std::cos(j * m * pi / n);
    e_[jj] = 2.0 * sum / n;
    if (!deep_) {
      exp_m2jkd_[jj] = std::exp(-2.0 * j * kd_);
      inv_norm_[jj] = 1.0 / (1.0 + exp_m2jkd_[jj]);
    }
  }
  e_eval_ = e_;
  e_eval_.back() *= 0.5;
  cos_heading_ = std::cos(P.heading);
  sin_heading_ = std::sin(P.heading);
}

double FentonWave::mass_transport_velocity() const noexcept {
  if (deep_) return eulerian_current();
  return eulerian_current() + wave_volume_flux() / params_.depth;
}

double FentonWave::wave_volume_flux() const noexcept { return q_nd_ * sqrt_g_over_k_ / k_; }

double FentonWave::volume_flux() const noexcept {
  if (deep_) return deep_water;
  return mean_speed_ * params_.depth - wave_volume_flux();
}

double FentonWave::bernoulli_constant_mean_level() const noexcept { return r_nd_ * params_.gravity / k_; }

double FentonWave::bernoulli_constant() const noexcept {
  if (deep_) return deep_water;
  return bernoulli_constant_mean_level() + params_.gravity * params_.depth;
}

double FentonWave::elevation(double x, double y, double t) const noexcept {
  const double theta = k_ * (x * cos_heading_ + y * sin_heading_ - c_ * t) + params_.phase;
  const double c1 = std::cos(theta), s1 = std::sin(theta);
  double cj = 1.0, sj = 0.0, eta = 0.0;
  for (double e : e_eval_) {
    const double cn = cj * c1 - sj * s1;
    sj = sj * c1 + cj * s1;
    cj = cn;
    eta += e * cj;
  }
  return eta / k_;
}

WaveState FentonWave::evaluate(const Vec3& x, double t) const noexcept {
  WaveState out;
  const double xs = x.x() * cos_heading_ + x.y() * sin_heading_;
  const double theta = k_ * (xs - c_ * t) + params_.phase;
  const double c1 = std::cos(theta), s1 = std::sin(theta);
  const double rho = params_.density, g = params_.gravity;
  const double z = x.z();
  const double Y = k_ * z;
  // One pass for the surface, one for the field (cos jθ, sin jθ by rotation).
  double eta_k = 0.0;
  {
    double cj = 1.0, sj = 0.0;
    for (double e : e_eval_) {
      const double cn = cj * c1 - sj * s1;
      sj = sj * c1 + cj * s1;
      cj = cn;
      eta_k += e * cj;
    }
  }
  out.elevation = eta_k / k_;
  if (z > out.elevation) {
    out.dynamic_pressure = rho * g * z;
    return out;
  }
  out.wet = true;
  const double e1 = std::exp(Y);
  const double e2 = deep_ ? 0.0 : std::exp(-(Y + 2.0 * kd_));
  double p1 = 1.0, p2 = 1.0;  // e1^j, e2^j
  double cj = 1.0, sj = 0.0;
  double u_sum = 0.0, v_sum = 0.0, du_dx = 0.0, dv_dx = 0.0, phi_sum = 0.0;
  const std::size_t n = b_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double j = static_cast<double>(i + 1);
    const double cn = cj * c1 - sj * s1;
    sj = sj * c1 + cj * s1;
    cj = cn;
    p1 *= e1;
    p2 *= e2;
    const double Cj = (p1 + p2) * inv_norm_[i];
    const double Sj = (p1 - p2) * inv_norm_[i];
    const double b = b_[i];
    u_sum += j * b * Cj * cj;
    v_sum += j * b * Sj * sj;
    du_dx -= j * j * b * Cj * sj;
    dv_dx += j * j * b * Sj * cj;
    phi_sum += b * Cj * sj;
  }
  const double V = sqrt_g_over_k_;
  const double omega = k_ * c_;
  const double u_frame = (-mean_speed_ / V + u_sum) * V;  // u − c
  const double w = v_sum * V;
  const double u_s = c_ + u_frame;
  out.velocity = Vec3(u_s * cos_heading_, u_s * sin_heading_, w);
  const double du_dt = -omega * V * du_dx;
  out.acceleration = Vec3(du_dt * cos_heading_, du_dt * sin_heading_, -omega * V * dv_dx);
  out.potential = eulerian_current() * xs + V / k_ * phi_sum;
  out.dphi_dt = -omega * V / k_ * u_sum;
  out.total_pressure = rho * (r_nd_ * g / k_ - g * z - 0.5 * (u_frame * u_frame + w * w));
  out.dynamic_pressure = out.total_pressure + rho * g * z;
  return out;
}

}  // namespace seakeep::waves
