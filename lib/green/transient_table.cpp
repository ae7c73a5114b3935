// SPDX-License-Identifier: Apache-2.0
// Construction of TransientKernelTable (method in include/seakeep/green/transient_table.hpp).
#include <seakeep/green/transient_table.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#if defined(SEAKEEP_TABLE_AVX2)
#include <immintrin.h>
#endif

namespace seakeep::green {

namespace {

/// Accurate near-table lanes [H, F/β, F_R/(sβ), F_Z/β] at (μ, λ = β²/4), entire functions of μ and λ
/// (the power series has H even and F, F_R/s, F_Z odd in β): the long-double series (s = 1 gives
/// F_R/s directly) below the large-β switch, the large-β expansion above it.
std::array<double, 4> near_lanes(double mu, double lambda) {
  const double beta = 2.0 * std::sqrt(lambda);
  const double ib = 1.0 / beta;
  if (beta < detail::asymptotic_min_beta) {
    const TransientKernel k = detail::transient_series<long double, true>(mu, 1.0, beta);
    return {k.H, k.F * ib, k.F_R * ib, k.F_Z * ib};
  }
  const double s = std::sqrt((1.0 - mu) * (1.0 + mu));
  const TransientKernel alg = detail::asymptotic_algebraic<true>(mu, 1.0, beta);  // F_R/s
  std::array<double, 4> v{alg.H, alg.F, alg.F_R, alg.F_Z};
  if (!detail::oscillatory_negligible(mu, s, lambda)) {
    const detail::OscillatoryAmplitudes k = detail::asymptotic_oscillatory<true>(mu, s, beta);
    const double e = std::exp(-lambda * mu);
    const detail::Cplx E(e * std::cos(lambda * s), e * std::sin(lambda * s));
    v[0] += detail::imag_of(E * k.H);
    v[1] += detail::imag_of(E * k.F);
    v[2] -= detail::real_of(E * k.R) / s;
    v[3] += detail::imag_of(E * k.Z);
  }
  return {v[0], v[1] * ib, v[2] * ib, v[3] * ib};
}

/// Accurate far-table lanes at (μ, w = 4/β²): the scaled algebraic tails
/// [(H_alg − 1) β², F_alg β³, (F_R,alg/s) β⁷, F_Z,alg β⁵] and the Watson amplitudes
/// [c_H, c_F, c_R, c_Z, d_H, d_F, d_R, d_Z] with X_osc = e^{−λμ} λ^{p_X} (c_X cos λs + d_X sin λs).
/// Near μ = 1, where Watson's series has no accuracy (2λs < 10) and e^{−λμ} makes the part
/// negligible anyway, the amplitudes are frozen at s = 5/λ to keep the fitted function smooth.
std::array<double, 12> far_lanes(double mu, double w) {
  const double beta = 2.0 / std::sqrt(w);
  const double b2 = beta * beta, b3 = b2 * beta, b5 = b3 * b2, b7 = b5 * b2;
  const TransientKernel alg = detail::asymptotic_algebraic<true>(mu, 1.0, beta);
  std::array<double, 12> v{};
  v[0] = (alg.H - 1.0) * b2;
  v[1] = alg.F * b3;
  v[2] = alg.F_R * b7;
  v[3] = alg.F_Z * b5;
  const double lambda = 0.25 * b2;
  double s = std::sqrt((1.0 - mu) * (1.0 + mu));
  double m = mu;
  if (2.0 * lambda * s < 10.0) {
    s = 5.0 / lambda;
    m = std::sqrt((1.0 - s) * (1.0 + s));
  }
  const detail::OscillatoryAmplitudes k = detail::asymptotic_oscillatory<true>(m, s, beta);
  const double l12 = 0.5 * beta, l32 = l12 * lambda;
  v[4] = k.H.im;
  v[5] = k.F.im / l12;
  v[6] = -k.R.re / l32;
  v[7] = k.Z.im / l32;
  v[8] = k.H.re;
  v[9] = k.F.re / l12;
  v[10] = k.R.im / l32;
  v[11] = k.Z.re / l32;
  return v;
}

/// Chebyshev points of the first kind (fit nodes) and Lobatto points (check grid) on [−1, 1].
std::vector<double> first_kind_nodes(int n) {
  std::vector<double> x(static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= n; ++k) x[static_cast<std::size_t>(k)] = std::cos(seakeep::pi * (k + 0.5) / (n + 1));
  return x;
}

std::vector<double> check_nodes(int n) {
  // Lobatto points of degree n + 1 plus the midpoints between them: edges, corners and interior.
  std::vector<double> x;
  const int m = n + 1;
  for (int k = 0; k <= m; ++k) {
    x.push_back(std::cos(seakeep::pi * k / m));
    if (k < m) x.push_back(std::cos(seakeep::pi * (k + 0.5) / m));
  }
  return x;
}

/// Fits Σ c_ij T_i(x) T_j(y) to f at the first-kind nodes; c laid out [i][j][lane].
template <int L>
std::vector<double> fit_patch(int nx, int ny, const std::function<std::array<double, L>(double, double)>& f) {
  const std::vector<double> xs = first_kind_nodes(nx), ys = first_kind_nodes(ny);
  std::vector<std::array<double, L>> vals(xs.size() * ys.size());
  for (std::size_t a = 0; a < xs.size(); ++a)
    for (std::size_t b = 0; b < ys.size(); ++b) vals[a * ys.size() + b] = f(xs[a], ys[b]);
  std::vector<double> c(static_cast<std::size_t>((nx + 1) * (ny + 1) * L), 0.0);
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const double wgt = (i == 0 ? 1.0 : 2.0) * (j == 0 ? 1.0 : 2.0) / ((nx + 1) * (ny + 1));
      for (std::size_t a = 0; a < xs.size(); ++a) {
        const double ti = std::cos(i * seakeep::pi * (static_cast<double>(a) + 0.5) / (nx + 1));
        for (std::size_t b = 0; b < ys.size(); ++b) {
          const double tj = std::cos(j * seakeep::pi * (static_cast<double>(b) + 0.5) / (ny + 1));
          for (int l = 0; l < L; ++l)
            c[static_cast<std::size_t>((i * (ny + 1) + j) * L + l)] += wgt * ti * tj * vals[a * ys.size() + b][l];
        }
      }
    }
  }
  return c;
}

}  // namespace

TransientKernelTable::TransientKernelTable(double tolerance, double near_strip_width, int far_strips) {
#if defined(SEAKEEP_TABLE_AVX2)
  __builtin_cpu_init();
  avx2_ = __builtin_cpu_supports("avx2") != 0;
#endif
  near_width_ = near_strip_width;
  near_inv_width_ = 1.0 / near_strip_width;
  const double lambda_max = 0.25 * small_beta_max * small_beta_max;
  const int near_strips = static_cast<int>(std::ceil(lambda_max / near_strip_width - 1e-9));
  far_strips_ = far_strips;
  const double w_max = 4.0 / (small_beta_max * small_beta_max);
  far_width_ = w_max / far_strips;
  far_inv_width_ = 1.0 / far_width_;
  index_.assign(static_cast<std::size_t>((near_strips + far_strips) * mu_cells), 0u);
  far_index_offset_ = static_cast<std::size_t>(near_strips * mu_cells);

  const std::vector<double> cx_mu = check_nodes(std::max(near_deg_mu, far_deg_mu));
  const std::vector<double> cx_y = check_nodes(std::max(near_deg_lambda, far_deg_w));
  // Values above β = 60 are checked at β = 60's accuracy (the error target is stated for β ≤ 60).
  constexpr double lambda_cap = 900.0;

  // Near strips: values directly.
  for (int js = 0; js < near_strips; ++js) {
    const double b1 = std::min(lambda_max, (js + 1) * near_width_);
    const double bc = near_width_ * (js + 0.5), bh = 0.5 * near_width_;
    std::function<void(int, int)> build = [&](int depth, int first_cell) {
      const int ncell = mu_cells >> depth;
      const double m0 = static_cast<double>(first_cell) / mu_cells;
      const double m1 = static_cast<double>(first_cell + ncell) / mu_cells;
      const double mc = 0.5 * (m0 + m1), mh = 0.5 * (m1 - m0);
      const std::vector<double> c = fit_patch<4>(near_deg_mu, near_deg_lambda, [&](double x, double y) {
        return near_lanes(mc + mh * x, bc + bh * y);
      });
      double worst = 0.0;
      for (double x : cx_mu) {
        for (double y : cx_y) {
          const double mu = mc + mh * x, lambda = bc + bh * y;
          if (lambda > b1 || lambda <= 0.0) continue;
          const std::array<double, 4> e = near_lanes(mu, lambda);
          double v[4];
          detail::chebyshev_patch<near_deg_mu, near_deg_lambda, 4>(c.data(), x, y, v);
          const double s = std::sqrt((1.0 - mu) * (1.0 + mu));
          const double beta = 2.0 * std::sqrt(lambda);
          for (int l = 0; l < 4; ++l) {
            const double scale = l == 0 ? 1.0 : (l == 2 ? s * beta : beta);
            worst = std::max(worst, scale * std::fabs(v[l] - e[static_cast<std::size_t>(l)]) /
                                        std::max(1.0, scale * std::fabs(e[static_cast<std::size_t>(l)])));
          }
        }
      }
      if (worst > tolerance && depth < max_mu_depth) {
        build(depth + 1, first_cell);
        build(depth + 1, first_cell + ncell / 2);
        return;
      }
      build_error_ = std::max(build_error_, worst);
      const std::size_t offset = data_.size();
      data_.insert(data_.end(), {mc, 1.0 / mh, 0.0, 0.0});
      data_.insert(data_.end(), c.begin(), c.end());
      ++near_patches_;
      for (int k = 0; k < ncell; ++k)
        index_[static_cast<std::size_t>(js * mu_cells + first_cell + k)] = static_cast<std::uint32_t>(offset);
    };
    build(0, 0);
  }

  // Far strips: scaled algebraic tails and Watson amplitudes.
  for (int js = 0; js < far_strips; ++js) {
    const double wc = far_width_ * (js + 0.5), wh = 0.5 * far_width_;
    std::function<void(int, int)> build = [&](int depth, int first_cell) {
      const int ncell = mu_cells >> depth;
      const double m0 = static_cast<double>(first_cell) / mu_cells;
      const double m1 = static_cast<double>(first_cell + ncell) / mu_cells;
      const double mc = 0.5 * (m0 + m1), mh = 0.5 * (m1 - m0);
      const std::vector<double> c = fit_patch<12>(far_deg_mu, far_deg_w, [&](double x, double y) {
        return far_lanes(mc + mh * x, wc + wh * y);
      });
      std::vector<double> alg(c.size() / 3), osc(2 * c.size() / 3);
      for (std::size_t q = 0; q < c.size() / 12; ++q) {
        for (std::size_t l = 0; l < 4; ++l) alg[q * 4 + l] = c[q * 12 + l];
        for (std::size_t l = 0; l < 8; ++l) osc[q * 8 + l] = c[q * 12 + 4 + l];
      }
      double worst = 0.0, osc_size = 0.0;
      for (double x : cx_mu) {
        for (double y : cx_y) {
          const double mu = mc + mh * x, w = wc + wh * y;
          if (w <= 0.0) continue;
          const std::array<double, 12> e = far_lanes(mu, w);
          double a[4], o[8];
          detail::chebyshev_patch<far_deg_mu, far_deg_w, 4>(alg.data(), x, y, a);
          detail::chebyshev_patch<far_deg_mu, far_deg_w, 8>(osc.data(), x, y, o);
          const double ib = 0.5 * std::sqrt(w), ib2 = ib * ib;
          const double s = std::sqrt((1.0 - mu) * (1.0 + mu));
          const double alg_scale[4] = {ib2, ib2 * ib, s * ib2 * ib2 * ib2 * ib, ib2 * ib2 * ib};
          const double lambda = 1.0 / w, lc = std::min(lambda, lambda_cap);
          const double decay = lambda * mu > osc_cutoff ? 0.0 : std::exp(-lambda * mu);
          const double osc_scale[4] = {decay, decay * std::sqrt(lc), decay * lc * std::sqrt(lc),
                                       decay * lc * std::sqrt(lc)};
          for (std::size_t l = 0; l < 4; ++l) {
            const double value = std::fabs(e[l] * alg_scale[l] + (l == 0 ? 1.0 : 0.0));
            const double err = std::fabs(a[l] - e[l]) * alg_scale[l] +
                               osc_scale[l] * (std::fabs(o[l] - e[4 + l]) + std::fabs(o[4 + l] - e[8 + l]));
            worst = std::max(worst, err / std::max(1.0, value));
            osc_size = std::max(osc_size, osc_scale[l] * (std::fabs(e[4 + l]) + std::fabs(e[8 + l])));
          }
        }
      }
      if (worst > tolerance && depth < max_mu_depth) {
        build(depth + 1, first_cell);
        build(depth + 1, first_cell + ncell / 2);
        return;
      }
      build_error_ = std::max(build_error_, worst);
      const bool has_osc = osc_size > 1e-3 * tolerance;
      const std::size_t offset = data_.size();
      data_.insert(data_.end(), {mc, 1.0 / mh, has_osc ? 1.0 : 0.0, 0.0});
      data_.insert(data_.end(), alg.begin(), alg.end());
      if (has_osc) {
        // Stored lane order c_F, c_R, c_Z, d_F, d_R, d_Z, c_H, d_H (H last: the memory sums skip it).
        constexpr std::size_t order[8] = {1, 2, 3, 5, 6, 7, 0, 4};
        for (std::size_t q = 0; q < osc.size() / 8; ++q)
          for (std::size_t l = 0; l < 8; ++l) data_.push_back(osc[q * 8 + order[l]]);
      }
      ++far_patches_;
      for (int k = 0; k < ncell; ++k)
        index_[far_index_offset_ + static_cast<std::size_t>(js * mu_cells + first_cell + k)] =
            static_cast<std::uint32_t>(offset);
    };
    build(0, 0);
  }
}

namespace {

/// Points per pass of evaluate_memory_batch (its work arrays live on the stack).
constexpr std::size_t batch_chunk = 64;

/// The arguments of the near table at (R[k], Z[k], t), as TransientKernelTable::evaluate_impl forms
/// them: 1/r0, μ = −Z/r0 clamped to [0, 1], s = min(1, |R|/r0), √(g/r0) and β = t √(g/r0). Only
/// points with 0 < β < small_beta_max use them (the others take evaluate_memory), so the clamps
/// may treat NaN and signed zeros differently from std::fmin/fmax there.
void near_arguments(const double* R, const double* Z, std::size_t n, double t, double g, double* inv_r0, double* mu,
                    double* s, double* sg, double* beta) noexcept {
  for (std::size_t k = 0; k < n; ++k) {
    const double r0 = std::sqrt(R[k] * R[k] + Z[k] * Z[k]);
    const double inv = 1.0 / r0;
    const double m = -Z[k] * inv;
    inv_r0[k] = inv;
    mu[k] = m > 0.0 ? (m < 1.0 ? m : 1.0) : 0.0;
    const double sk = std::fabs(R[k]) * inv;
    s[k] = sk < 1.0 ? sk : 1.0;
    sg[k] = std::sqrt(g * inv);
    beta[k] = t * sg[k];
  }
}

#if defined(SEAKEEP_TABLE_AVX2)
/// near_arguments four points at a time: the same IEEE operations per point (sqrt, division,
/// multiplies and adds are correctly rounded in either form; target avx2 enables no FMA).
__attribute__((target("avx2"))) void near_arguments_avx2(const double* R, const double* Z, std::size_t n, double t,
                                                         double g, double* inv_r0, double* mu, double* s, double* sg,
                                                         double* beta) noexcept {
  const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  const __m256d vg = _mm256_set1_pd(g), vt = _mm256_set1_pd(t);
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d r = _mm256_loadu_pd(R + k), z = _mm256_loadu_pd(Z + k);
    const __m256d r0 = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(r, r), _mm256_mul_pd(z, z)));
    const __m256d inv = _mm256_div_pd(one, r0);
    // max(x, 0) then min(·, 1): maxpd/minpd return their second operand for a NaN.
    const __m256d m = _mm256_min_pd(_mm256_max_pd(_mm256_mul_pd(_mm256_xor_pd(z, sign), inv), zero), one);
    const __m256d sk = _mm256_min_pd(_mm256_mul_pd(_mm256_andnot_pd(sign, r), inv), one);
    const __m256d root = _mm256_sqrt_pd(_mm256_mul_pd(vg, inv));
    _mm256_storeu_pd(inv_r0 + k, inv);
    _mm256_storeu_pd(mu + k, m);
    _mm256_storeu_pd(s + k, sk);
    _mm256_storeu_pd(sg + k, root);
    _mm256_storeu_pd(beta + k, _mm256_mul_pd(vt, root));
  }
  near_arguments(R + k, Z + k, n - k, t, g, inv_r0 + k, mu + k, s + k, sg + k, beta + k);
}
#endif

}  // namespace

template <bool wide>
void TransientKernelTable::batch_impl(const double* R, const double* Z, std::size_t count, double t, double g,
                                      double* Gf_t, double* dGft_dR, double* dGft_dZ) const noexcept {
  double inv_r0[batch_chunk], mu[batch_chunk], s[batch_chunk], sg[batch_chunk], beta[batch_chunk];
  double x[batch_chunk], y[batch_chunk];
  const double* patch[batch_chunk];
  std::size_t near[batch_chunk];
  for (std::size_t begin = 0; begin < count; begin += batch_chunk) {
    const std::size_t n = std::min(batch_chunk, count - begin);
    const double* r = R + begin;
    const double* z = Z + begin;
#if defined(SEAKEEP_TABLE_AVX2)
    if constexpr (wide) {
      near_arguments_avx2(r, z, n, t, g, inv_r0, mu, s, sg, beta);
    } else {
      near_arguments(r, z, n, t, g, inv_r0, mu, s, sg, beta);
    }
#else
    near_arguments(r, z, n, t, g, inv_r0, mu, s, sg, beta);
#endif
    // The near points' patches and patch coordinates (kernel_impl's near branch); the rest as
    // evaluate_memory takes them.
    std::size_t nn = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (t > 0.0 && beta[k] > 0.0 && beta[k] < small_beta_max) {
        const double m = mu[k];
        const int cell = m >= 1.0 ? mu_cells - 1 : static_cast<int>(m * mu_cells);
        const double lambda = 0.25 * beta[k] * beta[k];
        const int strip = static_cast<int>(lambda * near_inv_width_);
        const double* p = data_.data() + index_[static_cast<std::size_t>(strip * mu_cells + cell)];
        patch[nn] = p + header;
        x[nn] = (m - p[0]) * p[1];
        y[nn] = (lambda - near_width_ * (strip + 0.5)) * (2.0 * near_inv_width_);
        near[nn++] = k;
      } else {
        const TransientGreen o = evaluate_impl<false, wide>(r[k], z[k], t, g);
        Gf_t[begin + k] = o.Gf_t;
        dGft_dR[begin + k] = o.dGft_dR;
        dGft_dZ[begin + k] = o.dGft_dZ;
      }
    }
    for (std::size_t j = 0; j < nn; ++j) {
      const std::size_t k = near[j];
      double v[4];
#if defined(SEAKEEP_TABLE_AVX2)
      if constexpr (wide) {
        detail::chebyshev_patch4_avx2<near_deg_mu, near_deg_lambda>(patch[j], x[j], y[j], v);
      } else {
        detail::chebyshev_patch<near_deg_mu, near_deg_lambda, 4>(patch[j], x[j], y[j], v);
      }
#else
      detail::chebyshev_patch<near_deg_mu, near_deg_lambda, 4>(patch[j], x[j], y[j], v);
#endif
      // kernel_impl's F, F_R, F_Z and evaluate_impl's scaling, operation for operation.
      const double b = beta[k];
      const double F = b * v[1];
      const double F_R = (s[k] * b) * v[2];
      const double F_Z = b * v[3];
      const double scale_t = 2.0 * sg[k] * inv_r0[k];
      Gf_t[begin + k] = scale_t * F;
      dGft_dR[begin + k] = scale_t * inv_r0[k] * F_R;
      dGft_dZ[begin + k] = scale_t * inv_r0[k] * F_Z;
    }
  }
}

#if defined(SEAKEEP_TABLE_AVX2)
void TransientKernelTable::batch_avx2(const double* R, const double* Z, std::size_t count, double t, double g,
                                      double* Gf_t, double* dGft_dR, double* dGft_dZ) const noexcept {
  batch_impl<true>(R, Z, count, t, g, Gf_t, dGft_dR, dGft_dZ);
}
#endif

void TransientKernelTable::evaluate_memory_batch(const double* R, const double* Z, std::size_t count, double t,
                                                 double g, double* Gf_t, double* dGft_dR,
                                                 double* dGft_dZ) const noexcept {
#if defined(SEAKEEP_TABLE_AVX2)
  if (avx2_) {
    batch_avx2(R, Z, count, t, g, Gf_t, dGft_dR, dGft_dZ);
    return;
  }
#endif
  batch_impl<false>(R, Z, count, t, g, Gf_t, dGft_dR, dGft_dZ);
}

}  // namespace seakeep::green
