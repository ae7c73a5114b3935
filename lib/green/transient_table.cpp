// SPDX-License-Identifier: Apache-2.0
// Construction of TransientKernelTable (method in include/seakeep/green/transient_table.hpp).
#include <seakeep/green/transient_table.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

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

}  // namespace seakeep::green
