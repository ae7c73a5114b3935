// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The transient (memory) part of the free-surface Green function of Singh & Sen (2007) eqs. (9)–(11)
/// (Lin & Yue 1990), with the derivatives a time-domain BEM needs.
///
/// Definitions (exactly these signs and factors; METHOD.md §3), with R the horizontal distance,
/// Z = z + ζ ≤ 0 and t the time lag t − τ ≥ 0:
///   Gf   = 2 ∫0^∞ [1 − cos(√(gk) t)] e^{kZ} J0(kR) dk,
///   Gf_t = ∂Gf/∂t = 2 ∫0^∞ √(gk) sin(√(gk) t) e^{kZ} J0(kR) dk,
///   dGft_dR = ∂Gf_t/∂R,  dGft_dZ = ∂Gf_t/∂Z.
/// Non-dimensional form: r0 = √(R² + Z²), μ = −Z/r0 = cos θ, s = R/r0 = sin θ, β = t √(g/r0):
///   Gf = (2/r0) H(μ,β),  Gf_t = 2 √(g/r0³) F(μ,β),
///   dGft_dR = 2 √g r0^{-5/2} F_R(μ,β),  dGft_dZ = 2 √g r0^{-5/2} F_Z(μ,β), where
///   H   = ∫0^∞ [1 − cos(β√κ)] e^{−μκ} J0(sκ) dκ,     F   = ∂H/∂β = ∫0^∞ √κ sin(β√κ) e^{−μκ} J0(sκ) dκ,
///   F_Z = ∫0^∞ κ^{3/2} sin(β√κ) e^{−μκ} J0(sκ) dκ,   F_R = −∫0^∞ κ^{3/2} sin(β√κ) e^{−μκ} J1(sκ) dκ.
///
/// Method (chosen by measurement, see benchmarks/README.md):
/// 1. β ≤ 8: the convergent power series (from ∫ κ^n e^{−κ cos θ} J_m(κ sin θ) dκ = (n−m)! P_n^m(cos θ),
///    Gradshteyn & Ryzhik 6.624), F = Σ_m (−1)^m β^{2m+1} (m+1)! P_{m+1}(μ)/(2m+1)!, in double; its
///    terms peak near e^{β²/4}, so rounding costs ≲ 1e-16·e^{β²/4}·m² ≈ 1e-8 at β = 8.
/// 2. 8 < β < 9.25: the same series in long double (x87 extended, ε ≈ 5.4e-20).
/// 3. β ≥ 9.25: a large-β expansion derived for seakeep (no published form was used):
///    e^{−μκ}J0(sκ) = (1/π)∫0^π e^{−κ a(φ)} dφ with a = μ + i s cos φ reduces the κ integral to
///    Dawson's function of z = β/(2√a). Splitting Dawson's function into its algebraic asymptotic series
///    and its exponential (Stokes) part gives F = F_alg + F_osc:
///    - F_alg = −2 Σ_{k≥0} (2k+2)! P_k(μ)/(k! β^{2k+3}) (Laplace's integral (1/π)∫ a^k dφ = P_k(μ)),
///      the non-oscillating tail, summed to its smallest term (error ≈ e^{−β²/4});
///    - F_osc = (1/√π) Im ∫0^{π/2} A(a) e^{−β²/(4a)} dφ, the waterline wave that oscillates like
///      e^{−μβ²/4} cos(β² s/4 + …) and does not decay at μ = 0. The exact rational substitution
///      p = 1/a − e^{−iθ} makes the exponent linear (e^{−λp}, λ = β²/4) and Watson's lemma gives
///      e^{−λe^{−iθ}} √c Σ_k g_k Γ(k+½) λ^{−k−½}, whose coefficients follow a three-term recurrence
///      (B(p) = (1+e^{iθ}p)^{1/2}(1+ip/(2s))^{−1/2}). This is uniform down to μ = 0 (the hard region);
///      it is dropped where e^{−λμ} makes it negligible (λμ > 45, or 2λs < 10 where Watson's series
///      has no accuracy left, i.e. μ ≳ 0.98 at β ≈ 9.25, where its true size is ≲ 1e-7).
/// Measured error against the multiprecision series reference (tests/green), |err|/max(1,|value|),
/// worst over H, F, F_R, F_Z: ≤ 1.8e-7 for β ≤ 8 (near μ = 1, β ≈ 8), ≤ 1.4e-7 for 8 < β ≤ 9.3,
/// ≤ 1e-8 for 10 ≤ β ≤ 60 at any μ including μ ∈ {0, 1e-4, 1e-3}; map in benchmarks/README.md.
/// Cost: ≈ 0.2–0.5 µs per evaluation (2.5 µs in the long-double patch), see benchmarks/README.md.
/// This is the slow-but-accurate path; TransientKernelTable (transient_table.hpp) is the tabulated
/// fast path built from it, with transient_green(table, R, Z, t, g) as its dimensional wrapper.
#include <cmath>

#include <seakeep/core/constants.hpp>

namespace seakeep::green {

/// Non-dimensional transient kernel values at (μ, β): H (for Gf), F (for Gf_t) and F_R, F_Z (for
/// ∂Gf_t/∂R and ∂Gf_t/∂Z); definitions in the file comment.
struct TransientKernel {
  double H = 0.0;    ///< H(μ, β) [-]; Gf = (2/r0) H
  double F = 0.0;    ///< F = ∂H/∂β [-]; Gf_t = 2 √(g/r0³) F
  double F_R = 0.0;  ///< F_R(μ, β) [-]; ∂Gf_t/∂R = 2 √g r0^{-5/2} F_R
  double F_Z = 0.0;  ///< F_Z(μ, β) [-]; ∂Gf_t/∂Z = 2 √g r0^{-5/2} F_Z
};

/// Dimensional transient Green function values at (R, Z, t): Gf [1/m], Gf_t [1/(m s)],
/// dGft_dR and dGft_dZ [1/(m² s)]; definitions in the file comment.
struct TransientGreen {
  double Gf = 0.0;       ///< Gf [1/m] (left 0 by TransientKernelTable::evaluate_memory)
  double Gf_t = 0.0;     ///< ∂Gf/∂t [1/(m s)]
  double dGft_dR = 0.0;  ///< ∂Gf_t/∂R [1/(m² s)]
  double dGft_dZ = 0.0;  ///< ∂Gf_t/∂Z [1/(m² s)]
};

namespace detail {

/// Minimal complex arithmetic for the kernel: std::complex's operator* calls __muldc3 (C99 Annex G
/// inf/NaN rules) unless -fcx-limited-range, which cost ~4× here; no infinities occur in this use.
struct Cplx {
  double re = 0.0, im = 0.0;
  constexpr Cplx() = default;
  constexpr Cplx(double r, double i = 0.0) : re(r), im(i) {}
};
constexpr Cplx operator+(Cplx a, Cplx b) { return {a.re + b.re, a.im + b.im}; }
constexpr Cplx operator-(Cplx a, Cplx b) { return {a.re - b.re, a.im - b.im}; }
constexpr Cplx operator*(Cplx a, Cplx b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
constexpr Cplx operator*(double a, Cplx b) { return {a * b.re, a * b.im}; }
constexpr Cplx operator/(Cplx a, double b) { return {a.re / b, a.im / b}; }
inline Cplx& operator+=(Cplx& a, Cplx b) { return a = a + b; }
constexpr double imag_of(Cplx a) { return a.im; }
constexpr double real_of(Cplx a) { return a.re; }
inline double abs1(Cplx a) { return std::fabs(a.re) + std::fabs(a.im); }  // cheap norm for stopping

/// Below this β the double-precision power series is used (rounding ≲ 1e-8 there).
inline constexpr double series_double_max_beta = 8.0;
/// From this β on the large-β expansion is used: the measured crossover where its truncation error
/// (≈ 1e-7 at β = 9.25, 1e-9 at β = 10) meets the long-double series' rounding (≈ 4e-8 at β = 9.25).
inline constexpr double asymptotic_min_beta = 9.25;

/// Power series for β < 9.25 in the arithmetic Real (double or long double); needs s = √(1−μ²).
template <class Real, bool with_derivatives>
inline TransientKernel transient_series(double mu_d, double s_d, double beta_d) noexcept {
  const Real mu = mu_d;
  const Real beta = beta_d;
  const Real beta2 = beta * beta;
  // Legendre P_n and P'_n for n = m+1, m+2 (P'_{m+1} kept for the derivative recurrence).
  Real p1 = mu;                                  // P_{m+1}
  Real p2 = (Real(3) * mu * mu - Real(1)) / 2;   // P_{m+2}
  Real dp1 = 1;                                  // P'_{m+1}
  Real dp2 = Real(3) * mu;                       // P'_{m+2}
  Real a = beta;                                 // (−1)^m β^{2m+1} (m+1)!/(2m+1)!
  Real h = 0, f = 0, fr = 0, fz = 0;
  const Real peak = beta2 / 4;
  for (int m = 0; m < 400; ++m) {
    const Real rm = m;
    f += a * p1;
    if constexpr (with_derivatives) {
      h += a * beta * p1 / (2 * (rm + 1));
      fz += a * (rm + 2) * p2;
      fr += a * dp2;
    }
    // Stop once past the peak of the terms and the largest remaining factor (P'_{m+2} ≤ (m+2)(m+3)/2)
    // can no longer change the sums.
    const Real bound = std::fabs(a) * (rm + 3) * (rm + 3);
    if (rm > peak && bound < Real(1e-18)) break;
    // Advance: Bonnet's recurrence and P'_{n+1} = P'_{n−1} + (2n+1) P_n.
    const Real p3 = ((2 * rm + 5) * mu * p2 - (rm + 2) * p1) / (rm + 3);
    const Real dp3 = dp1 + (2 * rm + 5) * p2;
    p1 = p2;
    p2 = p3;
    dp1 = dp2;
    dp2 = dp3;
    a = -a * beta2 * (rm + 2) / ((2 * rm + 2) * (2 * rm + 3));
  }
  TransientKernel out;
  out.F = static_cast<double>(f);
  if constexpr (with_derivatives) {
    out.H = static_cast<double>(h);
    out.F_Z = static_cast<double>(fz);
    out.F_R = static_cast<double>(-Real(s_d) * fr);
  }
  return out;
}

/// Algebraic (non-oscillating) tail of the large-β expansion, F_alg = −2 Σ (2k+2)! P_k(μ)/(k! β^{2k+3})
/// and its H, F_R, F_Z companions, summed to the smallest term (the divergent series' optimal truncation).
template <bool with_derivatives>
inline TransientKernel asymptotic_algebraic(double mu, double s, double beta) noexcept {
  const double beta2 = beta * beta;
  TransientKernel out;
  // c_k = (2k+2)!/(k! β^{2k+3}).
  double pkm1 = 0.0, pk = 1.0;     // P_{k−1}, P_k
  double dpkm1 = 0.0, dpk = 0.0;   // P'_{k−1}, P'_k
  double c = 2.0 / (beta2 * beta);
  double h = 0.0, f = 0.0, fz = 0.0, fr = 0.0;
  double last = 1e300;
  for (int k = 0; k < 200; ++k) {
    const double rk = k;
    const double size = c * (rk + 1.0) * (rk + 1.0);
    if (size > last) break;  // the divergent series: stop at its smallest term
    last = size;
    f += c * pk;
    if constexpr (with_derivatives) {
      h += c * beta / (2.0 * rk + 2.0) * pk;
      fz += c * rk * pkm1;
      fr += c * dpkm1;
    }
    if (size < 1e-13 * (1.0 + std::fabs(f))) break;
    const double pkp1 = ((2.0 * rk + 1.0) * mu * pk - rk * pkm1) / (rk + 1.0);
    const double dpkp1 = dpkm1 + (2.0 * rk + 1.0) * pk;
    pkm1 = pk;
    pk = pkp1;
    dpkm1 = dpk;
    dpk = dpkp1;
    c *= (2.0 * rk + 3.0) * (2.0 * rk + 4.0) / ((rk + 1.0) * beta2);
  }
  out.F = -2.0 * f;
  if constexpr (with_derivatives) {
    out.H = 1.0 + 2.0 * h;
    out.F_Z = 2.0 * fz;
    out.F_R = 2.0 * s * fr;
  }
  return out;
}

/// Complex amplitudes K of the oscillatory (waterline) part of the large-β expansion, without its
/// factor e^{−λμ} e^{iλs} (λ = β²/4): H_osc = Im(E K_H), F_osc = Im(E K_F), F_Z,osc = Im(E K_Z),
/// F_R,osc = −Re(E K_R) with E = e^{−λμ + iλs}. Valid where 2λs ≥ 10 (Watson's series has accuracy).
struct OscillatoryAmplitudes {
  Cplx H, F, R, Z;
};

template <bool with_derivatives>
inline OscillatoryAmplitudes asymptotic_oscillatory(double mu, double s, double beta) noexcept {
  using C = Cplx;
  const double lambda = 0.25 * beta * beta;
  const C alpha(mu, s);                 // e^{iθ}
  const C delta(0.0, 0.5 / s);          // i/(2s)
  const C eps(std::sqrt(0.5 * (1.0 + mu)), -std::sqrt(0.5 * (1.0 - mu)));  // e^{−iθ/2}
  // Moments M_j = Σ_k b_k Γ(k+j+½) λ^{−k−j−½}, b_k the Taylor coefficients of B(p).
  C m0(0.0), m1(0.0), m2(0.0), m3(0.0);
  {
    const double sqrt_pi = 1.7724538509055160273;  // Γ(½)
    C b_prev(0.0), b(1.0);
    double tk = sqrt_pi / std::sqrt(lambda);       // Γ(k+½) λ^{−k−½}
    const C half_diff = 0.5 * (alpha - delta);
    const C sum_ad = alpha + delta;
    const C prod_ad = alpha * delta;
    double t1 = tk * 0.5 / lambda;
    double t2 = t1 * 1.5 / lambda;
    double t3 = t2 * 2.5 / lambda;
    double last = 1e300;
    for (int k = 0; k < 60; ++k) {
      const double rk = k;
      const double size = abs1(b) * t3 * lambda * lambda;
      if (size > last) break;
      last = size;
      m0 += b * tk;
      m1 += b * t1;
      m2 += b * t2;
      m3 += b * t3;
      // Converged once the next term's share of F_R, F_Z (∝ λ² M_3 ~ |b_k| Γ(k+7/2) λ^{−k−3/2}) is
      // below 1e-17 of their size (≈ √π λ^{−1}·|M_0|√λ ...): size < 1e-17 |M_0| / λ.
      if (size < 1e-17 * abs1(m0) / lambda) break;
      const C b_next = ((half_diff - sum_ad * rk) * b - prod_ad * (rk - 1.0) * b_prev) / (rk + 1.0);
      b_prev = b;
      b = b_next;
      tk = t1;
      t1 = t2;
      t2 = t3;
      t3 *= (rk + 3.5) / lambda;
    }
  }
  // Prefactor √c / √2 with √c = e^{i(θ−π/4)}/√s = e^{iθ} (1 − i)/√(2s), and 1/√π.
  const double mag = 1.0 / (2.0 * std::sqrt(s * seakeep::pi));
  const C pre = mag * (alpha * C(1.0, -1.0));
  const C eps2 = eps * eps;
  const C eps3 = eps2 * eps;
  const C eps5 = eps3 * eps2;
  const C pw1_f = m0 + alpha * m1;
  OscillatoryAmplitudes out;
  out.F = pre * (eps3 * m0 - 2.0 * lambda * eps5 * pw1_f);
  if constexpr (with_derivatives) {
    out.H = pre * (beta * eps3 * m0);
    const C eps7 = eps5 * eps2;
    const C eps9 = eps7 * eps2;
    const C alpha2 = alpha * alpha;
    const C pw1 = pw1_f;
    const C pw2 = m0 + 2.0 * alpha * m1 + alpha2 * m2;
    const C pw3 = m0 + 3.0 * alpha * m1 + 3.0 * alpha2 * m2 + alpha2 * alpha * m3;
    const C c1 = 1.5 * eps5;
    const C c2 = -6.0 * lambda * eps7;
    const C c3 = 2.0 * lambda * lambda * eps9;
    const C gz = c1 * pw1 + c2 * pw2 + c3 * pw3;
    // (1 − t) factor of the J1 kernel: t = c p/(1 + e^{iθ} p), c = −i e^{2iθ}/s.
    const C q1 = m1;
    const C q2 = m1 + alpha * m2;
    const C q3 = m1 + 2.0 * alpha * m2 + alpha2 * m3;
    const C cfac = C(0.0, -1.0) * alpha2 / s;
    const C gr = gz - cfac * (c1 * q1 + c2 * q2 + c3 * q3);
    out.Z = pre * gz;
    out.R = pre * gr;
  }
  return out;
}

/// Where the oscillatory part is dropped: negligible where e^{−λμ} is, or beyond Watson's reach near μ = 1.
inline bool oscillatory_negligible(double mu, double s, double lambda) noexcept {
  return lambda * mu > 45.0 || 2.0 * lambda * s < 10.0;
}

/// Large-β expansion (β ≥ 9.25): algebraic tail plus the Watson-lemma oscillatory part.
template <bool with_derivatives>
inline TransientKernel transient_asymptotic(double mu, double s, double beta) noexcept {
  const double lambda = 0.25 * beta * beta;
  TransientKernel out = asymptotic_algebraic<with_derivatives>(mu, s, beta);
  if (oscillatory_negligible(mu, s, lambda)) return out;
  const OscillatoryAmplitudes k = asymptotic_oscillatory<with_derivatives>(mu, s, beta);
  const double e = std::exp(-lambda * mu);
  const Cplx E(e * std::cos(lambda * s), e * std::sin(lambda * s));
  out.F += imag_of(E * k.F);
  if constexpr (with_derivatives) {
    out.H += imag_of(E * k.H);
    out.F_Z += imag_of(E * k.Z);
    out.F_R -= real_of(E * k.R);
  }
  return out;
}

template <bool with_derivatives>
inline TransientKernel transient_kernel_impl(double mu, double s, double beta) noexcept {
  if (!(beta > 0.0)) return TransientKernel{};
  if (beta <= series_double_max_beta) return transient_series<double, with_derivatives>(mu, s, beta);
  if (beta < asymptotic_min_beta) return transient_series<long double, with_derivatives>(mu, s, beta);
  return transient_asymptotic<with_derivatives>(mu, s, beta);
}

}  // namespace detail

/// H, F, F_R and F_Z at μ ∈ [0, 1] (clamped), β ≥ 0; |error| ≤ 1e-6·max(1,|value|) for β ≤ 60
/// (measured, see benchmarks/README.md), and the large-β expansion keeps that beyond.
inline TransientKernel transient_kernel(double mu, double beta) noexcept {
  mu = mu < 0.0 ? 0.0 : (mu > 1.0 ? 1.0 : mu);
  const double s = std::sqrt((1.0 - mu) * (1.0 + mu));
  return detail::transient_kernel_impl<true>(mu, s, beta);
}

/// F(μ, β) alone (cheaper than transient_kernel when no derivatives are needed).
inline double transient_F(double mu, double beta) noexcept {
  mu = mu < 0.0 ? 0.0 : (mu > 1.0 ? 1.0 : mu);
  const double s = std::sqrt((1.0 - mu) * (1.0 + mu));
  return detail::transient_kernel_impl<false>(mu, s, beta).F;
}

/// Gf, Gf_t, ∂Gf_t/∂R, ∂Gf_t/∂Z at horizontal distance R ≥ 0, Z = z + ζ ≤ 0, time lag t ≥ 0 and
/// gravity g. At r0 = √(R²+Z²) = 0 the values are 0 for t = 0 and +∞/NaN otherwise (singular).
inline TransientGreen transient_green(double R, double Z, double t,
                                      double g = seakeep::default_gravity) noexcept {
  const double r0 = std::hypot(R, Z);
  TransientGreen out;
  if (!(t > 0.0)) return out;
  const double mu = r0 > 0.0 ? std::fmin(1.0, std::fmax(0.0, -Z / r0)) : 0.0;
  const double s = r0 > 0.0 ? std::fmin(1.0, std::fabs(R) / r0) : 1.0;
  const double beta = t * std::sqrt(g / r0);
  const TransientKernel k = detail::transient_kernel_impl<true>(mu, s, beta);
  const double inv_r0 = 1.0 / r0;
  const double scale_t = 2.0 * std::sqrt(g * inv_r0) * inv_r0;
  out.Gf = 2.0 * inv_r0 * k.H;
  out.Gf_t = scale_t * k.F;
  out.dGft_dR = scale_t * inv_r0 * k.F_R;
  out.dGft_dZ = scale_t * inv_r0 * k.F_Z;
  return out;
}

}  // namespace seakeep::green
