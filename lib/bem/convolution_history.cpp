// SPDX-License-Identifier: Apache-2.0
#include <seakeep/bem/convolution_history.hpp>

#include <seakeep/core/state_archive.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <seakeep/core/error.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/green/transient.hpp>

#include "adaptive_panel_rule.hpp"

namespace seakeep::bem {

bool kernel_table_pays_off(Index panels, int steps) {
  return static_cast<double>(panels) * static_cast<double>(panels) * steps > 5e6;
}

namespace {

/// Gauss–Legendre nodes and weights on [0, 1] for 1..4 points (Abramowitz & Stegun 25.4.30).
void gauss_01(int q, std::array<double, 4>& x, std::array<double, 4>& w) {
  static constexpr double nodes[4][4] = {{0.0}, {-0.5773502691896257645}, {-0.7745966692414833770, 0.0},
                                         {-0.8611363115940525752, -0.3399810435848562648}};
  static constexpr double weights[4][4] = {{2.0}, {1.0}, {0.5555555555555555556, 0.8888888888888888889},
                                           {0.3478548451374538574, 0.6521451548625461426}};
  for (int k = 0; k < q; ++k) {
    const int h = k < (q + 1) / 2 ? k : q - 1 - k;
    const double t = k < (q + 1) / 2 ? nodes[q - 1][h] : -nodes[q - 1][h];
    x[static_cast<std::size_t>(k)] = 0.5 * (1.0 + t);
    w[static_cast<std::size_t>(k)] = 0.5 * weights[q - 1][h];
  }
}

/// Points (x, y, z, weight·area) of a q×q Gauss rule on the bilinear map of a panel (a triangle as
/// a quadrilateral with its last corner repeated, the Duffy collapse).
std::vector<Eigen::Vector4d> panel_rule(const Vec3* c, int corners, int q) {
  std::array<double, 4> x{}, w{};
  gauss_01(q, x, w);
  const Vec3 v0 = c[0], v1 = c[1], v2 = c[2], v3 = corners == 4 ? c[3] : c[2];
  std::vector<Eigen::Vector4d> out;
  for (int a = 0; a < q; ++a) {
    for (int b = 0; b < q; ++b) {
      const double u = x[static_cast<std::size_t>(a)], v = x[static_cast<std::size_t>(b)];
      const Vec3 p = (1 - u) * (1 - v) * v0 + u * (1 - v) * v1 + u * v * v2 + (1 - u) * v * v3;
      const Vec3 du = (1 - v) * (v1 - v0) + v * (v2 - v3);
      const Vec3 dv = (1 - u) * (v3 - v0) + u * (v2 - v1);
      const double jac = du.cross(dv).norm();
      out.emplace_back(p.x(), p.y(), p.z(), jac * w[static_cast<std::size_t>(a)] * w[static_cast<std::size_t>(b)]);
    }
  }
  return out;
}

/// Calls add(point, weight·area) over the source panel of a near pair: the adaptive rule's cells
/// (by_adaptive) or the panel's fixed Gauss points; returns the kernel evaluations that takes.
template <class Add>
std::size_t near_pair_points(bool by_adaptive, const std::array<Vec3, 4>& corners,
                             const std::vector<Eigen::Vector4d>& points, const Vec3& p, double shift, double resolution,
                             Add& add) {
  if (by_adaptive) return detail::adaptive_panel_rule(corners, p, shift, resolution, add);
  for (const Eigen::Vector4d& s : points) add(s.head<3>(), s[3]);
  return points.size();
}

}  // namespace

ConvolutionHistory::ConvolutionHistory(const BemPanels& panels, const HistoryOptions& options)
    : panels_(panels), options_(options) {
  SEAKEEP_VERIFY(std::isfinite(options.dt) && options.dt > 0.0, "time step dt = {} s: must be positive", options.dt);
  SEAKEEP_VERIFY(options.steps >= 1, "history length {} steps: must be at least 1", options.steps);
  SEAKEEP_VERIFY(std::isfinite(options.g) && options.g > 0.0, "gravity g = {}: must be positive", options.g);
  if (!std::isfinite(options.speed)) {
    throw ParameterError(fmt::format("convolution history: forward speed U = {} m/s must be finite", options.speed));
  }
  SEAKEEP_VERIFY(options.near_quadrature >= 1 && options.near_quadrature <= 4,
                 "near-field quadrature {} points per side: must be 1..4", options.near_quadrature);
  const auto n = static_cast<std::size_t>(panels.size());
  const auto ns = static_cast<std::size_t>(panels.source_count());
  const bool moving = options.speed != 0.0;
  SEAKEEP_VERIFY(options.block_size >= 1, "memory-sum block size {} steps: must be at least 1", options.block_size);
  const bool single = options.storage == CoefficientStorage::single_precision;
  const std::size_t held = options.cache ? static_cast<std::size_t>(options.steps) : 1;
  bytes_required_ = (n * ns * (moving ? 2 : 1) + ns * ns) * (single ? sizeof(float) : sizeof(double)) * held;
  // The rest of what a run of this history holds, for one right-hand side (TransientSolver): the
  // influence matrices with their LU factors (2 N·sources + 2 sources² doubles), the weighted source
  // strengths of every step (sources × (steps + 1), double and, with single storage, float), and
  // the memory sum's block partial sums (the block and its 16 chunks, 3 kinds).
  const auto steps_held = static_cast<std::size_t>(options.steps) + 1;
  const auto block = static_cast<std::size_t>(options.block_size);
  const std::size_t kind_rows = n * (moving ? 2 : 1) + ns;
  bytes_solver_ = (2 * n * ns + 2 * ns * ns) * sizeof(double) +
                  ns * steps_held * (sizeof(double) + (single ? sizeof(float) : 0)) +
                  17 * kind_rows * block * sizeof(double);
  if (bytes_required_ + bytes_solver_ > options.memory_budget_bytes) {
    const double mib = 1048576.0;
    const std::size_t per_step = bytes_required_ / held;
    const std::string fit =
        bytes_solver_ >= options.memory_budget_bytes
            ? std::string("even the influence matrices do not fit: use fewer panels")
            : fmt::format(
                  "to fit: a record of at most {} steps ({:.6g} s at dt = {} s) with these panels, or at most about {} "
                  "panels for this record{}",
                  options.cache ? (options.memory_budget_bytes - bytes_solver_) / std::max<std::size_t>(per_step, 1) : 0,
                  static_cast<double>(options.cache ? (options.memory_budget_bytes - bytes_solver_) / std::max<std::size_t>(per_step, 1) : 0) * options.dt,
                  options.dt,
                  static_cast<std::size_t>(static_cast<double>(ns) *
                                           std::sqrt(static_cast<double>(options.memory_budget_bytes) /
                                                     static_cast<double>(bytes_required_ + bytes_solver_))),
                  single ? "" : fmt::format(", or single-precision storage (history {:.1f} MiB)", 0.5 * static_cast<double>(bytes_required_) / mib));
    throw ResourceError(fmt::format(
        "convolution history: {} panels ({} on the lid) × {} steps need {:.1f} MiB of memory coefficients ({} "
        "matrices a step in {} precision) and {:.1f} MiB for the influence matrices and the memory sum, {:.1f} MiB in "
        "all, over the budget of {:.1f} MiB; {}; or raise the budget",
        ns, ns - n, options.steps, static_cast<double>(bytes_required_) / mib, moving ? 3 : 2,
        single ? "single" : "double", static_cast<double>(bytes_solver_) / mib,
        static_cast<double>(bytes_required_ + bytes_solver_) / mib,
        static_cast<double>(options.memory_budget_bytes) / mib, fit));
  }
  const std::size_t slots = options.cache ? static_cast<std::size_t>(options.steps) + 1 : 1;
  for (int k = 0; k < (moving ? 3 : 2); ++k) {
    if (single) {
      single_[static_cast<std::size_t>(k)].resize(slots);
    } else {
      double_[static_cast<std::size_t>(k)].resize(slots);
    }
  }
  ready_.assign(static_cast<std::size_t>(options.steps) + 1, 0);
  if (moving && options.waterline_integral && !panels.mesh.waterline.empty()) {
    // Waterline line integral of eq. (12). Derivation (earth frame, Neumann–Kelvin linearisation:
    // the mean wetted surface S_B(τ) and its waterline Γ(τ) translate at U e_x; King, Beck & Magee
    // 1988; Lin & Yue 1990). Let φ be the exterior and φ' an interior potential (inside S_B, below
    // the interior waterplane W), both harmonic and satisfying φ_ττ + g φ_z = 0 on their parts of
    // z = 0, with φ = φ' on S_B and σ = ∂φ/∂n − ∂φ'/∂n (n out of the body, into the fluid). Green's
    // identity for φ and ∂G/∂τ on D(τ) (fluid) and on D'(τ) (interior), integrated over 0 < τ < t:
    // on z = 0 the free-surface conditions of φ and G turn φ ∂_z G_τ − G_τ ∂_z φ into
    // −(1/g) ∂_τ(φ G_ττ − φ_τ G_τ). Reynolds' theorem on the moving areas F(τ) (free surface, whose
    // boundary Γ moves at −U_N along its outward normal −N̄) and W(τ) (boundary velocity +U_N along
    // +N̄), U_N = U·N̄, leaves after the time integration (rest at τ = 0; the τ = t terms are the
    // zero-speed ones) the line terms −(1/g) ∫dτ ∮_Γ [(φ − φ') G_ττ − (φ − φ')_τ G_τ] U_N dL. On Γ,
    // φ − φ' = 0 at every τ on points moving with the body, so (∂_τ + U ∂_x)(φ − φ') = 0 and, its
    // tangential derivatives vanishing, (φ − φ')_τ = −U n_x σ = −U_n σ. With G_τ = −Gf_t this gives
    //   φ = −(1/4π) { ∬ σ G0 dS + ∫0^t dτ [ ∬ σ Gf_t dS − (1/g) ∮_Γ σ Gf_t U_N U_n dL ] },
    // the paper's (12), with n, N̄ out of the body (the paper's n, N̄ both point into the body; the
    // product U_N U_n is unchanged). Discretised with the σ of the panel each segment bounds, at
    // the segment's midpoint (one-point rule, as the panels).
    const geometry::WaterlineGeometry w = geometry::waterline_geometry(panels.mesh);
    const double u2 = options.speed * options.speed;
    for (Index s = 0; s < w.lengths.size(); ++s) {
      const int panel = w.panels[static_cast<std::size_t>(s)];
      if (panel < 0 || w.lengths[s] <= 0.0) continue;
      const double weight = u2 * w.normals(s, 0) * panels.normals(panel, 0) * w.lengths[s] / (4.0 * pi * options.g);
      line_point_.emplace_back(0.5 * (w.start.row(s) + w.end.row(s)).transpose());
      line_point_.back().z() = 0.0;
      line_panel_.push_back(panel);
      line_weight_.push_back(weight);
    }
  }
  SEAKEEP_VERIFY(!options.near_adaptive || (std::isfinite(options.near_resolution) && options.near_resolution > 0.0),
                 "near-field resolution {}: must be positive", options.near_resolution);
  SEAKEEP_VERIFY(!options.near_adaptive || (std::isfinite(options.near_adaptive_threshold) && options.near_adaptive_threshold >= 0.0),
                 "near-field adaptive threshold {}: must be non-negative", options.near_adaptive_threshold);
  if (options.near_adaptive || options.near_quadrature > 1) {
    source_points_.resize(ns);
    source_radius_.resize(ns);
    source_corners_.resize(ns);
    for (std::size_t j = 0; j < ns; ++j) {
      const bool lid = j >= n;
      const geometry::PanelMesh& m = lid ? panels.lid_mesh : panels.mesh;
      const Index p = lid ? static_cast<Index>(j - n) : static_cast<Index>(j);
      Vec3 c[4];
      const int k = m.corner_count(p);
      const Vec3 centre = lid ? Vec3(panels.lid_collocation.row(p).transpose()) : Vec3(panels.collocation.row(p).transpose());
      double radius = 0.0;
      for (int i = 0; i < k; ++i) {
        c[i] = m.corner(p, i);
        radius = std::max(radius, (c[i] - centre).norm());
      }
      source_points_[j] = panel_rule(c, k, options.near_quadrature);
      source_radius_[j] = radius;
      source_corners_[j] = {c[0], c[1], c[2], k == 4 ? c[3] : c[2]};
    }
  }
}

void ConvolutionHistory::use_kernel_table(const green::TransientKernelTable* table) {
  SEAKEEP_VERIFY(evaluations_ == 0, "convolution history: the kernel can only be chosen before the first lag is computed");
  options_.kernel_table = table;
}

const Eigen::MatrixXd& ConvolutionHistory::widened(MemoryKind kind, int lag) {
  const auto k = static_cast<std::size_t>(kind);
  if (options_.storage == CoefficientStorage::double_precision) return coefficients(kind, lag);
  compute(lag);
  // Single storage: a double copy, remade when another lag is asked for (or the only slot changed).
  if (widened_lag_[k] != lag || !options_.cache) {
    widened_[k] = single_[k][slot(lag)].cast<double>();
    widened_lag_[k] = lag;
  }
  return widened_[k];
}

const Eigen::MatrixXd& ConvolutionHistory::normal(int lag) { return widened(MemoryKind::normal, lag); }

const Eigen::MatrixXd& ConvolutionHistory::potential(int lag) { return widened(MemoryKind::potential, lag); }

const Eigen::MatrixXd& ConvolutionHistory::gradient_x(int lag) {
  SEAKEEP_VERIFY(options_.speed != 0.0, "convolution history: ∂φ/∂x coefficients are kept only with forward speed");
  return widened(MemoryKind::gradient_x, lag);
}

const Eigen::MatrixXd& ConvolutionHistory::coefficients(MemoryKind kind, int lag) {
  SEAKEEP_VERIFY(options_.storage == CoefficientStorage::double_precision,
                 "convolution history: double coefficients asked of single-precision storage");
  SEAKEEP_VERIFY(kind != MemoryKind::gradient_x || options_.speed != 0.0,
                 "convolution history: ∂φ/∂x coefficients are kept only with forward speed");
  compute(lag);
  return double_[static_cast<std::size_t>(kind)][slot(lag)];
}

const Eigen::MatrixXf& ConvolutionHistory::coefficients_single(MemoryKind kind, int lag) {
  SEAKEEP_VERIFY(options_.storage == CoefficientStorage::single_precision,
                 "convolution history: single coefficients asked of double-precision storage");
  SEAKEEP_VERIFY(kind != MemoryKind::gradient_x || options_.speed != 0.0,
                 "convolution history: ∂φ/∂x coefficients are kept only with forward speed");
  compute(lag);
  return single_[static_cast<std::size_t>(kind)][slot(lag)];
}

void ConvolutionHistory::prefill(int last_lag) {
  SEAKEEP_VERIFY(last_lag >= 0 && last_lag <= options_.steps, "convolution history: lag {} outside 0..{}", last_lag,
                 options_.steps);
  for (int lag = options_.cache ? 1 : last_lag; lag >= 1 && lag <= last_lag; ++lag) compute(lag);
}

// The adaptive rule where the source panel is large against its image distance from p (the top
// cell of adaptive_panel_rule exceeds near_adaptive_threshold × its acceptance size).
bool ConvolutionHistory::needs_adaptive(Index j, const Vec3& p, double shift) const {
  const auto& v = source_corners_[static_cast<std::size_t>(j)];
  const double side = std::max({(v[1] - v[0]).norm(), (v[2] - v[3]).norm(), (v[3] - v[0]).norm(), (v[2] - v[1]).norm()});
  const Vec3 c = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  const double dx = p.x() - c.x() + shift, dy = p.y() - c.y(), dz = p.z() + c.z();
  const double rho = std::max(std::sqrt(dx * dx + dy * dy + dz * dz) - source_radius_[static_cast<std::size_t>(j)], -p.z());
  return side > options_.near_adaptive_threshold * options_.near_resolution * rho;
}

void ConvolutionHistory::compute(int lag) {
  SEAKEEP_VERIFY(lag >= 1 && lag <= options_.steps, "convolution history: lag {} outside 1..{}", lag, options_.steps);
  const auto l = static_cast<std::size_t>(lag);
  if (options_.cache ? ready_[l] != 0 : held_lag_ == lag) return;
  const Index n = panels_.size();
  const Index ns = panels_.source_count();
  const bool single = options_.storage == CoefficientStorage::single_precision;
  // Double storage computes in place; single storage through the double working matrices.
  Eigen::MatrixXd& cn = single ? work_[0] : double_[0][slot(lag)];
  Eigen::MatrixXd& cp = single ? work_[1] : double_[1][slot(lag)];
  cn.resize(n, ns);
  cp.resize(ns, ns);
  const bool moving = options_.speed != 0.0;
  Eigen::MatrixXd* cx = moving ? (single ? &work_[2] : &double_[2][slot(lag)]) : nullptr;
  if (moving) cx->resize(n, ns);
  const double t = lag * options_.dt;
  // The source moved U t less than the field point since it was shed: x_p − x_q gains U t.
  const double shift = options_.speed * t;
  const double g = options_.g;
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  const auto point = [&](Index i) -> Vec3 {
    return i < n ? Vec3(panels_.collocation.row(i).transpose()) : Vec3(panels_.lid_collocation.row(i - n).transpose());
  };
  const auto kernel = [&](double r, double z) {
    return options_.kernel_table != nullptr ? options_.kernel_table->evaluate(r, z, t, g) : green::transient_green(r, z, t, g);
  };
  const bool near_rule = !source_radius_.empty();
  const bool adaptive = options_.near_adaptive;
  std::size_t extra = 0;
#pragma omp parallel for schedule(static) reduction(+ : extra)
  for (Index j = 0; j < ns; ++j) {
    const Vec3 q = point(j);
    const double area = j < n ? panels_.areas[j] : panels_.lid_areas[j - n];
    const double weight = -inv_4pi * area;
    const double near2 = near_rule ? std::pow(options_.near_ratio * source_radius_[static_cast<std::size_t>(j)], 2) : 0.0;
    for (Index i = 0; i < ns; ++i) {
      const Vec3 p = point(i);
      const Vec3 ni = i < n ? Vec3(panels_.normals.row(i).transpose()) : Vec3::UnitZ();
      const double dx0 = p.x() - q.x() + shift, dy0 = p.y() - q.y(), z0 = p.z() + q.z();
      const bool near = near_rule && dx0 * dx0 + dy0 * dy0 + z0 * z0 < near2;
      const bool by_adaptive = near && adaptive && needs_adaptive(j, p, shift);
      // Near pairs by the adaptive or the fixed Gauss rule; with near_quadrature = 1 the others by
      // the centroid below (bit for bit the rule before the adaptive one existed).
      if (by_adaptive || (near && options_.near_quadrature > 1)) {
        double sum_n = 0.0, sum_p = 0.0, sum_x = 0.0;
        const auto add = [&](const Vec3& s, double w) {
          const double dx = p.x() - s.x() + shift, dy = p.y() - s.y();
          const double r = std::hypot(dx, dy);
          const green::TransientGreen k = kernel(r, p.z() + s.z());
          const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
          sum_n += w * (k.dGft_dR * dr_dn + k.dGft_dZ * ni.z());
          sum_p += w * k.Gf_t;
          if (moving && i < n && r > 0.0) sum_x += w * k.dGft_dR * dx / r;
        };
        extra += near_pair_points(by_adaptive, source_corners_[static_cast<std::size_t>(j)],
                                  source_points_[static_cast<std::size_t>(j)], p, shift, options_.near_resolution, add);
        if (i < n) cn(i, j) = -inv_4pi * sum_n;
        if (moving && i < n) (*cx)(i, j) = -inv_4pi * sum_x;
        cp(i, j) = -inv_4pi * sum_p;
        continue;
      }
      const double r = std::hypot(dx0, dy0);
      const green::TransientGreen k = kernel(r, z0);
      if (i < n) {
        const double dr_dn = r > 0.0 ? (dx0 * ni.x() + dy0 * ni.y()) / r : 0.0;
        cn(i, j) = weight * (k.dGft_dR * dr_dn + k.dGft_dZ * ni.z());
        if (moving) (*cx)(i, j) = r > 0.0 ? weight * k.dGft_dR * dx0 / r : 0.0;
      }
      cp(i, j) = weight * k.Gf_t;
    }
  }
  // Waterline line integral (derivation in the constructor): sources at the segment midpoints.
  const auto segments = static_cast<Index>(line_panel_.size());
  if (segments > 0) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < ns; ++i) {
      const Vec3 p = point(i);
      const Vec3 ni = i < n ? Vec3(panels_.normals.row(i).transpose()) : Vec3::UnitZ();
      for (Index s = 0; s < segments; ++s) {
        const Vec3& c = line_point_[static_cast<std::size_t>(s)];
        const Index j = line_panel_[static_cast<std::size_t>(s)];
        const double w = line_weight_[static_cast<std::size_t>(s)];
        const double dx = p.x() - c.x() + shift, dy = p.y() - c.y();
        const double r = std::hypot(dx, dy);
        const green::TransientGreen k = kernel(r, p.z());
        cp(i, j) += w * k.Gf_t;
        if (i < n) {
          const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
          cn(i, j) += w * (k.dGft_dR * dr_dn + k.dGft_dZ * ni.z());
          if (moving && r > 0.0) (*cx)(i, j) += w * k.dGft_dR * dx / r;
        }
      }
    }
  }
  evaluations_ += static_cast<std::size_t>(ns) * static_cast<std::size_t>(ns + segments) + extra;
  if (single) {
    for (int k = 0; k < (moving ? 3 : 2); ++k) {
      single_[static_cast<std::size_t>(k)][slot(lag)] = work_[static_cast<std::size_t>(k)].cast<float>();
    }
  }
  if (options_.cache) {
    ready_[l] = 1;
  } else {
    held_lag_ = lag;
  }
}

Eigen::MatrixXd ConvolutionHistory::field_potential(const Points& points, int lag) {
  SEAKEEP_VERIFY(lag >= 1 && lag <= options_.steps, "convolution history: lag {} outside 1..{}", lag, options_.steps);
  const Index n = panels_.size();
  const Index ns = panels_.source_count();
  const Index k_count = points.rows();
  const double t = lag * options_.dt;
  const double shift = options_.speed * t;  // as compute(): x_p − x_q gains U t
  const double g = options_.g;
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  const auto kernel = [&](double r, double z) {
    return options_.kernel_table != nullptr ? options_.kernel_table->evaluate(r, z, t, g) : green::transient_green(r, z, t, g);
  };
  const bool near_rule = !source_radius_.empty();
  Eigen::MatrixXd out(k_count, ns);
  std::size_t extra = 0;
  // compute()'s potential rows with the point p in place of a collocation point.
#pragma omp parallel for schedule(static) reduction(+ : extra)
  for (Index j = 0; j < ns; ++j) {
    const Vec3 q = j < n ? Vec3(panels_.collocation.row(j).transpose()) : Vec3(panels_.lid_collocation.row(j - n).transpose());
    const double weight = -inv_4pi * (j < n ? panels_.areas[j] : panels_.lid_areas[j - n]);
    const double near2 = near_rule ? std::pow(options_.near_ratio * source_radius_[static_cast<std::size_t>(j)], 2) : 0.0;
    for (Index i = 0; i < k_count; ++i) {
      const Vec3 p = points.row(i).transpose();
      const double dx0 = p.x() - q.x() + shift, dy0 = p.y() - q.y(), z0 = p.z() + q.z();
      const bool near = near_rule && dx0 * dx0 + dy0 * dy0 + z0 * z0 < near2;
      const bool by_adaptive = near && options_.near_adaptive && needs_adaptive(j, p, shift);
      if (by_adaptive || (near && options_.near_quadrature > 1)) {
        double sum = 0.0;
        const auto add = [&](const Vec3& s, double w) {
          sum += w * kernel(std::hypot(p.x() - s.x() + shift, p.y() - s.y()), p.z() + s.z()).Gf_t;
        };
        extra += near_pair_points(by_adaptive, source_corners_[static_cast<std::size_t>(j)],
                                  source_points_[static_cast<std::size_t>(j)], p, shift, options_.near_resolution, add);
        out(i, j) = -inv_4pi * sum;
      } else {
        out(i, j) = weight * kernel(std::hypot(dx0, dy0), z0).Gf_t;
      }
    }
  }
  // The waterline line integral, as in compute().
  for (std::size_t s = 0; s < line_panel_.size(); ++s) {
    const Vec3& c = line_point_[s];
    for (Index i = 0; i < k_count; ++i) {
      const double dx = points(i, 0) - c.x() + shift, dy = points(i, 1) - c.y();
      out(i, line_panel_[s]) += line_weight_[s] * kernel(std::hypot(dx, dy), points(i, 2)).Gf_t;
    }
  }
  evaluations_ += static_cast<std::size_t>(k_count) * (static_cast<std::size_t>(ns) + line_panel_.size()) + extra;
  return out;
}

MemoryConvolution::MemoryConvolution(ConvolutionHistory& history, Index columns, int block_size)
    : history_(history), columns_(columns), block_(block_size == 0 ? history.options().block_size : block_size) {
  SEAKEEP_VERIFY(columns >= 1, "memory convolution: {} right-hand sides: must be at least 1", columns);
  SEAKEEP_VERIFY(block_ >= 1, "memory convolution: block size {} steps: must be at least 1", block_);
  kinds_ = {MemoryKind::normal, MemoryKind::potential};
  if (history.moving()) kinds_.push_back(MemoryKind::gradient_x);
  const Index ns = history.sources();
  const Index total = (static_cast<Index>(history.options().steps) + 1) * columns;
  weighted_ = Eigen::MatrixXd::Zero(ns, total);
  if (history.options().storage == CoefficientStorage::single_precision) {
    weighted_single_ = Eigen::MatrixXf::Zero(ns, total);
  }
  for (MemoryKind k : kinds_) {
    partial_[static_cast<std::size_t>(k)] = Eigen::MatrixXd::Zero(history.rows(k), block_ * columns);
  }
  sums_.normal = Eigen::MatrixXd::Zero(history.rows(MemoryKind::normal), columns);
  sums_.potential = Eigen::MatrixXd::Zero(history.rows(MemoryKind::potential), columns);
  if (history.moving()) sums_.gradient_x = Eigen::MatrixXd::Zero(history.rows(MemoryKind::gradient_x), columns);
}

void MemoryConvolution::push(const Eigen::Ref<const Eigen::MatrixXd>& sigma, double weight) {
  SEAKEEP_VERIFY(pushed_ <= history_.options().steps, "memory convolution: step {} beyond the history length {}",
                 pushed_, history_.options().steps);
  SEAKEEP_VERIFY(sigma.rows() == history_.sources() && sigma.cols() == columns_,
                 "memory convolution: source strengths {} × {}, expected {} × {}", sigma.rows(), sigma.cols(),
                 history_.sources(), columns_);
  const Index c0 = static_cast<Index>(pushed_) * columns_;
  weighted_.middleCols(c0, columns_) = weight * sigma;
  if (weighted_single_.size() > 0) weighted_single_.middleCols(c0, columns_) = weighted_.middleCols(c0, columns_).cast<float>();
  ++pushed_;
}

void MemoryConvolution::add_product(MemoryKind kind, int lag, Index source_col, Index cols,
                                    Eigen::Ref<Eigen::MatrixXd> out) {
  if (weighted_single_.size() > 0) {
    // Float products (twice the SIMD width), accumulated in double across lags.
    const Eigen::MatrixXf& c = history_.coefficients_single(kind, lag);
    if (cols == 1) {
      out.col(0) += (c * weighted_single_.col(source_col)).cast<double>();
    } else {
      out += (c * weighted_single_.middleCols(source_col, cols)).cast<double>();
    }
  } else {
    out.noalias() += history_.coefficients(kind, lag) * weighted_.middleCols(source_col, cols);
  }
}

void MemoryConvolution::far_part(int block_start) {
  const int steps = history_.options().steps;
  const int m0 = block_start;
  const int bend = std::min(block_, steps - m0 + 1);  // steps of this block that exist
  const Index width = static_cast<Index>(bend) * columns_;
  for (MemoryKind k : kinds_) partial_[static_cast<std::size_t>(k)].leftCols(width).setZero();
  const int max_lag = std::min(steps, m0 + bend - 1);
  // Lag L reaches the block's steps b ∈ [max(0, L − M0), min(bend, L)) with sources already known
  // (m = M0 + b − L < M0): one product of C^L with that many consecutive weighted strengths.
  const auto range = [&](int lag, int& lo, int& hi) {
    lo = std::max(0, lag - m0);
    hi = std::min(bend, lag);
  };
  if (m0 == 0) return;  // no source is known before the first block
  const bool single = history_.options().storage == CoefficientStorage::single_precision;
  if (!history_.options().cache) {
    // Re-compute: each lag once for the block (its kernel evaluations are parallel), every kind.
    for (int lag = 1; lag <= max_lag; ++lag) {
      int lo = 0, hi = 0;
      range(lag, lo, hi);
      if (lo >= hi) continue;
      for (MemoryKind k : kinds_) {
        add_product(k, lag, static_cast<Index>(m0 + lo - lag) * columns_, static_cast<Index>(hi - lo) * columns_,
                    partial_[static_cast<std::size_t>(k)].middleCols(static_cast<Index>(lo) * columns_,
                                                                     static_cast<Index>(hi - lo) * columns_));
      }
    }
    return;
  }
  // Cached: compute any missing lag first (serially; compute() is parallel inside), then split
  // the lags into a fixed number of chunks of consecutive lags, each summed in lag order into its
  // own partial sums by one thread (Eigen's products run single-threaded inside the parallel
  // region), the chunks then added in chunk order. The chunks do not depend on the thread count, so
  // neither does the rounding: 1, 2 or 16 threads give bit-identical sums. (Per-thread partial sums,
  // as before, grouped the lags by thread: 1 and 2 threads differed from the 10th digit at Fn 0.2.)
  for (int lag = 1; lag <= max_lag; ++lag) {
    if (single) {
      (void)history_.coefficients_single(MemoryKind::normal, lag);
    } else {
      (void)history_.coefficients(MemoryKind::normal, lag);
    }
  }
  constexpr int lag_chunks = 16;
  const auto chunk_begin = [&](int c) { return 1 + static_cast<int>((static_cast<long long>(c) * max_lag) / lag_chunks); };
  std::array<std::array<Eigen::MatrixXd, 3>, lag_chunks> local;
#pragma omp parallel for schedule(dynamic, 1)
  for (int c = 0; c < lag_chunks; ++c) {
    const int first = chunk_begin(c), last = chunk_begin(c + 1);  // lags [first, last)
    if (first >= last) continue;
    std::array<Eigen::MatrixXd, 3>& mine = local[static_cast<std::size_t>(c)];
    for (MemoryKind k : kinds_) mine[static_cast<std::size_t>(k)] = Eigen::MatrixXd::Zero(history_.rows(k), width);
    for (int lag = first; lag < last; ++lag) {
      int lo = 0, hi = 0;
      range(lag, lo, hi);
      if (lo >= hi) continue;
      for (MemoryKind k : kinds_) {
        add_product(k, lag, static_cast<Index>(m0 + lo - lag) * columns_, static_cast<Index>(hi - lo) * columns_,
                    mine[static_cast<std::size_t>(k)].middleCols(static_cast<Index>(lo) * columns_,
                                                                 static_cast<Index>(hi - lo) * columns_));
      }
    }
  }
  for (const auto& mine : local) {
    for (MemoryKind k : kinds_) {
      if (mine[static_cast<std::size_t>(k)].size() > 0) partial_[static_cast<std::size_t>(k)].leftCols(width) += mine[static_cast<std::size_t>(k)];
    }
  }
}

const MemorySums& MemoryConvolution::sums() {
  const int m = pushed_;
  if (sums_step_ == m) return sums_;
  SEAKEEP_VERIFY(m <= history_.options().steps, "memory convolution: step {} beyond the history length {}", m,
                 history_.options().steps);
  const int b = m % block_;
  const int m0 = m - b;
  if (far_done_ != m0) {
    far_part(m0);
    far_done_ = m0;
  }
  for (MemoryKind k : kinds_) {
    Eigen::MatrixXd& out = k == MemoryKind::normal ? sums_.normal : k == MemoryKind::potential ? sums_.potential : sums_.gradient_x;
    out = partial_[static_cast<std::size_t>(k)].middleCols(static_cast<Index>(b) * columns_, columns_);
    // Lags shorter than the step's place in the block: sources inside the block, per step.
    for (int lag = 1; lag <= b; ++lag) add_product(k, lag, static_cast<Index>(m - lag) * columns_, columns_, out);
  }
  sums_step_ = m;
  return sums_;
}

void MemoryConvolution::save_state(StateWriter& out) const {
  out.section("bem.memory_convolution");
  out.put(static_cast<std::int64_t>(columns_));
  out.put(static_cast<std::int64_t>(block_));
  out.put(static_cast<std::int64_t>(pushed_));
  out.put(static_cast<std::int64_t>(far_done_));
  out.put(Eigen::MatrixXd(weighted_.leftCols(static_cast<Index>(pushed_) * columns_)));
  for (MemoryKind k : kinds_) out.put(partial_[static_cast<std::size_t>(k)]);
}

void MemoryConvolution::restore_state(StateReader& in) {
  in.section("bem.memory_convolution");
  in.expect("memory-sum columns", static_cast<std::int64_t>(columns_));
  in.expect("memory-sum block size", static_cast<std::int64_t>(block_));
  const std::int64_t pushed = in.get_int();
  const std::int64_t far_done = in.get_int();
  if (pushed < 0 || pushed > history_.options().steps + 1 || far_done < -1 || far_done > pushed) {
    throw CheckpointError(fmt::format("{}: memory convolution at step {} (block {}) does not fit a history of {} steps",
                                      in.what(), pushed, far_done, history_.options().steps));
  }
  const Index width = static_cast<Index>(pushed) * columns_;
  weighted_.leftCols(width) = in.get_matrix("the weighted source strengths", history_.sources(), width);
  weighted_.rightCols(weighted_.cols() - width).setZero();
  if (weighted_single_.size() > 0) {
    weighted_single_.leftCols(width) = weighted_.leftCols(width).cast<float>();
    weighted_single_.rightCols(weighted_single_.cols() - width).setZero();
  }
  for (MemoryKind k : kinds_) {
    Eigen::MatrixXd& p = partial_[static_cast<std::size_t>(k)];
    p = in.get_matrix("the memory partial sums", p.rows(), p.cols());
  }
  pushed_ = static_cast<int>(pushed);
  far_done_ = static_cast<int>(far_done);
  sums_step_ = -1;
}

}  // namespace seakeep::bem
