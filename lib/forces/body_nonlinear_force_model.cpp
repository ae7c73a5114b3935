// SPDX-License-Identifier: Apache-2.0
#include <seakeep/forces/body_nonlinear_force_model.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>
#include <seakeep/forces/exact_wrench.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/green/rankine.hpp>

namespace seakeep::forces {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bem::BodyNonlinearOptions solver_options(const BodyNonlinearModelOptions& o) {
  bem::BodyNonlinearOptions s;
  s.dt = o.common.dt;
  s.steps = o.common.steps;
  s.g = o.common.g;
  s.speed = o.common.speed;
  s.waterline_integral = o.common.waterline_integral;
  s.memory_budget_bytes = o.common.memory_budget_bytes;
  s.near_adaptive = o.near_adaptive;
  s.near_resolution = o.near_resolution;
  s.near_adaptive_threshold = o.near_adaptive_threshold;
  s.memory_length = o.memory_length;
  s.far_history_lag = o.far_history_lag;
  s.far_history_stride = o.far_history_stride;
  s.reference_lag = o.reference_lag;
  s.mirror_symmetry = o.mirror_symmetry;
  return s;
}

/// Points and normals of a BemPanels rotated into the body frame of a pose.
void to_body(const bem::BemPanels& p, const Pose& pose, Points* points, Points* normals) {
  const Mat3 rt = pose.rotation.transpose();
  points->resize(p.size(), 3);
  normals->resize(p.size(), 3);
  for (Index i = 0; i < p.size(); ++i) {
    points->row(i) = (rt * (p.collocation.row(i).transpose() - pose.translation)).transpose();
    normals->row(i) = (rt * p.normals.row(i).transpose()).transpose();
  }
}

/// Collocation data of the original (unmapped) wetted panels at level 4: they may lie above z = 0
/// under a crest, which bem::prepare_panels refuses, and they are never solved on.
bem::BemPanels original_panels(const geometry::PanelMesh& wetted) {
  bem::BemPanels out;
  out.mesh = geometry::full_mesh(wetted);
  const geometry::PanelMesh& m = out.mesh;
  out.normals = m.normals;
  out.areas = m.areas;
  out.collocation.resize(m.panel_count(), 3);
  for (Index p = 0; p < m.panel_count(); ++p) {
    Vec3 corners[4];
    const int k = m.corner_count(p);
    for (int c = 0; c < k; ++c) corners[c] = m.corner(p, c);
    out.collocation.row(p) = green::panel_centroid(corners, k).transpose();
  }
  return out;
}

}  // namespace

bool uses_kernel_table(KernelChoice kernel, Index mean_panels, int steps) {
  const double n = static_cast<double>(mean_panels);
  const double evaluations = 0.5 * n * n * static_cast<double>(steps) * static_cast<double>(steps);
  return kernel == KernelChoice::table || (kernel == KernelChoice::automatic && evaluations > 5e5);
}

BodyNonlinearForceModel::BodyNonlinearForceModel(const BodyNonlinearModelOptions& options)
    : options_(options), dt_(options.common.dt), speed_(options.common.speed), solver_(solver_options(options)) {
  const PotentialModelOptions& o = options.common;
  SEAKEEP_VERIFY(o.hull != nullptr, "level 3: no hull");
  SEAKEEP_VERIFY(std::isfinite(o.mass.mass) && o.mass.mass > 0.0, "level 3: mass {} kg must be positive", o.mass.mass);
  SEAKEEP_VERIFY(o.rho > 0.0 && o.g > 0.0, "level 3: density {} and gravity {} must be positive", o.rho, o.g);
  SEAKEEP_VERIFY(o.fk_subdivision >= 1 && o.fk_subdivision <= 16, "level 3: Froude-Krylov subdivision {} must lie in 1..16",
                 o.fk_subdivision);
  SEAKEEP_VERIFY(o.near_quadrature == 1,
                 "level 3: near_quadrature = {} is not implemented (the memory coefficients use the centroid rule, 1)",
                 o.near_quadrature);
  SEAKEEP_VERIFY(options.carry_neighbours >= 3 && options.carry_neighbours <= 32,
                 "level 3: carry_neighbours = {} must lie in 3..32", options.carry_neighbours);
  SEAKEEP_VERIFY(std::isfinite(options.mapping_max_turn_deg) && options.mapping_max_turn_deg > 0.0 &&
                     options.mapping_max_turn_deg <= 180.0,
                 "level 4: mapping_max_turn_deg = {} must lie in (0, 180]", options.mapping_max_turn_deg);
  SEAKEEP_VERIFY(options.field_points.rows() == options.field_normals.rows() &&
                     (options.field_points.rows() == 0 || (options.field_points.cols() == 3 && options.field_normals.cols() == 3)),
                 "level 3: {} field points need as many normals, 3 coordinates each (got {})", options.field_points.rows(),
                 options.field_normals.rows());
  if (o.wave) {
    SEAKEEP_VERIFY(std::abs(o.wave->gravity() - o.g) <= 1e-9 * o.g && std::abs(o.wave->density() - o.rho) <= 1e-9 * o.rho,
                   "the wave was built with g = {}, rho = {} but the simulation uses g = {}, rho = {}",
                   o.wave->gravity(), o.wave->density(), o.g, o.rho);
  }
  geometry::PanelisationOptions wet = o.wetted_mesh;
  wet.half = false;
  options_.common.wetted_mesh = wet;
  mean_ = geometry::panelise_wetted(*o.hull, wet);
  hydrostatics_ = geometry::compute_hydrostatics(mean_);
  restoring_ = restoring_about(hydrostatics_, o.mass.mass, o.mass.cog, o.rho, o.g, o.mass.cog);
  fine_ = froude_krylov_mesh(*o.hull, o.fk_mesh, o.fk_subdivision);
  rest_residual_ = forces::rest_residual(fine_, o.mass, o.rho, o.g, o.rest_residual_tolerance, 3);

  const Index n = mean_.panel_count();
  if (uses_kernel_table(options.kernel, n, o.steps)) {
    table_ = std::make_unique<green::TransientKernelTable>();
    bem::BodyNonlinearOptions s = solver_options(options_);
    s.kernel_table = table_.get();
    solver_ = bem::BodyNonlinearSolver(s);
  }
  solver_.set_reference_surface(mean_);  // the far history's reference surface (when reference_lag is set)
  // A∞ of the mean hull until the first accept (the simulation's stability bound reads it).
  solver_.set_surface(mean_);
  body_ = solver_.panels();
  g_now_ = o.mass.cog;
  modes_ = bem::mode_normals(body_, g_now_);
  weights_ = (modes_.array().colwise() * body_.areas.array()).matrix();
  phi_inf_ = solver_.impulsive_potential(modes_);
  added_mass_ = -o.rho * weights_.transpose() * phi_inf_;
  panel_.potential = Eigen::VectorXd::Zero(n);
  panel_.dphi_dt = Eigen::VectorXd::Zero(n);
  panel_.sigma = Eigen::VectorXd::Zero(n);
  panel_.collocation = &body_.collocation;
  panel_.normals = &body_.normals;
  panel_.mesh = &body_.mesh;
}

geometry::SurfaceElevation BodyNonlinearForceModel::mapping_surface(double t) const {
  const waves::IncidentWave* wave = options_.common.wave.get();
  if (!options_.body_exact || wave == nullptr) return geometry::calm_water();
  const double shift = speed_ * t;  // the ship frame advances with the ship: x = x* + U t
  return [wave, t, shift](double x, double y) { return wave->elevation(x + shift, y, t); };
}

BodyNonlinearForceModel::~BodyNonlinearForceModel() = default;

void BodyNonlinearForceModel::check_mapping(const geometry::PanelMesh& wet, const geometry::PanelMesh& mapped,
                                            const geometry::SurfaceElevation& eta, const BodyState& state, int step,
                                            WettedMeshRecord* record) const {
  double eta_min = std::numeric_limits<double>::infinity(), eta_max = -eta_min;
  for (Index v = 0; v < wet.vertex_count(); ++v) {
    const double e = eta(wet.vertices(v, 0), wet.vertices(v, 1));
    eta_min = std::min(eta_min, e);
    eta_max = std::max(eta_max, e);
  }
  const double limit = options_.mapping_max_turn_deg;
  double worst_turn = 0.0, min_ratio = std::numeric_limits<double>::infinity();
  std::vector<Index> bad;
  for (Index p = 0; p < wet.panel_count(); ++p) {
    const double ratio = mapped.areas[p] / wet.areas[p];
    const double c = std::clamp(wet.normal(p).dot(mapped.normal(p)), -1.0, 1.0);
    const double turn = std::isfinite(c) && mapped.areas[p] > 0.0 ? std::acos(c) * 180.0 / pi : 180.0;
    worst_turn = std::max(worst_turn, turn);
    min_ratio = std::min(min_ratio, std::isfinite(ratio) ? ratio : 0.0);
    if (turn > limit || !(mapped.areas[p] > 0.0)) bad.push_back(p);
  }
  record->mapping_max_turn_deg = worst_turn;
  record->mapping_min_area_ratio = min_ratio;
  record->elevation_min = eta_min;
  record->elevation_max = eta_max;
  if (bad.empty()) return;
  std::string list;
  for (std::size_t k = 0; k < std::min<std::size_t>(bad.size(), 6); ++k) {
    const Index p = bad[k];
    list += fmt::format("{}panel {} at x = {:.3g} m, z = {:.3g} m (normal turned {:.1f}°, area ×{:.3g})",
                        k ? "; " : "", p, wet.centroids(p, 0), wet.centroids(p, 2),
                        std::acos(std::clamp(wet.normal(p).dot(mapped.normal(p)), -1.0, 1.0)) * 180.0 / pi,
                        mapped.areas[p] / wet.areas[p]);
  }
  const std::string cause = worst_turn >= 90.0 ? "panel inversion" : "mapping distortion";
  throw BodyExactBreakdown(
      state.t, step, bad, cause,
      fmt::format("level 4 stopped at t = {:.4g} s (step {}): {}: the map z -> z - eta_I turns {} of {} panels by more "
                  "than {:.0f}° (largest {:.1f}°): {}{}; eta_I over the hull {:.3g} to {:.3g} m, heave {:.4g} m, "
                  "pitch {:.4g}°; the mapped surface is no longer the hull's image (use level 3, a smaller wave, or "
                  "finer girth panels near the waterline)",
                  state.t, step, cause, bad.size(), wet.panel_count(), limit, worst_turn, list,
                  bad.size() > 6 ? "; ..." : "", eta_min, eta_max, state.displacement[2],
                  state.displacement[4] * 180.0 / pi));
}

Eigen::VectorXd BodyNonlinearForceModel::normal_velocity(const Points& x, const Points& n, const BodyState& state,
                                                        const Vec3& g_now) const {
  const Vec3 v_g = state.velocity.head<3>();
  const Vec3 omega = state.velocity.tail<3>();
  // The stream U e_x on the instantaneous normals, U n_x = U n'_x (the steady disturbance: the
  // normal of the unrotated hull) + U (n_x − n'_x) (the rotated stream, the m-terms of level 1
  // exactly), n' = Rᵀ n the body-frame normal; either part can be switched off as at level 1.
  const bool steady = speed_ != 0.0 && options_.common.steady_disturbance;
  const bool m_terms = speed_ != 0.0 && options_.common.m_terms;
  const Mat3 rotation = Pose::from_displacements(state.displacement, options_.common.mass.cog).rotation;
  const waves::IncidentWave* wave = options_.common.wave.get();
  Eigen::VectorXd vn(x.rows());
  for (Index i = 0; i < x.rows(); ++i) {
    const Vec3 p = x.row(i).transpose();
    const Vec3 ni = n.row(i).transpose();
    double v = (v_g + omega.cross(p - g_now)).dot(ni);
    if (steady || m_terms) {
      const double body_nx = rotation.col(0).dot(ni);  // (Rᵀ n)_x
      if (steady) v += speed_ * body_nx;
      if (m_terms) v += speed_ * (ni.x() - body_nx);
    }
    if (wave) v -= wave->velocity(Vec3(p.x() + speed_ * state.t, p.y(), p.z()), state.t).dot(ni);
    vn[i] = v;
  }
  return vn;
}

Points BodyNonlinearForceModel::physical_gradient(Points g) const {
  // φ(x, y, z) = φ'(x, y, z − η_I(x, y)) on the original panels, φ' the solution on the mapped ones:
  // ∂φ/∂x = ∂φ'/∂x − η_x ∂φ'/∂z, ∂φ/∂y = ∂φ'/∂y − η_y ∂φ'/∂z, ∂φ/∂z = ∂φ'/∂z.
  if (eta_slope_.rows() == 0) return g;
  g.col(0) -= (eta_slope_.col(0).array() * g.col(2).array()).matrix();
  g.col(1) -= (eta_slope_.col(1).array() * g.col(2).array()).matrix();
  return g;
}

Points BodyNonlinearForceModel::point_velocities(const Points& x, const BodyState& state, const Vec3& g_now) {
  const Vec3 v_g = state.velocity.head<3>();
  const Vec3 omega = state.velocity.tail<3>();
  Points v(x.rows(), 3);
  for (Index i = 0; i < x.rows(); ++i) v.row(i) = (v_g + omega.cross(x.row(i).transpose() - g_now)).transpose();
  return v;
}

Eigen::MatrixXd BodyNonlinearForceModel::known_rates(const BodyState& state) const {
  // Dv_n/Dt following a body point, less the acceleration term n·(a_G + α × r) (METHOD.md §5):
  // with Dn/Dt = Ω × n, Dr/Dt = Ω × r and the convective velocity U e_x + V of the point.
  const bem::BemPanels& p = body_;
  const Vec3 v_g = state.velocity.head<3>();
  const Vec3 omega = state.velocity.tail<3>();
  const waves::IncidentWave* wave = options_.common.wave.get();
  const double h = 1e-5 * std::max(1.0, options_.common.hull->particulars().length);
  Eigen::MatrixXd rates = Eigen::MatrixXd::Zero(p.size(), 2);
  for (Index i = 0; i < p.size(); ++i) {
    const Vec3 x = p.collocation.row(i).transpose();
    const Vec3 ni = p.normals.row(i).transpose();
    const Vec3 r = x - g_now_;
    const Vec3 v_point = v_g + omega.cross(r);
    const Vec3 dn = omega.cross(ni);
    if (wave) {
      const Vec3 e(x.x() + speed_ * state.t, x.y(), x.z());
      const Vec3 c = Vec3(speed_, 0.0, 0.0) + v_point;  // convective velocity of the point
      Vec3 du = wave->acceleration(e, state.t);
      const double c_norm = c.norm();
      if (c_norm > 0.0) {
        // Directional derivative along c by a centred difference over ±1e-5 L (as level 1 along x).
        const Vec3 step = (h / c_norm) * c;
        du += c_norm * (wave->velocity(e + step, state.t) - wave->velocity(e - step, state.t)) / (2.0 * h);
      }
      rates(i, 0) = -du.dot(ni) - wave->velocity(e, state.t).dot(dn);
    }
    double rot = dn.dot(v_point) + ni.dot(omega.cross(omega.cross(r)));
    if (speed_ != 0.0 && options_.common.m_terms) rot += speed_ * dn.x();  // d/dt of U (n_x − n'_x)
    rates(i, 1) = rot;
  }
  return rates;
}

void BodyNonlinearForceModel::accept(const BodyState& state) {
  const int m = static_cast<int>(memory_force_.size());
  SEAKEEP_VERIFY(std::abs(state.t - m * dt_) <= 1e-9 * std::max(1.0, state.t),
                 "level 3: accepted time {} s is not step {} at Δt = {} s", state.t, m, dt_);
  const PotentialModelOptions& o = options_.common;
  const double rho = o.rho;

  // Re-panelise the hull at its pose (ship frame) below z = 0 (level 3) or below the incident
  // surface η_I (level 4, which then maps it to z = 0 by z → z − η_I, METHOD.md §6).
  auto start = Clock::now();
  const Pose pose = Pose::from_displacements(state.displacement, o.mass.cog);
  const geometry::SurfaceElevation eta = mapping_surface(state.t);
  geometry::PanelisationInfo info;
  geometry::PanelMesh wet;
  try {
    wet = geometry::panelise_below(*o.hull, eta, pose, o.wetted_mesh, &info);
  } catch (const ParameterError&) {
    throw;
  } catch (const Error& e) {
    if (!options_.body_exact) throw;
    throw BodyExactBreakdown(state.t, m, {}, "re-panelisation below the incident surface",
                             fmt::format("level 4 stopped at t = {:.4g} s (step {}): the hull cannot be meshed below "
                                         "the incident surface at heave {:.4g} m, pitch {:.4g}°: {}",
                                         state.t, m, state.displacement[2], state.displacement[4] * 180.0 / pi, e.what()));
  }
  WettedMeshRecord record;
  record.t = state.t;
  record.panels = wet.panel_count();
  record.triangles = info.triangles;
  record.max_aspect_ratio = info.max_aspect_ratio;
  record.min_area = wet.areas.minCoeff();
  record.max_area = wet.areas.maxCoeff();
  record.dropped_keel_fraction = info.dropped_keel_fraction;
  if (options_.body_exact) {
    const geometry::PanelMesh mapped = geometry::map_to_mean_surface(wet, eta);
    check_mapping(wet, mapped, eta, state, m, &record);
    record.volume = geometry::volume_below(wet, eta);
    meshes_.push_back(record);
    profile_.meshing += seconds_since(start);
    solver_.set_surface(mapped);
    body_ = original_panels(wet);
  } else {
    record.volume = geometry::compute_hydrostatics(wet).volume;
    meshes_.push_back(record);
    profile_.meshing += seconds_since(start);
    solver_.set_surface(wet);
    body_ = solver_.panels();
  }
  // v_n, the modes and the pressures on the original panels; φ from the solved (mapped) ones,
  // panel for panel (the mapping keeps the panels and their order).
  const bem::BemPanels& p = body_;
  const Index n = p.size();

  start = Clock::now();
  g_now_ = o.mass.cog + state.displacement.head<3>();
  modes_ = bem::mode_normals(p, g_now_);
  weights_ = (modes_.array().colwise() * p.areas.array()).matrix();
  phi_inf_ = solver_.impulsive_potential(modes_);
  // A∞_jk = −ρ ∬ φ∞_k n_j dS on this step's mesh (METHOD.md §5, Decision: refreshed every step).
  added_mass_ = -rho * weights_.transpose() * phi_inf_;
  const Eigen::VectorXd vn = normal_velocity(p.collocation, p.normals, state, g_now_);
  profile_.solve += seconds_since(start);

  const bem::StepPotential sp = solver_.step(vn);

  start = Clock::now();
  Accepted now;
  now.pose = pose;
  now.state = state;
  now.g_now = g_now_;
  to_body(p, pose, &now.body_points, &now.body_normals);
  now.phi = sp.impulsive + sp.memory;
  if (options_.exact_rankine_carry) {
    now.mesh = solver_.panels().mesh;
    now.sigma = sp.sigma;
    now.convolution = solver_.convolution_potential();
  }
  // The earlier steps' φ and v_n at this step's body-fixed points (eq. 21 on a re-meshed hull).
  const bool dry_zero = options_.dry_points == DryPointRule::zero;
  std::vector<Eigen::VectorXd> phi_then, vn_then;
  for (const Accepted& a : previous_) {
    // x: the body-fixed points where the body was then; x_solved: where φ was solved for them then
    // (level 4: mapped by that step's η_I; level 3: the same points).
    const geometry::SurfaceElevation eta_then = mapping_surface(a.state.t);
    Points x(n, 3), nn(n, 3);
    for (Index i = 0; i < n; ++i) {
      x.row(i) = a.pose.apply(now.body_points.row(i).transpose()).transpose();
      nn.row(i) = (a.pose.rotation * now.body_normals.row(i).transpose()).transpose();
    }
    Points x_solved = x;
    if (options_.body_exact) {
      for (Index i = 0; i < n; ++i) x_solved(i, 2) -= eta_then(x(i, 0), x(i, 1));
    }
    Eigen::VectorXd phi;
    if (options_.exact_rankine_carry) {
      phi = bem::rankine_potential_at(a.mesh, a.sigma, x_solved, options_.mirror_symmetry) +
            bem::carry_to_points(a.body_points, a.body_normals, a.convolution, now.body_points, now.body_normals,
                                 options_.carry_neighbours);
    } else {
      phi = bem::carry_to_points(a.body_points, a.body_normals, a.phi, now.body_points, now.body_normals,
                                 options_.carry_neighbours);
    }
    for (Index i = 0; i < n; ++i) {
      // Dry then (above z = 0, level 4: above η_I): φ = 0 (METHOD.md §5, the default), or under
      // DryPointRule::continued the earlier φ continued there (as computed above).
      if (x_solved(i, 2) > 0.0) {
        if (dry_zero) phi[i] = 0.0;
        ++profile_.dry_carried;
      }
    }
    phi_then.push_back(std::move(phi));
    vn_then.push_back(normal_velocity(x, nn, a.state, a.g_now));
  }
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(n);
  if (previous_.size() == 1) {
    rate = (now.phi - phi_then[0]) / dt_ - solver_.impulsive_potential((vn - vn_then[0]) / dt_);
  } else if (previous_.size() == 2) {
    rate = (3.0 * now.phi - 4.0 * phi_then[1] + phi_then[0]) / (2.0 * dt_) -
           solver_.impulsive_potential((3.0 * vn - 4.0 * vn_then[1] + vn_then[0]) / (2.0 * dt_));
  }
  Vec6 force = rho * weights_.transpose() * rate;
  // Level 4: the slope of η_I at the original panels, for the chain rule of the mapped solution's
  // gradient (physical_gradient); empty at level 3 or with the correction off.
  eta_slope_.resize(0, 2);
  if (options_.body_exact && options_.mapped_gradient_correction && o.wave) {
    const double h = 1e-5 * std::max(1.0, o.hull->particulars().length);
    eta_slope_.resize(n, 2);
    for (Index i = 0; i < n; ++i) {
      const double x = p.collocation(i, 0), y = p.collocation(i, 1);
      eta_slope_(i, 0) = (eta(x + h, y) - eta(x - h, y)) / (2.0 * h);
      eta_slope_(i, 1) = (eta(x, y + h) - eta(x, y - h)) / (2.0 * h);
    }
  }
  const Points gradient = physical_gradient(sp.gradient);  // the whole ∇φ at the (original) panels
  // The memory part of ∇φ: the whole less its impulsive part (D_x, D_y, D_z) A⁻¹ v_n, needed by the
  // forward-speed term and the convective term only.
  Points gradient_memory;
  if (speed_ != 0.0 || options_.convective_term) {
    gradient_memory = gradient - physical_gradient(solver_.impulsive_gradient(vn));
  }
  if (speed_ != 0.0) {
    // The memory part of −ρ U ∬ ∂φ/∂x n dS.
    force -= rho * speed_ * weights_.transpose() * gradient_memory.col(0);
  }
  const Points velocities = point_velocities(p.collocation, state, g_now_);
  if (options_.convective_term) {
    // The memory part of −ρ ∬ (V·∇φ) n dS, extrapolated over the step with the rest of the memory
    // force (as −ρ U ∬ ∂φ_mem/∂x n dS is; a frame advancing at U − δ with the hull surging at δ
    // then gives the towed hull's forces exactly, tests/forces/test_convective_term.cpp).
    force -= rho * weights_.transpose() * (velocities.array() * gradient_memory.array()).rowwise().sum().matrix();
  }
  if (options_.quadratic_pressure) {
    // −ρ (∇φ_I·∇φ + ½|∇φ|²) of eq. (15) at the accepted step (its force ρ ∬ (…) n dS, n out of the body).
    const waves::IncidentWave* wave = o.wave.get();
    Eigen::VectorXd q(n);
    for (Index i = 0; i < n; ++i) {
      const Vec3 grad = gradient.row(i).transpose();
      double v = 0.5 * grad.squaredNorm();
      if (wave) {
        const Vec3 x = p.collocation.row(i).transpose();
        v += wave->velocity(Vec3(x.x() + speed_ * state.t, x.y(), x.z()), state.t).dot(grad);
      }
      q[i] = v;
    }
    force += rho * weights_.transpose() * q;
  }
  memory_force_.push_back(force);
  if (previous_.size() == 2) previous_.erase(previous_.begin());
  previous_.push_back(std::move(now));

  // Panel values for derived responses.
  panel_.collocation = &p.collocation;
  panel_.normals = &p.normals;
  panel_.mesh = &p.mesh;
  panel_.potential = previous_.back().phi;
  panel_.sigma = sp.sigma;
  panel_.gradient = gradient;
  if (options_.field_points.rows() > 0) {
    // φ at the field points (ship frame), in the frame the surfaces were solved in (level 4: mapped),
    // and at z = 0 there where the point lies above the free surface (level 4: the incident one): the
    // free surface's value below it, not eq. (12) above z = 0, where its memory kernel does not hold.
    // With each point's vertical stencil for ∂φ/∂z (forces::vertical_stencil; the point above stops at
    // the free surface, the mapped z′ = 0 at level 4), steps of 1e-4 L.
    Points solved = options_.field_points;
    for (Index i = 0; i < solved.rows(); ++i) solved(i, 2) = std::min(solved(i, 2) - eta(solved(i, 0), solved(i, 1)), 0.0);
    const Points stencil = vertical_stencil(solved, 1e-4 * std::max(1.0, o.hull->particulars().length));
    const Points normals = options_.field_normals.replicate(3, 1);
    stencil_values(stencil, solver_.potential_at(stencil, normals), panel_.field_potential,
                   panel_.field_vertical_velocity);
  }
  const Eigen::MatrixXd known = known_rates(state);
  dphi_dt_known_ = rate + solver_.impulsive_potential(known.col(0) + known.col(1));
  if (speed_ != 0.0) dphi_dt_known_ -= speed_ * gradient.col(0);
  if (options_.convective_term) {
    // −V·∇φ of eq. (20) in the panels' ∂φ/∂t (the pressure output), at the accepted state.
    dphi_dt_known_ -= (velocities.array() * gradient.array()).rowwise().sum().matrix();
  }
  panel_.dphi_dt = dphi_dt_known_;
  ++profile_.accepts;
  profile_.carry += seconds_since(start);
}

void BodyNonlinearForceModel::set_accepted_acceleration(const Vec6& acceleration) {
  panel_.dphi_dt = dphi_dt_known_ + phi_inf_ * acceleration;
}

Vec6 BodyNonlinearForceModel::memory_force(double t) const {
  const auto n = memory_force_.size();
  SEAKEEP_VERIFY(n > 0, "level 3: evaluate() before the first accept()");
  const double s = (t - static_cast<double>(n - 1) * dt_) / dt_;
  const Vec6& f0 = memory_force_[n - 1];
  const int order = options_.common.memory_extrapolation;
  if (n == 1 || order <= 0) return f0;
  const Vec6& f1 = memory_force_[n - 2];
  if (n == 2 || order == 1) return f0 + s * (f0 - f1);
  const Vec6& f2 = memory_force_[n - 3];
  return f0 * ((s + 1.0) * (s + 2.0) / 2.0) - f1 * (s * (s + 2.0)) + f2 * (s * (s + 1.0) / 2.0);
}

ForceBreakdown BodyNonlinearForceModel::evaluate(const BodyState& state) const {
  const auto start = Clock::now();
  const PotentialModelOptions& o = options_.common;
  ForceBreakdown out;
  Vec6 dyn, hs;
  exact_wrench(fine_, state, o.mass.cog, o.wave.get(), speed_, o.rho, o.g, &dyn, &hs);
  hs[2] -= o.mass.mass * o.g;
  out.froude_krylov = dyn;
  out.hydrostatic = hs - rest_residual_;
  // Impulsive pressures of the known rates of the body condition, exact at the stage time on the
  // mesh of the last accepted step.
  const Eigen::MatrixXd known = known_rates(state);
  const Eigen::MatrixXd dphi = solver_.impulsive_potential(known);
  if (o.wave) out.diffraction_impulsive = o.rho * weights_.transpose() * dphi.col(0);
  out.forward_speed = o.rho * weights_.transpose() * dphi.col(1);
  Eigen::VectorXd vn;
  if (speed_ != 0.0 || options_.convective_term) vn = normal_velocity(body_.collocation, body_.normals, state, g_now_);
  Points gradient;  // the impulsive response's whole gradient (level 4: with the map's chain rule)
  if (speed_ != 0.0 || options_.convective_term) gradient = physical_gradient(solver_.impulsive_gradient(vn));
  if (speed_ != 0.0) out.forward_speed -= o.rho * speed_ * weights_.transpose() * gradient.col(0);
  if (options_.convective_term) {
    // The impulsive part of −ρ ∬ (V·∇φ) n dS at the stage (its memory part is in `memory`).
    const Points v = point_velocities(body_.collocation, state, g_now_);
    const Eigen::VectorXd v_grad = (v.array() * gradient.array()).rowwise().sum().matrix();
    out.convective = -o.rho * weights_.transpose() * v_grad;
  }
  out.memory = memory_force(state.t);
  evaluate_seconds_ += seconds_since(start);
  ++evaluate_calls_;
  return out;
}

namespace {

constexpr Index record_fields = 12;

Eigen::VectorXd record_column(const WettedMeshRecord& r) {
  Eigen::VectorXd c(record_fields);
  c << r.t, static_cast<double>(r.panels), r.triangles, r.max_aspect_ratio, r.min_area, r.max_area, r.volume,
      r.mapping_max_turn_deg, r.mapping_min_area_ratio, r.elevation_min, r.elevation_max, r.dropped_keel_fraction;
  return c;
}

WettedMeshRecord record_from(const Eigen::VectorXd& c) {
  WettedMeshRecord r;
  r.t = c[0];
  r.panels = static_cast<Index>(c[1]);
  r.triangles = static_cast<int>(c[2]);
  r.max_aspect_ratio = c[3];
  r.min_area = c[4];
  r.max_area = c[5];
  r.volume = c[6];
  r.mapping_max_turn_deg = c[7];
  r.mapping_min_area_ratio = c[8];
  r.elevation_min = c[9];
  r.elevation_max = c[10];
  r.dropped_keel_fraction = c[11];
  return r;
}

}  // namespace

void BodyNonlinearForceModel::save_state(StateWriter& out) const {
  out.section("forces.body_nonlinear_force_model");
  // What the constructor built from the options, checked on restore (a checkpoint of another case
  // or level fails here with the value that differs, if the driver's checks let it through).
  out.put(static_cast<std::int64_t>(level()));
  out.put(static_cast<std::int64_t>(mean_.panel_count()));
  out.put(dt_);
  out.put(speed_);
  out.put(static_cast<std::int64_t>(options_.common.steps));
  out.put(static_cast<std::int64_t>(options_.exact_rankine_carry));
  out.put(static_cast<std::int64_t>(options_.dry_points));
  out.put(static_cast<std::int64_t>(options_.carry_neighbours));
  out.put(static_cast<std::int64_t>(options_.common.memory_extrapolation));
  out.put(options_.mapping_max_turn_deg);
  out.put(static_cast<std::int64_t>(options_.convective_term));
  out.put(static_cast<std::int64_t>(options_.quadratic_pressure));
  out.put(static_cast<std::int64_t>(options_.mapped_gradient_correction));
  out.put(memory_force_);
  Eigen::MatrixXd records(record_fields, static_cast<Index>(meshes_.size()));
  for (std::size_t k = 0; k < meshes_.size(); ++k) records.col(static_cast<Index>(k)) = record_column(meshes_[k]);
  out.put(records);
  out.put(static_cast<std::int64_t>(profile_.accepts));
  out.put(static_cast<std::int64_t>(profile_.dry_carried));
  out.put(profile_.meshing);
  out.put(profile_.solve);
  out.put(profile_.carry);
  out.put(evaluate_seconds_);
  out.put(static_cast<std::int64_t>(evaluate_calls_));
  // The last accepted step's original panels (level 4: below η_I; level 3: the solver's mesh).
  if (options_.body_exact) geometry::save_mesh(out, body_.mesh);
  out.put(Eigen::MatrixXd(g_now_));
  out.put(Eigen::MatrixXd(added_mass_));
  out.put(modes_);
  out.put(weights_);
  out.put(phi_inf_);
  out.put(panel_.potential);
  out.put(panel_.dphi_dt);
  out.put(panel_.sigma);
  out.put(dphi_dt_known_);
  out.put(eta_slope_);
  out.put(panel_.gradient);
  out.put(panel_.field_potential);
  out.put(panel_.field_vertical_velocity);
  out.put(static_cast<std::int64_t>(previous_.size()));
  for (const Accepted& a : previous_) {
    out.put(Eigen::MatrixXd(a.pose.rotation));
    out.put(Eigen::MatrixXd(a.pose.translation));
    out.put(a.state.t);
    out.put(Eigen::MatrixXd(a.state.displacement));
    out.put(Eigen::MatrixXd(a.state.velocity));
    out.put(Eigen::MatrixXd(a.g_now));
    out.put(a.body_points);
    out.put(a.body_normals);
    out.put(a.phi);
    if (options_.exact_rankine_carry) {
      geometry::save_mesh(out, a.mesh);
      out.put(a.sigma);
      out.put(a.convolution);
    }
  }
  solver_.save_state(out);
}

void BodyNonlinearForceModel::restore_state(StateReader& in) {
  in.section("forces.body_nonlinear_force_model");
  in.expect("force level", static_cast<std::int64_t>(level()));
  in.expect("mean wetted panels", static_cast<std::int64_t>(mean_.panel_count()));
  in.expect("dt", dt_);
  in.expect("forward speed", speed_);
  in.expect("steps", static_cast<std::int64_t>(options_.common.steps));
  in.expect("exact Rankine carry (0 off, 1 on)", static_cast<std::int64_t>(options_.exact_rankine_carry));
  in.expect("dry-point rule (0 zero, 1 continued)", static_cast<std::int64_t>(options_.dry_points));
  in.expect("carry neighbours", static_cast<std::int64_t>(options_.carry_neighbours));
  in.expect("memory extrapolation order", static_cast<std::int64_t>(options_.common.memory_extrapolation));
  in.expect("level-4 mapping turn limit", options_.mapping_max_turn_deg);
  in.expect("convective term (0 off, 1 on)", static_cast<std::int64_t>(options_.convective_term));
  in.expect("quadratic pressure (0 off, 1 on)", static_cast<std::int64_t>(options_.quadratic_pressure));
  in.expect("level-4 gradient chain rule (0 off, 1 on)", static_cast<std::int64_t>(options_.mapped_gradient_correction));
  std::vector<Vec6> force = in.get_vec6s("the memory forces");
  if (force.empty() || force.size() > static_cast<std::size_t>(options_.common.steps) + 1) {
    throw CheckpointError(fmt::format("{}: {} accepted steps do not fit a level-3 run of {} steps", in.what(), force.size(),
                                      options_.common.steps));
  }
  const Eigen::MatrixXd records = in.get_matrix("the wetted-mesh records", record_fields, static_cast<Index>(force.size()));
  BodyNonlinearProfile profile;
  profile.accepts = static_cast<int>(in.get_int());
  profile.dry_carried = static_cast<int>(in.get_int());
  profile.meshing = in.get_double();
  profile.solve = in.get_double();
  profile.carry = in.get_double();
  const double evaluate_seconds = in.get_double();
  const auto evaluate_calls = static_cast<int>(in.get_int());
  geometry::PanelMesh original;
  if (options_.body_exact) original = geometry::restore_mesh(in, "the level-4 wetted mesh");
  const Eigen::MatrixXd g_now = in.get_matrix("the displaced G", 3, 1);
  const Eigen::MatrixXd added_mass = in.get_matrix("A-infinity", 6, 6);
  const Eigen::MatrixXd modes = in.get_matrix();
  const Index n = modes.rows();
  if (modes.cols() != 6) throw CheckpointError(fmt::format("{}: mode normals with {} columns, expected 6", in.what(), modes.cols()));
  const Eigen::MatrixXd weights = in.get_matrix("the area-weighted modes", n, 6);
  const Eigen::MatrixXd phi_inf = in.get_matrix("phi-infinity of the modes", n, 6);
  const Eigen::VectorXd potential = in.get_matrix("the panel potential", n, 1);
  const Eigen::VectorXd dphi_dt = in.get_matrix("the panel dphi/dt", n, 1);
  const Eigen::VectorXd sigma = in.get_matrix("the panel source strengths", n, 1);
  const Eigen::VectorXd known = in.get_matrix("the panel dphi/dt without the radiation impulsive part", n, 1);
  const Eigen::MatrixXd eta_slope = in.get_matrix();
  const Eigen::MatrixXd gradient = in.get_matrix();
  const Eigen::VectorXd field_potential =
      in.get_matrix("phi at the field points", options_.field_points.rows(), 1);
  const Eigen::VectorXd field_vertical_velocity =
      in.get_matrix("dphi/dz at the field points", options_.field_points.rows(), 1);
  if (gradient.rows() != 0 && (gradient.rows() != n || gradient.cols() != 3)) {
    throw CheckpointError(fmt::format("{}: the panel gradient is {} × {} for {} panels", in.what(), gradient.rows(),
                                      gradient.cols(), n));
  }
  if (eta_slope.rows() != 0 && (eta_slope.rows() != n || eta_slope.cols() != 2)) {
    throw CheckpointError(fmt::format("{}: the level-4 wave slopes are {} × {} for {} panels", in.what(), eta_slope.rows(),
                                      eta_slope.cols(), n));
  }
  const std::int64_t held = in.get_int();
  if (held < 1 || held > 2) throw CheckpointError(fmt::format("{}: {} earlier accepted steps (1 or 2)", in.what(), held));
  std::vector<Accepted> previous(static_cast<std::size_t>(held));
  for (Accepted& a : previous) {
    a.pose.rotation = in.get_matrix("a pose's rotation", 3, 3);
    a.pose.translation = in.get_matrix("a pose's translation", 3, 1);
    a.state.t = in.get_double();
    a.state.displacement = in.get_matrix("an accepted displacement", 6, 1);
    a.state.velocity = in.get_matrix("an accepted velocity", 6, 1);
    a.g_now = in.get_matrix("an accepted G", 3, 1);
    a.body_points = in.get_matrix();
    const Index m = a.body_points.rows();
    if (a.body_points.cols() != 3) {
      throw CheckpointError(fmt::format("{}: body-fixed points with {} columns, expected 3", in.what(), a.body_points.cols()));
    }
    a.body_normals = in.get_matrix("body-fixed normals", m, 3);
    a.phi = in.get_matrix("an accepted potential", m, 1);
    if (options_.exact_rankine_carry) {
      a.mesh = geometry::restore_mesh(in, "an accepted step's solved mesh");
      if (a.mesh.panel_count() != m) {
        throw CheckpointError(fmt::format("{}: an accepted step's solved mesh has {} panels for its {} points", in.what(),
                                          a.mesh.panel_count(), m));
      }
      a.sigma = in.get_matrix("an accepted step's source strengths", m, 1);
      a.convolution = in.get_matrix("an accepted step's convolution potential", m, 1);
    }
  }
  if (previous.back().body_points.rows() != n) {
    throw CheckpointError(fmt::format("{}: the last accepted step has {} points but {} mode normals", in.what(),
                                      previous.back().body_points.rows(), n));
  }
  solver_.restore_state(in);
  if (static_cast<std::size_t>(solver_.steps_taken()) != force.size() || solver_.panels().size() != n) {
    throw CheckpointError(fmt::format("{}: the force model has {} accepted steps on {} panels but its solver {} on {}: the "
                                      "checkpoint is damaged",
                                      in.what(), force.size(), n, solver_.steps_taken(), solver_.panels().size()));
  }
  if (options_.body_exact) {
    if (original.panel_count() != n) {
      throw CheckpointError(fmt::format("{}: the level-4 wetted mesh has {} panels, its mapped mesh {}", in.what(),
                                        original.panel_count(), n));
    }
    body_ = original_panels(original);
  } else {
    body_ = solver_.panels();
  }
  memory_force_ = std::move(force);
  meshes_.clear();
  for (Index k = 0; k < records.cols(); ++k) meshes_.push_back(record_from(records.col(k)));
  profile_ = profile;
  evaluate_seconds_ = evaluate_seconds;
  evaluate_calls_ = evaluate_calls;
  g_now_ = g_now;
  added_mass_ = added_mass;
  modes_ = modes;
  weights_ = weights;
  phi_inf_ = phi_inf;
  previous_ = std::move(previous);
  panel_.collocation = &body_.collocation;
  panel_.normals = &body_.normals;
  panel_.mesh = &body_.mesh;
  panel_.potential = potential;
  panel_.dphi_dt = dphi_dt;
  panel_.sigma = sigma;
  dphi_dt_known_ = known;
  eta_slope_ = eta_slope;
  panel_.gradient = gradient;
  panel_.field_potential = field_potential;
  panel_.field_vertical_velocity = field_vertical_velocity;
}

BodyNonlinearProfile BodyNonlinearForceModel::profile() const {
  BodyNonlinearProfile p = profile_;
  const bem::BodyNonlinearTimings& t = solver_.timings();
  p.rankine = t.rankine;
  p.coefficients = t.coefficients;
  p.solve += t.solve;
  p.forces = evaluate_seconds_;
  p.evaluations = evaluate_calls_;
  p.kernel_evaluations = solver_.kernel_evaluations();
  return p;
}

}  // namespace seakeep::forces
