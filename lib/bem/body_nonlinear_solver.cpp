// SPDX-License-Identifier: Apache-2.0
#include <seakeep/bem/body_nonlinear_solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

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
  past_.reserve(static_cast<std::size_t>(options.steps) + 1);
}

void BodyNonlinearSolver::set_surface(const geometry::PanelMesh& wetted) {
  const auto start = Clock::now();
  panels_ = prepare_panels(wetted);
  rankine_ = assemble_rankine(panels_);
  surface_set_ = true;
  timings_.rankine += seconds_since(start);
}

Eigen::MatrixXd BodyNonlinearSolver::impulsive_potential(const Eigen::MatrixXd& normal_velocity) const {
  SEAKEEP_VERIFY(surface_set_, "level 3: no wetted surface set");
  return rankine_.potential * rankine_.solve(normal_velocity, Eigen::MatrixXd());
}

Eigen::MatrixXd BodyNonlinearSolver::impulsive_gradient_x(const Eigen::MatrixXd& normal_velocity) const {
  SEAKEEP_VERIFY(surface_set_, "level 3: no wetted surface set");
  return rankine_.gradient_x * rankine_.solve(normal_velocity, Eigen::MatrixXd());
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
  Eigen::VectorXd memory_x = Eigen::VectorXd::Zero(moving ? n : 0);
  const green::TransientKernelTable* table = options_.kernel_table;
  // The past surfaces taken and their weights (T_mem, the far-history blocks; all at 1 by default).
  const std::vector<std::pair<int, double>> terms = memory_terms(options_, M);
  const auto term_count = static_cast<Index>(terms.size());
  std::size_t evaluations = 0;
  for (const auto& [m, factor] : terms) evaluations += static_cast<std::size_t>(past_[static_cast<std::size_t>(m)].points.rows());
  evaluations *= static_cast<std::size_t>(n);
  const bool adaptive = options_.near_adaptive;
  const double resolution = options_.near_resolution;
  // A near pair is integrated adaptively only when the past panel is many acceptance cells wide
  // (its longest side beyond threshold × resolution × a lower bound of its image distance).
  const double threshold = options_.near_adaptive_threshold;
  const auto needs_adaptive = [&](const PastSurface& s, Index k, const Vec3& p, double shift) {
    const auto& v = s.corners[static_cast<std::size_t>(k)];
    const double side = std::max({(v[1] - v[0]).norm(), (v[2] - v[3]).norm(), (v[3] - v[0]).norm(), (v[2] - v[1]).norm()});
    const Vec3 c = 0.25 * (v[0] + v[1] + v[2] + v[3]);
    const double dx = p.x() - c.x() + shift, dy = p.y() - c.y(), dz = p.z() + c.z();
    const double rho = std::max(std::sqrt(dx * dx + dy * dy + dz * dz) - s.radius[k], -p.z());
    return side > threshold * resolution * rho;
  };
  std::size_t extra = 0;
  if (M > 0) {
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : extra)
    for (Index i = 0; i < n; ++i) {
      const Vec3 p = panels_.collocation.row(i).transpose();
      const Vec3 ni = panels_.normals.row(i).transpose();
      double sum_n = 0.0, sum_p = 0.0, sum_x = 0.0;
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
        for (Index k = 0; k < k_count; ++k) {
          const double dx = p.x() - s.points(k, 0) + shift, dy = p.y() - s.points(k, 1);
          const double z = p.z() + s.points(k, 2);
          if (adaptive && k < s.panels && dx * dx + dy * dy + z * z < s.near_distance2[k] &&
              needs_adaptive(s, k, p, shift)) {
            // A near pair: the kernel integrated over the past panel, not taken at its centroid.
            double pn = 0.0, pp = 0.0, px = 0.0;
            extra += detail::adaptive_panel_rule(s.corners[static_cast<std::size_t>(k)], p, shift, resolution,
                                         [&](const Vec3& c, double w) {
                                           const double ex = p.x() - c.x() + shift, ey = p.y() - c.y();
                                           const double rr = std::hypot(ex, ey);
                                           const green::TransientGreen kk = kernel(rr, p.z() + c.z());
                                           const double dr = rr > 0.0 ? (ex * ni.x() + ey * ni.y()) / rr : 0.0;
                                           pn += w * (kk.dGft_dR * dr + kk.dGft_dZ * ni.z());
                                           pp += w * kk.Gf_t;
                                           if (moving && rr > 0.0) px += w * kk.dGft_dR * ex / rr;
                                         });
            const double d = factor * s.density[k];
            sum_n += d * pn;
            sum_p += d * pp;
            sum_x += d * px;
            continue;
          }
          // Table: √(dx² + dy²), not std::hypot (no overflow at ship scales; hypot costs ~5 ns a
          // call), and the table's memory evaluation (no Gf, unused here; AVX2 where the CPU has it):
          // benchmarks/bem/bench_level3_kernel. Exact kernel: std::hypot as level 1 takes it, so
          // that the two agree to rounding (the power series near β = 8 magnifies an ulp of r by
          // e^{β²/4} ≈ 10⁷: tests/bem/test_body_nonlinear_solver.cpp).
          double r;
          green::TransientGreen kern;
          if (table != nullptr) {
            r = std::sqrt(dx * dx + dy * dy);
            kern = table->evaluate_memory(r, z, lag, g);
          } else {
            r = std::hypot(dx, dy);
            kern = green::transient_green(r, z, lag, g);
          }
          const double q = factor * s.strength[k];
          const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
          sum_n += q * (kern.dGft_dR * dr_dn + kern.dGft_dZ * ni.z());
          sum_p += q * kern.Gf_t;
          if (moving && r > 0.0) sum_x += q * kern.dGft_dR * dx / r;
        }
      }
      memory_n[i] = sum_n;
      memory_phi[i] = sum_p;
      if (moving) memory_x[i] = sum_x;
    }
  }
  evaluations_ += evaluations + extra;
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
  if (moving) out.gradient_x = rankine_.gradient_x * sigma + memory_x;

  // Keep σ^M with this step's geometry: panel centroids and, at speed, the waterline segments
  // (derivation of the line term in convolution_history.cpp).
  const double w = (M == 0 ? 0.5 : 1.0) * dt;
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  PastSurface past;
  past.time = M * dt;
  past.panels = n;
  std::vector<Vec3> line_point;
  std::vector<double> line_strength;
  if (moving && options_.waterline_integral && !panels_.mesh.waterline.empty()) {
    const geometry::WaterlineGeometry wl = geometry::waterline_geometry(panels_.mesh);
    for (Index s = 0; s < wl.lengths.size(); ++s) {
      const int panel = wl.panels[static_cast<std::size_t>(s)];
      if (panel < 0 || wl.lengths[s] <= 0.0) continue;
      const double weight = speed * speed * wl.normals(s, 0) * panels_.normals(panel, 0) * wl.lengths[s] / (4.0 * pi * g);
      Vec3 c = 0.5 * (wl.start.row(s) + wl.end.row(s)).transpose();
      c.z() = 0.0;
      line_point.push_back(c);
      line_strength.push_back(w * weight * sigma[panel]);
    }
  }
  const auto lines = static_cast<Index>(line_point.size());
  past.points.resize(n + lines, 3);
  past.strength.resize(n + lines);
  past.points.topRows(n) = panels_.collocation;
  past.density = (-inv_4pi * w) * sigma;
  past.strength.head(n) = panels_.areas.cwiseProduct(past.density);
  past.corners.resize(static_cast<std::size_t>(n));
  past.near_distance2.resize(n);
  past.radius.resize(n);
  for (Index j = 0; j < n; ++j) {
    const int k = panels_.mesh.corner_count(j);
    const Vec3 centre = panels_.collocation.row(j).transpose();
    std::array<Vec3, 4>& c = past.corners[static_cast<std::size_t>(j)];
    double radius = 0.0;
    for (int v = 0; v < k; ++v) {
      c[static_cast<std::size_t>(v)] = panels_.mesh.corner(j, v);
      radius = std::max(radius, (c[static_cast<std::size_t>(v)] - centre).norm());
    }
    if (k == 3) c[3] = c[2];
    past.near_distance2[j] = std::pow(options_.near_ratio * radius, 2);
    past.radius[j] = radius;
  }
  for (Index s = 0; s < lines; ++s) {
    past.points.row(n + s) = line_point[static_cast<std::size_t>(s)].transpose();
    past.strength[n + s] = line_strength[static_cast<std::size_t>(s)];
  }
  // Per point (panels and waterline segments) its 3 coordinates and strength; per panel its density,
  // 4 corners (12), near-pair distance and radius (15).
  bytes_ += (static_cast<std::size_t>(n + lines) * 4 + static_cast<std::size_t>(n) * 15) * sizeof(double);
  if (bytes_ > options_.memory_budget_bytes) {
    // A memory-budget refusal (exit status 9, docs/robustness.md), as the estimate before the run gives.
    throw ResourceError(fmt::format("level 3: the past surfaces take {:.1f} MiB, over the budget of {:.1f} MiB at step {}",
                                    static_cast<double>(bytes_) / 1048576.0,
                                    static_cast<double>(options_.memory_budget_bytes) / 1048576.0, M));
  }
  past_.push_back(std::move(past));
  timings_.solve += seconds_since(start);
  return out;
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
  }
  out.put(convolution_);
  out.put(static_cast<std::int64_t>(bytes_));
  out.put(static_cast<std::int64_t>(evaluations_));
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
  }
  Eigen::VectorXd convolution = in.get_matrix();
  const std::int64_t bytes = in.get_int();
  const std::int64_t evaluations = in.get_int();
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
  bytes_ = static_cast<std::size_t>(bytes);
  evaluations_ = static_cast<std::size_t>(evaluations);
  timings_ = timings;
}

Eigen::VectorXd rankine_potential_at(const geometry::PanelMesh& mesh, const Eigen::VectorXd& sigma, const Points& points) {
  SEAKEEP_VERIFY(sigma.size() == mesh.panel_count(), "rankine_potential_at: {} source strengths for {} panels",
                 sigma.size(), mesh.panel_count());
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  Eigen::VectorXd out(points.rows());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < points.rows(); ++i) {
    const Vec3 p = points.row(i).transpose();
    double sum = 0.0;
    Vec3 corners[4];
    for (Index j = 0; j < mesh.panel_count(); ++j) {
      const int k = mesh.corner_count(j);
      for (int c = 0; c < k; ++c) corners[c] = mesh.corner(j, c);
      const double direct = green::rankine_panel(corners, k, p).potential;
      const double image = green::rankine_panel_image(corners, k, p).potential;
      sum += sigma[j] * (-inv_4pi * (direct - image));
    }
    out[i] = sum;
  }
  return out;
}

Eigen::MatrixXd carry_to_points(const Points& from_points, const Points& from_normals, const Eigen::MatrixXd& values,
                                const Points& to_points, const Points& to_normals, int neighbours, double min_spread) {
  const Index nf = from_points.rows();
  const Index nt = to_points.rows();
  SEAKEEP_VERIFY(nf > 0 && values.rows() == nf && from_normals.rows() == nf && to_normals.rows() == nt,
                 "carry_to_points: {} source points, {} values, {} source normals; {} targets, {} target normals", nf,
                 values.rows(), from_normals.rows(), nt, to_normals.rows());
  SEAKEEP_VERIFY(neighbours >= 3, "carry_to_points: {} neighbours, at least 3 are needed for a linear fit", neighbours);
  SEAKEEP_VERIFY(min_spread >= 0.0 && min_spread <= 1.0, "carry_to_points: spread ratio {} is not in [0, 1]", min_spread);
  const double size = (from_points.colwise().maxCoeff() - from_points.colwise().minCoeff()).norm();
  const double coincident2 = std::pow(1e-9 * std::max(size, 1.0), 2);
  Eigen::MatrixXd out(nt, values.cols());
  std::vector<std::pair<double, Index>> near;
  near.reserve(static_cast<std::size_t>(nf));
  for (Index i = 0; i < nt; ++i) {
    const Vec3 c = to_points.row(i).transpose();
    const Vec3 nc = to_normals.row(i).transpose();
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
    if (near.front().first <= coincident2) {
      out.row(i) = values.row(near.front().second);
      continue;
    }
    // Tangent-plane coordinates about the target; weights 1/d² favour the closest points.
    Vec3 t1 = std::abs(nc.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    t1 = (t1 - t1.dot(nc) * nc).normalized();
    const Vec3 t2 = nc.cross(t1);
    // The weighted normal equations of the fit, in basis (1, offset·t1, offset·t2), and its right-hand
    // sides, one neighbour at a time.
    Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3, values.cols());
    Eigen::RowVectorXd idw = Eigen::RowVectorXd::Zero(values.cols());
    const auto add = [&](std::size_t a) {
      const Index j = near[a].second;
      const Vec3 d = from_points.row(j).transpose() - c;
      const double weight = 1.0 / near[a].first;
      const Eigen::Vector3d basis(1.0, d.dot(t1), d.dot(t2));
      normal_matrix += weight * basis * basis.transpose();
      rhs += weight * basis * values.row(j);
      idw += weight * values.row(j);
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
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal_matrix);
    const double scale = normal_matrix.diagonal().maxCoeff();
    const double smallest = ldlt.vectorD().cwiseAbs().minCoeff();
    if (k >= 3 && ldlt.info() == Eigen::Success && smallest > 1e-10 * scale) {
      out.row(i) = ldlt.solve(rhs).row(0);
    } else {
      out.row(i) = idw / normal_matrix(0, 0);  // collinear neighbours: inverse-distance weighting
    }
  }
  return out;
}

}  // namespace seakeep::bem
