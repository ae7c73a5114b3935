// SPDX-License-Identifier: Apache-2.0
#include <seakeep/bem/body_nonlinear_solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <vector>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/green/rankine.hpp>
#include <seakeep/green/transient.hpp>

#include "adaptive_panel_rule.hpp"

namespace seakeep::bem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// One step's sources: the panel centroids with strength −(1/4π) a_j w σ_j and, at speed, the
/// waterline segment midpoints (z = 0) with w U² N̄_x n_x L_s/(4π g) σ of their panel (derivation of the
/// line term in convolution_history.cpp); per panel the corners and near-pair data. w: the step's
/// trapezoidal weight.
PastSurface make_past_surface(const BemPanels& panels, const BodyNonlinearOptions& options, const Eigen::VectorXd& sigma,
                              double w, double time) {
  const Index n = panels.size();
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  const double speed = options.speed;
  PastSurface past;
  past.time = time;
  past.panels = n;
  std::vector<Vec3> line_point;
  std::vector<double> line_strength;
  if (speed != 0.0 && options.waterline_integral && !panels.mesh.waterline.empty()) {
    const geometry::WaterlineGeometry wl = geometry::waterline_geometry(panels.mesh);
    for (Index s = 0; s < wl.lengths.size(); ++s) {
      const int panel = wl.panels[static_cast<std::size_t>(s)];
      if (panel < 0 || wl.lengths[s] <= 0.0) continue;
      const double weight =
          speed * speed * wl.normals(s, 0) * panels.normals(panel, 0) * wl.lengths[s] / (4.0 * pi * options.g);
      Vec3 c = 0.5 * (wl.start.row(s) + wl.end.row(s)).transpose();
      c.z() = 0.0;
      line_point.push_back(c);
      line_strength.push_back(w * weight * sigma[panel]);
    }
  }
  const auto lines = static_cast<Index>(line_point.size());
  past.points.resize(n + lines, 3);
  past.strength.resize(n + lines);
  past.points.topRows(n) = panels.collocation;
  past.density = (-inv_4pi * w) * sigma;
  past.strength.head(n) = panels.areas.cwiseProduct(past.density);
  past.corners.resize(static_cast<std::size_t>(n));
  past.near_distance2.resize(n);
  past.radius.resize(n);
  for (Index j = 0; j < n; ++j) {
    const int k = panels.mesh.corner_count(j);
    const Vec3 centre = panels.collocation.row(j).transpose();
    std::array<Vec3, 4>& c = past.corners[static_cast<std::size_t>(j)];
    double radius = 0.0;
    for (int v = 0; v < k; ++v) {
      c[static_cast<std::size_t>(v)] = panels.mesh.corner(j, v);
      radius = std::max(radius, (c[static_cast<std::size_t>(v)] - centre).norm());
    }
    if (k == 3) c[3] = c[2];
    past.near_distance2[j] = std::pow(options.near_ratio * radius, 2);
    past.radius[j] = radius;
  }
  for (Index s = 0; s < lines; ++s) {
    past.points.row(n + s) = line_point[static_cast<std::size_t>(s)].transpose();
    past.strength[n + s] = line_strength[static_cast<std::size_t>(s)];
  }
  if (options.mirror_symmetry) past.mirror = surface_mirror_map(past.points, nullptr);
  return past;
}

/// Whether a near pair (point p, panel k of s at the horizontal shift U·lag) takes the adaptive rule:
/// only when the past panel is many acceptance cells wide (its longest side beyond threshold ×
/// resolution × a lower bound of its image distance).
bool needs_adaptive(const BodyNonlinearOptions& o, const PastSurface& s, Index k, const Vec3& p, double shift) {
  const auto& v = s.corners[static_cast<std::size_t>(k)];
  const double side = std::max({(v[1] - v[0]).norm(), (v[2] - v[3]).norm(), (v[3] - v[0]).norm(), (v[2] - v[1]).norm()});
  const Vec3 c = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  const double dx = p.x() - c.x() + shift, dy = p.y() - c.y(), dz = p.z() + c.z();
  const double rho = std::max(std::sqrt(dx * dx + dy * dy + dz * dz) - s.radius[k], -p.z());
  return side > o.near_adaptive_threshold * o.near_resolution * rho;
}

/// The memory sum of φ at one field point p over one past surface s at `lag`: Σ_k q_k Gf_t with
/// q = strength(k) (its density(k) per unit area on an adaptive near pair), step()'s kernel and
/// near-pair rule (the centroid rule, or the adaptive one where needs_adaptive).
template <class Strength, class Density>
double memory_sum_at(const BodyNonlinearOptions& o, const PastSurface& s, const Vec3& p, double lag,
                     Strength&& strength, Density&& density) {
  const green::TransientKernelTable* table = o.kernel_table;
  const auto kernel = [&](double r, double z) {
    return table != nullptr ? table->evaluate_memory(r, z, lag, o.g) : green::transient_green(r, z, lag, o.g);
  };
  const double shift = o.speed * lag;
  double sum = 0.0;
  for (Index k = 0; k < s.points.rows(); ++k) {
    const double dx = p.x() - s.points(k, 0) + shift, dy = p.y() - s.points(k, 1);
    const double z = p.z() + s.points(k, 2);
    if (o.near_adaptive && k < s.panels && dx * dx + dy * dy + z * z < s.near_distance2[k] &&
        needs_adaptive(o, s, k, p, shift)) {
      double part = 0.0;
      detail::adaptive_panel_rule(s.corners[static_cast<std::size_t>(k)], p, shift, o.near_resolution,
                                  [&](const Vec3& c, double w) {
                                    part += w * kernel(std::hypot(p.x() - c.x() + shift, p.y() - c.y()), p.z() + c.z()).Gf_t;
                                  });
      sum += density(k) * part;
    } else {
      sum += strength(k) * kernel(table != nullptr ? std::sqrt(dx * dx + dy * dy) : std::hypot(dx, dy), z).Gf_t;
    }
  }
  return sum;
}

}  // namespace

std::vector<std::pair<int, double>> memory_terms(const BodyNonlinearOptions& options, int M) {
  const double dt = options.dt;
  // The oldest past surface taken: lag (M − m) Δt ≤ T_mem (all of them when T_mem ≥ M Δt).
  const int first = options.memory_length >= M * dt
                        ? 0
                        : std::max(0, M - static_cast<int>(std::floor(options.memory_length / dt * (1.0 + 1e-12))));
  std::vector<std::pair<int, double>> terms;
  terms.reserve(static_cast<std::size_t>(std::max(0, M - first)));
  // Lags up to L0 = ⌊T_far/Δt⌋ steps summed step by step; the older steps in blocks of `stride`
  // from the oldest one on, each by its middle step; the steps left over at the young end of the
  // far history (fewer than a block) step by step as well.
  const int stride = options.far_history_stride;
  const int direct = options.far_history_lag >= M * dt || stride == 1
                         ? M
                         : static_cast<int>(std::floor(options.far_history_lag / dt * (1.0 + 1e-12)));
  const int far_steps = std::max(0, M - direct - first);  // steps m = first … first + far_steps − 1
  const int blocks = far_steps / stride;
  // Trapezoidal weight of step m in units of Δt (its stored strength carries it): ½ at τ = 0.
  const auto weight = [](int m) { return m == 0 ? 0.5 : 1.0; };
  int m = first;
  for (int b = 0; b < blocks; ++b, m += stride) {
    double sum = 0.0;
    for (int k = m; k < m + stride; ++k) sum += weight(k);
    const int middle = m + stride / 2;
    terms.emplace_back(middle, sum / weight(middle));
  }
  const std::size_t junction = terms.size();  // the first step summed directly
  for (; m < M; ++m) terms.emplace_back(m, 1.0);
  if (blocks > 0) {
    // The junction between the two rules, at lag (A + ½) Δt with A the oldest lag summed step by
    // step: the composite midpoint rules of cell Δt (the trapezoidal sums) and h = stride·Δt
    // differ there by (h² − Δt²)/24 · f'(lag) (Euler–Maclaurin; the old end of the record, where
    // the wave is still ramped up, is left without one). f' is extrapolated to A + ½ from the steps
    // at lags A, A − 1, A − 2: f' Δt ≈ 2 f_A − 3 f_{A−1} + f_{A−2}, so their weights become
    // 1 − 2c, 1 + 3c, 1 − c with c = (stride² − 1)/24 (the total weight is kept).
    const double c = (static_cast<double>(stride) * stride - 1.0) / 24.0;
    terms[junction].second -= 2.0 * c;
    terms[junction + 1].second += 3.0 * c;
    terms[junction + 2].second -= c;
  }
  return terms;
}

BodyNonlinearSolver::BodyNonlinearSolver(const BodyNonlinearOptions& options) : options_(options) {
  SEAKEEP_VERIFY(std::isfinite(options.dt) && options.dt > 0.0, "level 3: time step dt = {} s must be positive",
                 options.dt);
  SEAKEEP_VERIFY(options.steps >= 1, "level 3: run length {} steps must be at least 1", options.steps);
  SEAKEEP_VERIFY(std::isfinite(options.g) && options.g > 0.0, "level 3: gravity g = {} must be positive", options.g);
  SEAKEEP_VERIFY(std::isfinite(options.speed), "level 3: forward speed U = {} m/s must be finite", options.speed);
  SEAKEEP_VERIFY(!options.near_adaptive || (std::isfinite(options.near_resolution) && options.near_resolution > 0.0),
                 "level 3: near-field resolution {} must be positive", options.near_resolution);
  SEAKEEP_VERIFY(!options.near_adaptive || (std::isfinite(options.near_adaptive_threshold) && options.near_adaptive_threshold >= 0.0),
                 "level 3: near-field adaptive threshold {} must be non-negative", options.near_adaptive_threshold);
  SEAKEEP_VERIFY(!std::isnan(options.memory_length) && options.memory_length >= options.dt,
                 "level 3: memory length T_mem = {} s must be at least one step dt = {} s (+inf: the whole history)",
                 options.memory_length, options.dt);
  SEAKEEP_VERIFY(!std::isnan(options.far_history_lag) && options.far_history_lag >= 3.0 * options.dt * (1.0 - 1e-12),
                 "level 3: far-history lag T_far = {} s must be at least three steps, 3 dt = {:.6g} s (the junction of "
                 "the two rules is corrected from the three steps before it; +inf: no coarsening)",
                 options.far_history_lag, 3.0 * options.dt);
  SEAKEEP_VERIFY(options.far_history_stride >= 1 && options.far_history_stride <= 99 && options.far_history_stride % 2 == 1,
                 "level 3: far-history stride {} must be an odd number of steps in 1 … 99 (a block's middle step "
                 "stands for it)",
                 options.far_history_stride);
  SEAKEEP_VERIFY(!std::isnan(options.reference_lag) && options.reference_lag >= options.dt * (1.0 - 1e-12),
                 "level 3: reference far-history lag T_ref = {} s must be at least one step dt = {} s (+inf: off, "
                 "every past surface where it was)",
                 options.reference_lag, options.dt);
  past_.reserve(static_cast<std::size_t>(options.steps) + 1);
}

void BodyNonlinearSolver::set_reference_surface(const geometry::PanelMesh& reference) {
  if (!std::isfinite(options_.reference_lag)) return;
  SEAKEEP_VERIFY(past_.empty(), "level 3: the reference surface is set after {} steps; set it before the first",
                 past_.size());
  reference_ = prepare_panels(reference);
  reference_sources_ = make_past_surface(reference_, options_, Eigen::VectorXd::Zero(reference_.size()), 0.0, 0.0);
  reference_cache_.assign(static_cast<std::size_t>(options_.steps) + 1, Eigen::MatrixXd());
  reference_counted_.assign(reference_cache_.size(), 0);
  // Mirror symmetry of the reference surface (as in step(): with the table only), its source points too.
  reference_mirror_.clear();
  if (options_.mirror_symmetry && options_.kernel_table != nullptr && !reference_sources_.mirror.empty()) {
    reference_mirror_ = surface_mirror_map(reference_.collocation, &reference_.normals);
  }
  reference_rows_.clear();
  for (Index i = 0; i < reference_.size(); ++i) {
    if (reference_mirror_.empty() || reference_mirror_[static_cast<std::size_t>(i)] >= i) reference_rows_.push_back(i);
  }
}

void BodyNonlinearSolver::set_surface(const geometry::PanelMesh& wetted) {
  const auto start = Clock::now();
  panels_ = prepare_panels(wetted);
  rankine_ = assemble_rankine(panels_, green::builtin_green_function(), options_.mirror_symmetry);
  mirror_.clear();
  if (options_.mirror_symmetry) mirror_ = surface_mirror_map(panels_.collocation, &panels_.normals);
  surface_set_ = true;
  timings_.rankine += seconds_since(start);
}

Eigen::MatrixXd BodyNonlinearSolver::impulsive_potential(const Eigen::MatrixXd& normal_velocity) const {
  SEAKEEP_VERIFY(surface_set_, "level 3: no wetted surface set");
  return rankine_.potential * rankine_.solve(normal_velocity, Eigen::MatrixXd());
}

Points BodyNonlinearSolver::impulsive_gradient(const Eigen::VectorXd& normal_velocity) const {
  SEAKEEP_VERIFY(surface_set_, "level 3: no wetted surface set");
  const Eigen::VectorXd sigma = rankine_.solve(normal_velocity, Eigen::MatrixXd());
  Points out(panels_.size(), 3);
  out.col(0) = rankine_.gradient_x * sigma;
  out.col(1) = rankine_.gradient_y * sigma;
  out.col(2) = rankine_.gradient_z * sigma;
  return out;
}

StepPotential BodyNonlinearSolver::step(const Eigen::VectorXd& normal_velocity) {
  SEAKEEP_VERIFY(surface_set_, "level 3: step() before set_surface()");
  const Index n = panels_.size();
  SEAKEEP_VERIFY(normal_velocity.size() == n, "level 3: {} normal velocities for {} panels", normal_velocity.size(), n);
  const int M = steps_taken();
  SEAKEEP_VERIFY(M <= options_.steps, "level 3: step {} beyond the run length {}", M, options_.steps);
  const double dt = options_.dt;
  const double g = options_.g;
  const double speed = options_.speed;
  const bool moving = speed != 0.0;

  // Memory sums of eqs. (12) and (14) by the trapezoidal rule in τ (the τ = t term vanishes,
  // Gf_t = 0 at zero lag): every past source point against every current collocation point, the
  // kernel at the lag (M − m) Δt and the horizontal offset p* − q* + U (M − m) Δt e_x.
  auto start = Clock::now();
  Eigen::VectorXd memory_n = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd memory_phi = Eigen::VectorXd::Zero(n);
  Points memory_gradient = Points::Zero(n, 3);  // ∇ of the memory sum of φ (x, y, z)
  const green::TransientKernelTable* table = options_.kernel_table;
  // The past surfaces taken and their weights (T_mem, the far-history blocks; all at 1 by default).
  // Beyond T_ref (when set) the terms go to the reference far history instead.
  std::vector<std::pair<int, double>> terms = memory_terms(options_, M);
  std::vector<std::pair<int, double>> reference_terms;
  if (std::isfinite(options_.reference_lag)) {
    SEAKEEP_VERIFY(reference_.size() > 0, "level 3: reference far history (T_ref = {} s) without a reference surface",
                   options_.reference_lag);
    const int direct_lags = static_cast<int>(std::floor(options_.reference_lag / dt * (1.0 + 1e-12)));
    const auto split = std::partition_point(terms.begin(), terms.end(),
                                            [&](const std::pair<int, double>& t) { return M - t.first > direct_lags; });
    reference_terms.assign(terms.begin(), split);
    terms.erase(terms.begin(), split);
  }
  const auto term_count = static_cast<Index>(terms.size());
  std::size_t evaluations = 0;
  for (const auto& [m, factor] : terms) evaluations += static_cast<std::size_t>(past_[static_cast<std::size_t>(m)].points.rows());
  evaluations *= static_cast<std::size_t>(n);
  const bool adaptive = options_.near_adaptive;
  const double resolution = options_.near_resolution;
  std::size_t extra = 0;
  Index widest = 0;  // the most source points of one past surface (the batch buffers' size)
  for (const auto& [m, factor] : terms) widest = std::max(widest, past_[static_cast<std::size_t>(m)].points.rows());
  // Mirror symmetry in y = 0 (BodyNonlinearOptions::mirror_symmetry): when the current surface and
  // every past one taken are symmetric, the kernels of current point i against past point k are
  // those of its image i' = mirror_[i] against k' = s.mirror[k] (the same horizontal distance, depth,
  // ∂r/∂n and x-offset), so the sums of i' are Σ_k q_{k'} K(i, k) and only one of each pair of
  // current points is evaluated. Only with the table: the exact evaluator's power series magnifies an
  // ulp of r by up to e^{β²/4} ≈ 10⁷ near β = 8, and an image pair's distances agree to an ulp only
  // (the mirrored centroids are formed in another order), so that path keeps every pair and matches
  // level 1 to rounding (tests/bem/test_body_nonlinear_solver.cpp).
  bool mirrored = table != nullptr && !mirror_.empty();
  for (const auto& [m, factor] : terms) mirrored = mirrored && !past_[static_cast<std::size_t>(m)].mirror.empty();
  std::vector<Index> rows;  // the current points evaluated: all, or one of each mirror pair
  rows.reserve(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    if (!mirrored || mirror_[static_cast<std::size_t>(i)] >= i) rows.push_back(i);
  }
  if (mirrored) evaluations = evaluations / static_cast<std::size_t>(n) * rows.size();
  const auto row_count = static_cast<Index>(rows.size());
  if (M > 0) {
#pragma omp parallel reduction(+ : extra)
    {
      // Per thread: one past surface's horizontal distances and depths, and the table's Gf_t,
      // ∂Gf_t/∂R, ∂Gf_t/∂Z there (TransientKernelTable::evaluate_memory_batch).
      std::vector<double> rs, zs, gt, gr, gz;
      if (table != nullptr) {
        for (auto* v : {&rs, &zs, &gt, &gr, &gz}) v->resize(static_cast<std::size_t>(widest));
      }
#pragma omp for schedule(dynamic, 4)
      for (Index row = 0; row < row_count; ++row) {
        const Index i = rows[static_cast<std::size_t>(row)];
        const Index image = mirrored ? mirror_[static_cast<std::size_t>(i)] : i;  // i' (i itself on y = 0)
        const bool pair = image != i;
        const Vec3 p = panels_.collocation.row(i).transpose();
        const Vec3 ni = panels_.normals.row(i).transpose();
        double sum_n = 0.0, sum_p = 0.0, sum_x = 0.0, sum_y = 0.0, sum_z = 0.0;
        // i′'s sums (its ∂/∂y that of i with the sign changed: the image kernel's y offset is −dy)
        double image_n = 0.0, image_p = 0.0, image_x = 0.0, image_y = 0.0, image_z = 0.0;
        for (Index t = 0; t < term_count; ++t) {
          const int m = terms[static_cast<std::size_t>(t)].first;
          const double factor = terms[static_cast<std::size_t>(t)].second;
          const PastSurface& s = past_[static_cast<std::size_t>(m)];
          const double lag = (M - m) * dt;
          const double shift = speed * lag;
          const Index k_count = s.points.rows();
          const auto kernel = [&](double r, double z) {
            return table != nullptr ? table->evaluate_memory(r, z, lag, g) : green::transient_green(r, z, lag, g);
          };
          if (table != nullptr) {
            // Table: √(dx² + dy²), not std::hypot (no overflow at ship scales; hypot costs ~5 ns a
            // call), and the table's memory evaluation of the whole surface at once (no Gf, unused
            // here; AVX2 where the CPU has it; bit for bit evaluate_memory's values):
            // benchmarks/bem/bench_level3_kernel. Exact kernel (below): std::hypot as level 1 takes it,
            // so that the two agree to rounding (the power series near β = 8 magnifies an ulp of r by
            // e^{β²/4} ≈ 10⁷: tests/bem/test_body_nonlinear_solver.cpp).
            for (Index k = 0; k < k_count; ++k) {
              const double dx = p.x() - s.points(k, 0) + shift, dy = p.y() - s.points(k, 1);
              rs[static_cast<std::size_t>(k)] = std::sqrt(dx * dx + dy * dy);
              zs[static_cast<std::size_t>(k)] = p.z() + s.points(k, 2);
            }
            table->evaluate_memory_batch(rs.data(), zs.data(), static_cast<std::size_t>(k_count), lag, g, gt.data(),
                                         gr.data(), gz.data());
          }
          for (Index k = 0; k < k_count; ++k) {
            const double dx = p.x() - s.points(k, 0) + shift, dy = p.y() - s.points(k, 1);
            const double z = p.z() + s.points(k, 2);
            if (adaptive && k < s.panels && dx * dx + dy * dy + z * z < s.near_distance2[k] &&
                needs_adaptive(options_, s, k, p, shift)) {
              // A near pair: the kernel integrated over the past panel, not taken at its centroid.
              double pn = 0.0, pp = 0.0, px = 0.0, py = 0.0, pz = 0.0;
              extra += detail::adaptive_panel_rule(s.corners[static_cast<std::size_t>(k)], p, shift, resolution,
                                           [&](const Vec3& c, double w) {
                                             const double ex = p.x() - c.x() + shift, ey = p.y() - c.y();
                                             const double rr = std::hypot(ex, ey);
                                             const green::TransientGreen kk = kernel(rr, p.z() + c.z());
                                             const double dr = rr > 0.0 ? (ex * ni.x() + ey * ni.y()) / rr : 0.0;
                                             pn += w * (kk.dGft_dR * dr + kk.dGft_dZ * ni.z());
                                             pp += w * kk.Gf_t;
                                             if (rr > 0.0) {
                                               px += w * kk.dGft_dR * ex / rr;
                                               py += w * kk.dGft_dR * ey / rr;
                                             }
                                             pz += w * kk.dGft_dZ;
                                           });
              const double d = factor * s.density[k];
              sum_n += d * pn;
              sum_p += d * pp;
              sum_x += d * px;
              sum_y += d * py;
              sum_z += d * pz;
              if (pair) {
                const double d_image = factor * s.density[s.mirror[static_cast<std::size_t>(k)]];
                image_n += d_image * pn;
                image_p += d_image * pp;
                image_x += d_image * px;
                image_y -= d_image * py;
                image_z += d_image * pz;
              }
              continue;
            }
            double r;
            green::TransientGreen kern;
            if (table != nullptr) {
              const auto kk = static_cast<std::size_t>(k);
              r = rs[kk];
              kern.Gf_t = gt[kk];
              kern.dGft_dR = gr[kk];
              kern.dGft_dZ = gz[kk];
            } else {
              r = std::hypot(dx, dy);
              kern = green::transient_green(r, z, lag, g);
            }
            const double q = factor * s.strength[k];
            const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
            sum_n += q * (kern.dGft_dR * dr_dn + kern.dGft_dZ * ni.z());
            sum_p += q * kern.Gf_t;
            if (r > 0.0) {  // the horizontal gradient ∂Gf_t/∂R (dx, dy)/R (zero on the axis)
              sum_x += q * kern.dGft_dR * dx / r;
              sum_y += q * kern.dGft_dR * dy / r;
            }
            sum_z += q * kern.dGft_dZ;
            if (pair) {
              const double q_image = factor * s.strength[s.mirror[static_cast<std::size_t>(k)]];
              image_n += q_image * (kern.dGft_dR * dr_dn + kern.dGft_dZ * ni.z());
              image_p += q_image * kern.Gf_t;
              if (r > 0.0) {
                image_x += q_image * kern.dGft_dR * dx / r;
                image_y -= q_image * kern.dGft_dR * dy / r;
              }
              image_z += q_image * kern.dGft_dZ;
            }
          }
        }
        memory_n[i] = sum_n;
        memory_phi[i] = sum_p;
        memory_gradient.row(i) << sum_x, sum_y, sum_z;
        if (pair) {
          memory_n[image] = image_n;
          memory_phi[image] = image_p;
          memory_gradient.row(image) << image_x, image_y, image_z;
        }
      }
    }
  }
  evaluations_ += evaluations + extra;
  reference_values_.resize(0, 0);
  if (!reference_terms.empty()) add_reference_history(reference_terms, M, memory_n, memory_phi, memory_gradient);
  timings_.coefficients += seconds_since(start);

  start = Clock::now();
  StepPotential out;
  const Eigen::VectorXd sigma_v = rankine_.solve(normal_velocity, Eigen::MatrixXd());
  const Eigen::VectorXd sigma_m = rankine_.solve(-memory_n, Eigen::MatrixXd());
  const Eigen::VectorXd sigma = sigma_v + sigma_m;
  out.sigma = sigma;
  out.impulsive = rankine_.potential * sigma_v;
  out.memory = rankine_.potential * sigma_m + memory_phi;
  convolution_ = memory_phi;
  out.gradient.resize(n, 3);
  out.gradient.col(0) = rankine_.gradient_x * sigma + memory_gradient.col(0);
  out.gradient.col(1) = rankine_.gradient_y * sigma + memory_gradient.col(1);
  out.gradient.col(2) = rankine_.gradient_z * sigma + memory_gradient.col(2);
  if (moving) out.gradient_x = out.gradient.col(0);

  // Keep σ^M with this step's geometry: panel centroids and, at speed, the waterline segments.
  PastSurface past = make_past_surface(panels_, options_, sigma, (M == 0 ? 0.5 : 1.0) * dt, M * dt);
  const Index lines = past.points.rows() - n;
  if (reference_.size() > 0) {
    // The reference far history, ship frame: each panel's strength spread over the reference panels
    // by the transpose of carry_to_points' fit at its centroid (carry_weights), which keeps the total
    // and the first moment along the reference surface (the source's position to first order but for
    // its offset normal to the surface); each waterline segment's onto the nearest reference segment
    // (onto the nearest panel when the reference has none).
    const PastSurface& r = reference_sources_;
    const Index rn = r.panels, rk = r.points.rows();
    past.reference_strength = Eigen::VectorXd::Zero(rk);
    past.reference_strength.head(rn) =
        carry_weights(reference_.collocation, reference_.normals, panels_.collocation, panels_.normals).transpose() *
        past.strength.head(n);
    for (Index k = n; k < past.points.rows(); ++k) {
      const bool line = rk > rn;
      const Index begin = line ? rn : 0, end = line ? rk : rn;
      Index best = begin;
      double best_d2 = std::numeric_limits<double>::infinity();
      for (Index j = begin; j < end; ++j) {
        const double d2 = (r.points.row(j) - past.points.row(k)).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = j;
        }
      }
      past.reference_strength[best] += past.strength[k];
    }
  }
  // Per point (panels and waterline segments) its 3 coordinates and strength; per panel its density,
  // 4 corners (12), near-pair distance and radius (15).
  bytes_ += (static_cast<std::size_t>(n + lines) * 4 + static_cast<std::size_t>(n) * 15 +
             static_cast<std::size_t>(past.reference_strength.size())) *
            sizeof(double);
  if (bytes_ + reference_bytes_ > options_.memory_budget_bytes) {
    // A memory-budget refusal (exit status 9, docs/robustness.md), as the estimate before the run gives.
    throw ResourceError(fmt::format("level 3: the past surfaces take {:.1f} MiB, over the budget of {:.1f} MiB at step {}",
                                    static_cast<double>(bytes_ + reference_bytes_) / 1048576.0,
                                    static_cast<double>(options_.memory_budget_bytes) / 1048576.0, M));
  }
  past_.push_back(std::move(past));
  timings_.solve += seconds_since(start);
  return out;
}

Eigen::VectorXd BodyNonlinearSolver::potential_at(const Points& points, const Points& normals) const {
  SEAKEEP_VERIFY(!past_.empty(), "level 3: potential_at() before the first step()");
  SEAKEEP_VERIFY(normals.rows() == points.rows() && normals.cols() == 3 && points.cols() == 3,
                 "level 3: potential_at() with {} points and {} normals", points.rows(), normals.rows());
  const int M = steps_taken() - 1;  // the last step: past_[M] holds its σ^M, the sums take m < M
  const double dt = options_.dt;
  const PastSurface& now = past_.back();
  // σ^M from its stored density −(1/4π) w σ^M (w = ½Δt at M = 0, else Δt).
  const double w = (M == 0 ? 0.5 : 1.0) * dt;
  const Eigen::VectorXd sigma = now.density * (-4.0 * pi / w);
  Eigen::VectorXd phi = rankine_potential_at(panels_.mesh, sigma, points, false);
  const std::vector<std::pair<int, double>> terms = memory_terms(options_, M);
  const int direct_lags = std::isfinite(options_.reference_lag)
                              ? static_cast<int>(std::floor(options_.reference_lag / dt * (1.0 + 1e-12)))
                              : M;
  for (Index i = 0; i < points.rows(); ++i) {
    const Vec3 p = points.row(i).transpose();
    double sum = 0.0;
    for (const auto& [m, factor] : terms) {
      if (M - m > direct_lags) continue;  // the reference far history, below
      const PastSurface& s = past_[static_cast<std::size_t>(m)];
      const double f = factor;
      sum += memory_sum_at(options_, s, p, (M - m) * dt, [&](Index k) { return f * s.strength[k]; },
                           [&](Index k) { return f * s.density[k]; });
    }
    phi[i] += sum;
  }
  if (reference_values_.size() != 0) phi += reference_at(points, normals).col(0);  // as step() takes it
  return phi;
}

Eigen::MatrixXd BodyNonlinearSolver::reference_at(const Points& points, const Points& normals) const {
  // The local linear fit of carry_to_points (ship frame) of the sums at the reference collocation
  // points, their gradient and the reference points themselves, so that φ(x) = φ̄ + ∇φ̄ · (x − x̄) with
  // x̄ the fitted foot point on the reference surface (first order in the point's offset from it).
  const Eigen::MatrixXd carried =
      carry_to_points(reference_.collocation, reference_.normals, reference_values_, points, normals);
  Eigen::MatrixXd out(points.rows(), 4);
  for (Index i = 0; i < points.rows(); ++i) {
    const Vec3 gradient = carried.block<1, 3>(i, 1).transpose();
    const Vec3 offset = points.row(i).transpose() - carried.block<1, 3>(i, 4).transpose();
    out(i, 0) = carried(i, 0) + gradient.dot(offset);
    out.block<1, 3>(i, 1) = gradient.transpose();
  }
  return out;
}

const Eigen::MatrixXd& BodyNonlinearSolver::reference_coefficients(int lag) {
  Eigen::MatrixXd& c = reference_cache_[static_cast<std::size_t>(lag)];
  if (c.size() != 0) return c;
  // The memory kernel between the reference collocation points and the reference source points
  // at this lag, per unit strength, as step() takes it between current and past points (the same
  // near-pair rule), and its gradient at the field point: Gf_t, ∂/∂x, ∂/∂y, ∂/∂z.
  const PastSurface& s = reference_sources_;
  const Index nr = static_cast<Index>(reference_rows_.size()), kr = s.points.rows();  // rows kept, sources
  const double t = lag * options_.dt, g = options_.g, shift = options_.speed * t;
  const green::TransientKernelTable* table = options_.kernel_table;
  const auto kernel = [&](double r, double z) {
    return table != nullptr ? table->evaluate_memory(r, z, t, g) : green::transient_green(r, z, t, g);
  };
  c.resize(4 * nr, kr);
  std::size_t extra = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : extra)
  for (Index row = 0; row < nr; ++row) {
    const Index i = reference_rows_[static_cast<std::size_t>(row)];
    const Vec3 p = reference_.collocation.row(i).transpose();
    for (Index k = 0; k < kr; ++k) {
      const double dx = p.x() - s.points(k, 0) + shift, dy = p.y() - s.points(k, 1);
      const double z = p.z() + s.points(k, 2);
      double v[4] = {0.0, 0.0, 0.0, 0.0};
      if (options_.near_adaptive && k < s.panels && dx * dx + dy * dy + z * z < s.near_distance2[k] &&
          needs_adaptive(options_, s, k, p, shift)) {
        extra += detail::adaptive_panel_rule(s.corners[static_cast<std::size_t>(k)], p, shift, options_.near_resolution,
                                             [&](const Vec3& q, double w) {
                                               const double ex = p.x() - q.x() + shift, ey = p.y() - q.y();
                                               const double rr = std::hypot(ex, ey);
                                               const green::TransientGreen kk = kernel(rr, p.z() + q.z());
                                               v[0] += w * kk.Gf_t;
                                               if (rr > 0.0) {
                                                 v[1] += w * kk.dGft_dR * ex / rr;
                                                 v[2] += w * kk.dGft_dR * ey / rr;
                                               }
                                               v[3] += w * kk.dGft_dZ;
                                             });
        for (double& x : v) x /= reference_.areas[k];  // per unit strength: strength = density × area
      } else {
        const double r = table != nullptr ? std::sqrt(dx * dx + dy * dy) : std::hypot(dx, dy);
        const green::TransientGreen kk = kernel(r, z);
        v[0] = kk.Gf_t;
        if (r > 0.0) {
          v[1] = kk.dGft_dR * dx / r;
          v[2] = kk.dGft_dR * dy / r;
        }
        v[3] = kk.dGft_dZ;
      }
      for (int q = 0; q < 4; ++q) c(q * nr + row, k) = v[q];
    }
  }
  // Counted once per lag: a lag rebuilt after restore_state() was counted before the save.
  if (reference_counted_[static_cast<std::size_t>(lag)] == 0) {
    evaluations_ += static_cast<std::size_t>(nr * kr) + extra;
    reference_counted_[static_cast<std::size_t>(lag)] = 1;
  }
  reference_bytes_ += static_cast<std::size_t>(c.size()) * sizeof(double);
  if (bytes_ + reference_bytes_ > options_.memory_budget_bytes) {
    throw ResourceError(fmt::format("level 3: the past surfaces and the reference far history's coefficients take "
                                    "{:.1f} MiB, over the budget of {:.1f} MiB at lag {} steps",
                                    static_cast<double>(bytes_ + reference_bytes_) / 1048576.0,
                                    static_cast<double>(options_.memory_budget_bytes) / 1048576.0, lag));
  }
  return c;
}

void BodyNonlinearSolver::add_reference_history(const std::vector<std::pair<int, double>>& terms, int M,
                                                Eigen::VectorXd& memory_n, Eigen::VectorXd& memory_phi,
                                                Points& memory_gradient) {
  const Index nr = reference_.size();
  for (const auto& [m, factor] : terms) reference_coefficients(M - m);
  Eigen::MatrixXd values(nr, 7);
  constexpr Index chunk = 64;
  if (reference_mirror_.empty()) {
    // Σ over the terms of factor · C(lag) s̄^m at the reference points, rows in chunks over the
    // threads (each row summed in the terms' order whatever the thread count).
    Eigen::VectorXd sums = Eigen::VectorXd::Zero(4 * nr);
    const Index chunks = (4 * nr + chunk - 1) / chunk;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < chunks; ++b) {
      const Index r0 = b * chunk, len = std::min(chunk, 4 * nr - r0);
      for (const auto& [m, factor] : terms) {
        const Eigen::MatrixXd& c = reference_cache_[static_cast<std::size_t>(M - m)];
        sums.segment(r0, len).noalias() +=
            c.middleRows(r0, len) * (factor * past_[static_cast<std::size_t>(m)].reference_strength);
      }
    }
    for (int q = 0; q < 4; ++q) values.col(q) = sums.segment(q * nr, nr);
  } else {
    // Mirrored: the kept rows against the strengths s̄ (their own sums) and against the image
    // strengths s̄_{k′} (their images' sums, ∂/∂y changing sign), both columns from one read of C.
    const Index np = static_cast<Index>(reference_rows_.size());
    const std::vector<Index>& km = reference_sources_.mirror;
    std::vector<Eigen::MatrixXd> strengths;
    strengths.reserve(terms.size());
    for (const auto& [m, factor] : terms) {
      const Eigen::VectorXd& sb = past_[static_cast<std::size_t>(m)].reference_strength;
      Eigen::MatrixXd two(sb.size(), 2);
      for (Index k = 0; k < sb.size(); ++k) {
        two(k, 0) = factor * sb[k];
        two(k, 1) = factor * sb[km[static_cast<std::size_t>(k)]];
      }
      strengths.push_back(std::move(two));
    }
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(4 * np, 2);
    const Index chunks = (4 * np + chunk - 1) / chunk;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < chunks; ++b) {
      const Index r0 = b * chunk, len = std::min(chunk, 4 * np - r0);
      for (std::size_t t = 0; t < terms.size(); ++t) {
        const Eigen::MatrixXd& c = reference_cache_[static_cast<std::size_t>(M - terms[t].first)];
        sums.middleRows(r0, len).noalias() += c.middleRows(r0, len) * strengths[t];
      }
    }
    for (Index row = 0; row < np; ++row) {
      const Index i = reference_rows_[static_cast<std::size_t>(row)];
      const Index image = reference_mirror_[static_cast<std::size_t>(i)];
      for (int q = 0; q < 4; ++q) {
        values(i, q) = sums(q * np + row, 0);
        if (image != i) values(image, q) = (q == 2 ? -1.0 : 1.0) * sums(q * np + row, 1);
      }
    }
  }
  // To the current points by reference_at(): Gf_t's sum, its gradient and the reference points.
  values.rightCols(3) = reference_.collocation;
  reference_values_ = std::move(values);  // kept for potential_at() at other points
  const Eigen::MatrixXd at = reference_at(panels_.collocation, panels_.normals);
  for (Index i = 0; i < panels_.size(); ++i) {
    const Vec3 gradient = at.block<1, 3>(i, 1).transpose();
    memory_phi[i] += at(i, 0);
    memory_n[i] += gradient.dot(panels_.normals.row(i).transpose());
    memory_gradient.row(i) += gradient.transpose();
  }
}

void BodyNonlinearSolver::save_state(StateWriter& out) const {
  out.section("bem.body_nonlinear_solver");
  out.put(static_cast<std::int64_t>(options_.steps));
  out.put(options_.dt);
  out.put(options_.g);
  out.put(options_.speed);
  out.put(static_cast<std::int64_t>(options_.waterline_integral));
  out.put(static_cast<std::int64_t>(options_.kernel_table != nullptr));
  out.put(static_cast<std::int64_t>(options_.near_adaptive));
  out.put(options_.near_ratio);
  out.put(options_.memory_length);
  out.put(options_.far_history_lag);
  out.put(static_cast<std::int64_t>(options_.far_history_stride));
  out.put(options_.reference_lag);
  out.put(static_cast<std::int64_t>(surface_set_));
  if (surface_set_) geometry::save_mesh(out, panels_.mesh);
  out.put(static_cast<std::int64_t>(past_.size()));
  for (const PastSurface& p : past_) {
    out.put(p.points);
    out.put(p.strength);
    out.put(p.density);
    Eigen::MatrixXd corners(static_cast<Index>(p.corners.size()), 12);
    for (std::size_t j = 0; j < p.corners.size(); ++j) {
      for (int c = 0; c < 4; ++c) corners.block<1, 3>(static_cast<Index>(j), 3 * c) = p.corners[j][static_cast<std::size_t>(c)].transpose();
    }
    out.put(corners);
    out.put(p.near_distance2);
    out.put(p.radius);
    out.put(static_cast<std::int64_t>(p.panels));
    out.put(p.time);
    out.put(p.reference_strength);
  }
  out.put(convolution_);
  out.put(reference_values_);
  out.put(static_cast<std::int64_t>(bytes_));
  out.put(static_cast<std::int64_t>(evaluations_));
  Eigen::VectorXd counted(static_cast<Index>(reference_counted_.size()));
  for (std::size_t l = 0; l < reference_counted_.size(); ++l) counted[static_cast<Index>(l)] = reference_counted_[l];
  out.put(counted);
  out.put(timings_.rankine);
  out.put(timings_.coefficients);
  out.put(timings_.solve);
}

void BodyNonlinearSolver::restore_state(StateReader& in) {
  in.section("bem.body_nonlinear_solver");
  in.expect("level-3 run length (steps)", static_cast<std::int64_t>(options_.steps));
  in.expect("level-3 dt", options_.dt);
  in.expect("level-3 gravity", options_.g);
  in.expect("level-3 forward speed", options_.speed);
  in.expect("level-3 waterline integral (0 off, 1 on)", static_cast<std::int64_t>(options_.waterline_integral));
  in.expect("level-3 kernel (0 exact, 1 table)", static_cast<std::int64_t>(options_.kernel_table != nullptr));
  in.expect("level-3 near-pair rule (0 centroid, 1 adaptive)", static_cast<std::int64_t>(options_.near_adaptive));
  in.expect("level-3 near ratio", options_.near_ratio);
  in.expect("level-3 memory length T_mem", options_.memory_length);
  in.expect("level-3 far-history lag T_far", options_.far_history_lag);
  in.expect("level-3 far-history stride", static_cast<std::int64_t>(options_.far_history_stride));
  in.expect("level-3 reference far-history lag T_ref", options_.reference_lag);
  const bool surface = in.get_int() != 0;
  geometry::PanelMesh mesh;
  if (surface) mesh = geometry::restore_mesh(in, "the level-3 wetted mesh");
  const std::int64_t count = in.get_int();
  if (count < 0 || count > static_cast<std::int64_t>(options_.steps) + 1) {
    throw CheckpointError(fmt::format("{}: {} past wetted surfaces do not fit a level-3 run of {} steps", in.what(), count,
                                      options_.steps));
  }
  std::vector<PastSurface> past(static_cast<std::size_t>(count));
  for (PastSurface& p : past) {
    p.points = in.get_matrix();
    const Index k = p.points.rows();
    if (p.points.cols() != 3) {
      throw CheckpointError(fmt::format("{}: past source points with {} columns, expected 3", in.what(), p.points.cols()));
    }
    p.strength = in.get_matrix("a past surface's strengths", k, 1);
    p.density = in.get_matrix();
    const Index n = p.density.rows();
    if (p.density.cols() != 1 || n > k) {
      throw CheckpointError(fmt::format("{}: {} past panel densities for {} source points", in.what(), n, k));
    }
    const Eigen::MatrixXd corners = in.get_matrix("a past surface's panel corners", n, 12);
    p.corners.resize(static_cast<std::size_t>(n));
    for (Index j = 0; j < n; ++j) {
      for (int c = 0; c < 4; ++c) p.corners[static_cast<std::size_t>(j)][static_cast<std::size_t>(c)] = corners.block<1, 3>(j, 3 * c).transpose();
    }
    p.near_distance2 = in.get_matrix("a past surface's near distances", n, 1);
    p.radius = in.get_matrix("a past surface's panel radii", n, 1);
    in.expect("a past surface's panel count", static_cast<std::int64_t>(n));
    p.panels = n;
    p.time = in.get_double();
    p.reference_strength = in.get_matrix("a past surface's reference strengths", reference_sources_.points.rows(), 1);
    if (options_.mirror_symmetry) p.mirror = surface_mirror_map(p.points, nullptr);
  }
  Eigen::VectorXd convolution = in.get_matrix();
  Eigen::MatrixXd reference_values = in.get_matrix();
  if (reference_values.size() != 0 && (reference_values.rows() != reference_.size() || reference_values.cols() != 7)) {
    throw CheckpointError(fmt::format("{}: reference far-history sums of {} × {} for {} reference panels", in.what(),
                                      reference_values.rows(), reference_values.cols(), reference_.size()));
  }
  const std::int64_t bytes = in.get_int();
  const std::int64_t evaluations = in.get_int();
  const Eigen::MatrixXd counted = in.get_matrix();
  if (counted.size() != 0 && counted.size() != static_cast<Index>(options_.steps) + 1) {
    throw CheckpointError(fmt::format("{}: {} lags of the reference far history for a level-3 run of {} steps", in.what(),
                                      counted.size(), options_.steps));
  }
  BodyNonlinearTimings timings;
  timings.rankine = in.get_double();
  timings.coefficients = in.get_double();
  timings.solve = in.get_double();
  if (surface) {
    set_surface(mesh);
    if (convolution.size() != 0 && convolution.size() != panels_.size()) {
      throw CheckpointError(fmt::format("{}: {} convolution values for the {} panels of the level-3 wetted mesh", in.what(),
                                        convolution.size(), panels_.size()));
    }
  } else {
    surface_set_ = false;
  }
  past_ = std::move(past);
  past_.reserve(static_cast<std::size_t>(options_.steps) + 1);
  convolution_ = std::move(convolution);
  reference_values_ = std::move(reference_values);
  bytes_ = static_cast<std::size_t>(bytes);
  evaluations_ = static_cast<std::size_t>(evaluations);
  reference_counted_.assign(static_cast<std::size_t>(counted.size()), 0);
  for (Index l = 0; l < counted.size(); ++l) reference_counted_[static_cast<std::size_t>(l)] = counted(l) != 0.0 ? 1 : 0;
  timings_ = timings;
}

namespace {

/// One target's fit in carry_to_points: its neighbours (nearest first, the first k used), its
/// tangent basis and the weighted normal equations in the basis (1, offset·t1, offset·t2).
struct CarryFit {
  std::vector<std::pair<double, Index>> near;  ///< (distance², source point)
  std::size_t k = 0;
  bool coincident = false;  ///< near[0] coincides with the target: its values are taken
  bool linear = false;      ///< the linear fit is determined (else inverse-distance weighting)
  Vec3 t1, t2;
  Eigen::Matrix3d normal_matrix;
  Eigen::LDLT<Eigen::Matrix3d> ldlt;
  /// Neighbour a's offset from the target in the fit's basis (1, offset·t1, offset·t2).
  [[nodiscard]] Eigen::Vector3d basis(const Points& from_points, const Vec3& c, std::size_t a) const {
    const Vec3 d = from_points.row(near[a].second).transpose() - c;
    return {1.0, d.dot(t1), d.dot(t2)};
  }
};

void check_carry(const Points& from_points, const Points& from_normals, Index values, const Points& to_points,
                 const Points& to_normals, int neighbours, double min_spread) {
  const Index nf = from_points.rows();
  SEAKEEP_VERIFY(nf > 0 && values == nf && from_normals.rows() == nf && to_normals.rows() == to_points.rows(),
                 "carry_to_points: {} source points, {} values, {} source normals; {} targets, {} target normals", nf,
                 values, from_normals.rows(), to_points.rows(), to_normals.rows());
  SEAKEEP_VERIFY(neighbours >= 3, "carry_to_points: {} neighbours, at least 3 are needed for a linear fit", neighbours);
  SEAKEEP_VERIFY(min_spread >= 0.0 && min_spread <= 1.0, "carry_to_points: spread ratio {} is not in [0, 1]", min_spread);
}

/// The squared distance within which a target coincides with a source point (1e-9 of the surface's size).
double coincident_distance2(const Points& from_points) {
  const double size = (from_points.colwise().maxCoeff() - from_points.colwise().minCoeff()).norm();
  return std::pow(1e-9 * std::max(size, 1.0), 2);
}

void fit_target(const Points& from_points, const Points& from_normals, const Vec3& c, const Vec3& nc, int neighbours,
                double min_spread, double coincident2, CarryFit& fit) {
  const Index nf = from_points.rows();
  std::vector<std::pair<double, Index>>& near = fit.near;
  near.clear();
  for (Index j = 0; j < nf; ++j) {
    if (from_normals.row(j).dot(nc.transpose()) <= 0.3) continue;  // the other side of a thin surface
    near.emplace_back((from_points.row(j).transpose() - c).squaredNorm(), j);
  }
  if (near.empty()) {  // no source on this side: take the nearest of all
    for (Index j = 0; j < nf; ++j) near.emplace_back((from_points.row(j).transpose() - c).squaredNorm(), j);
  }
  const auto wanted = static_cast<std::size_t>(neighbours);
  const std::size_t most = std::min(std::max(wanted, max_carry_neighbours), near.size());
  std::size_t k = std::min(wanted, near.size());
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(min_spread > 0.0 ? most : k), near.end());
  fit.coincident = near.front().first <= coincident2;
  fit.k = 1;
  if (fit.coincident) return;
  // Tangent-plane coordinates about the target; weights 1/d² favour the closest points.
  Vec3 t1 = std::abs(nc.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  fit.t1 = (t1 - t1.dot(nc) * nc).normalized();
  fit.t2 = nc.cross(fit.t1);
  // The weighted normal equations of the fit, one neighbour at a time.
  Eigen::Matrix3d& normal_matrix = fit.normal_matrix;
  normal_matrix.setZero();
  const auto add = [&](std::size_t a) {
    const Eigen::Vector3d basis = fit.basis(from_points, c, a);
    normal_matrix += (1.0 / near[a].first) * basis * basis.transpose();
  };
  for (std::size_t a = 0; a < k; ++a) add(a);
  // The fit's gradient is determined along both tangent directions only if the neighbours spread
  // along both: the weighted covariance of their tangent offsets (the gradient block of the normal
  // matrix, less the mean) must have its smaller eigenvalue ≥ min_spread × its larger. Where it has
  // not (the nearest points lie along one line: on a mesh whose panels lie closer along the girth
  // than the stations do, one station's), the next-nearest points are added until it has, or
  // max(neighbours, max_carry_neighbours) are used.
  const auto spread_enough = [&] {
    const double total = normal_matrix(0, 0);
    const Eigen::Vector2d mean = normal_matrix.block<2, 1>(1, 0) / total;
    const Eigen::Matrix2d spread = normal_matrix.block<2, 2>(1, 1) / total - mean * mean.transpose();
    const Eigen::Vector2d lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(spread, Eigen::EigenvaluesOnly).eigenvalues();
    return lambda(0) >= min_spread * lambda(1);
  };
  while (min_spread > 0.0 && k < most && !spread_enough()) add(k++);
  fit.k = k;
  fit.ldlt.compute(normal_matrix);
  const double scale = normal_matrix.diagonal().maxCoeff();
  const double smallest = fit.ldlt.vectorD().cwiseAbs().minCoeff();
  fit.linear = k >= 3 && fit.ldlt.info() == Eigen::Success && smallest > 1e-10 * scale;
}

/// Checks the arguments, then calls use(i, target point, fit) for every target in order.
template <class Use>
void for_each_fit(const Points& from_points, const Points& from_normals, Index values, const Points& to_points,
                  const Points& to_normals, int neighbours, double min_spread, Use&& use) {
  check_carry(from_points, from_normals, values, to_points, to_normals, neighbours, min_spread);
  const double coincident2 = coincident_distance2(from_points);
  CarryFit fit;
  fit.near.reserve(static_cast<std::size_t>(from_points.rows()));
  for (Index i = 0; i < to_points.rows(); ++i) {
    const Vec3 c = to_points.row(i).transpose();
    fit_target(from_points, from_normals, c, to_normals.row(i).transpose(), neighbours, min_spread, coincident2, fit);
    use(i, c, fit);
  }
}

}  // namespace

Eigen::MatrixXd carry_to_points(const Points& from_points, const Points& from_normals, const Eigen::MatrixXd& values,
                                const Points& to_points, const Points& to_normals, int neighbours, double min_spread) {
  Eigen::MatrixXd out(to_points.rows(), values.cols());
  for_each_fit(from_points, from_normals, values.rows(), to_points, to_normals, neighbours, min_spread,
               [&](Index i, const Vec3& c, const CarryFit& fit) {
    if (fit.coincident) {
      out.row(i) = values.row(fit.near.front().second);
      return;
    }
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3, values.cols());
    Eigen::RowVectorXd idw = Eigen::RowVectorXd::Zero(values.cols());
    for (std::size_t a = 0; a < fit.k; ++a) {
      const Index j = fit.near[a].second;
      const double weight = 1.0 / fit.near[a].first;
      rhs += weight * fit.basis(from_points, c, a) * values.row(j);
      idw += weight * values.row(j);
    }
    if (fit.linear) {
      out.row(i) = fit.ldlt.solve(rhs).row(0);
    } else {
      out.row(i) = idw / fit.normal_matrix(0, 0);  // collinear neighbours: inverse-distance weighting
    }
  });
  return out;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> carry_weights(const Points& from_points, const Points& from_normals,
                                                           const Points& to_points, const Points& to_normals,
                                                           int neighbours, double min_spread) {
  std::vector<Eigen::Triplet<double>> entries;
  for_each_fit(from_points, from_normals, from_points.rows(), to_points, to_normals, neighbours, min_spread,
               [&](Index i, const Vec3& c, const CarryFit& fit) {
    if (fit.coincident) {
      entries.emplace_back(i, fit.near.front().second, 1.0);
      return;
    }
    // The fit's value at the target is e0ᵀ M⁻¹ Σ_a w_a b_a v_a, so neighbour a's weight is w_a b_aᵀ M⁻¹ e0.
    const Eigen::Vector3d m0 = fit.linear ? Eigen::Vector3d(fit.ldlt.solve(Eigen::Vector3d::UnitX())) : Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < fit.k; ++a) {
      const double weight = 1.0 / fit.near[a].first;
      const double alpha = fit.linear ? weight * fit.basis(from_points, c, a).dot(m0) : weight / fit.normal_matrix(0, 0);
      entries.emplace_back(i, fit.near[a].second, alpha);
    }
  });
  Eigen::SparseMatrix<double, Eigen::RowMajor> w(to_points.rows(), from_points.rows());
  w.setFromTriplets(entries.begin(), entries.end());
  return w;
}

}  // namespace seakeep::bem
