// SPDX-License-Identifier: Apache-2.0
#include <seakeep/forces/potential_force_model.hpp>

#include <cmath>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/exact_wrench.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/geometry/hydrostatics.hpp>

namespace seakeep::forces {

PotentialForceModel::PotentialForceModel(const PotentialModelOptions& options)
    : level_(options.level), options_(options), dt_(options.dt), speed_(options.speed) {
  SEAKEEP_VERIFY(options.level == Level::linear || options.level == Level::froude_krylov,
                 "potential force model: level {} ({}) is not implemented (levels 1 and 2 are)",
                 static_cast<int>(options.level), to_string(options.level));
  SEAKEEP_VERIFY(options.hull != nullptr, "potential force model: no hull");
  SEAKEEP_VERIFY(std::isfinite(options.dt) && options.dt > 0.0, "time step dt = {} s must be positive", options.dt);
  SEAKEEP_VERIFY(options.steps >= 1, "number of steps {} must be at least 1", options.steps);
  SEAKEEP_VERIFY(std::isfinite(options.mass.mass) && options.mass.mass > 0.0, "mass {} kg must be positive",
                 options.mass.mass);
  SEAKEEP_VERIFY(options.rho > 0.0 && options.g > 0.0, "density {} and gravity {} must be positive", options.rho,
                 options.g);
  SEAKEEP_VERIFY(std::isfinite(options.speed), "potential force model: forward speed U = {} m/s must be finite",
                 options.speed);
  SEAKEEP_VERIFY(options.fk_subdivision >= 1 && options.fk_subdivision <= 16,
                 "Froude-Krylov subdivision {} must lie in 1..16", options.fk_subdivision);
  if (options.wave) {
    SEAKEEP_VERIFY(std::abs(options.wave->gravity() - options.g) <= 1e-9 * options.g &&
                       std::abs(options.wave->density() - options.rho) <= 1e-9 * options.rho,
                   "the wave was built with g = {}, rho = {} but the simulation uses g = {}, rho = {}",
                   options.wave->gravity(), options.wave->density(), options.g, options.rho);
  }
  geometry::PanelisationOptions wet = options.wetted_mesh;
  wet.half = false;
  wetted_ = geometry::panelise_wetted(*options.hull, wet);
  hydrostatics_ = geometry::compute_hydrostatics(wetted_);
  const Vec3& cog = options.mass.cog;
  restoring_ = restoring_about(hydrostatics_, options.mass.mass, cog, options.rho, options.g, cog);

  if (bem::kernel_table_pays_off(wetted_.panel_count(), options.steps)) {
    table_ = std::make_unique<green::TransientKernelTable>();
  }
  bem::HistoryOptions history;
  history.dt = options.dt;
  history.steps = options.steps;
  history.g = options.g;
  history.memory_budget_bytes = options.memory_budget_bytes;
  history.storage = options.history_storage;
  history.kernel_table = table_.get();
  history.speed = speed_;
  history.waterline_integral = options.waterline_integral;
  history.near_quadrature = options.near_quadrature;
  history.near_adaptive = options.near_adaptive;
  solver_ = std::make_unique<bem::TransientSolver>(wetted_, history);
  const bem::BemPanels& panels = solver_->panels();
  if (options.field_points.rows() > 0) {
    // The stencil's first rows are the points themselves, so the solver's check of the points (finite,
    // at or below z = 0) names a bad one by its own index.
    field_stencil_ = vertical_stencil(options.field_points, 1e-4 * std::max(1.0, options.hull->particulars().length));
    solver_->set_field_points(field_stencil_);
  }
  modes_ = bem::mode_normals(panels, cog);
  weights_ = (modes_.array().colwise() * panels.areas.array()).matrix();
  steady_vn_ = Eigen::VectorXd::Zero(panels.size());
  m_modes_ = Eigen::MatrixXd::Zero(panels.size(), 6);
  if (speed_ != 0.0) {
    if (options.steady_disturbance) steady_vn_ = speed_ * panels.normals.col(0);
    if (options.m_terms) {
      // U e_x·(Θ × n) = U (θ n_z − ψ n_y): pitch θ and yaw ψ turn the hull's normals in the stream.
      m_modes_.col(4) = speed_ * panels.normals.col(2);
      m_modes_.col(5) = -speed_ * panels.normals.col(1);
    }
  }
  phi_inf_.resize(panels.size(), 6);
  for (int k = 0; k < 6; ++k) phi_inf_.col(k) = solver_->impulsive_potential(modes_.col(k));
  // A∞_jk = −ρ ∬ φ∞_k n_j dS (n out of the body; the force on the body is ρ ∬ ∂φ/∂t n dS).
  added_mass_ = -options.rho * weights_.transpose() * phi_inf_;
  // Level-1 Froude–Krylov on the mean hull, by the centroid rule on its sub-panels (the same
  // quadrature as level 2, so that the levels differ by the physics, not by the quadrature).
  {
    const geometry::PanelMesh fine_mean = geometry::subdivide(wetted_, options.fk_subdivision);
    fk_points_ = fine_mean.centroids;
    fk_weights_.resize(fine_mean.panel_count(), 6);
    for (Index i = 0; i < fine_mean.panel_count(); ++i) {
      const Vec3 na = fine_mean.normal(i) * fine_mean.areas[i];
      fk_weights_.row(i).head<3>() = na.transpose();
      fk_weights_.row(i).tail<3>() = (fine_mean.centroid(i) - cog).cross(na).transpose();
    }
  }
  panel_.collocation = &panels.collocation;
  panel_.normals = &panels.normals;
  panel_.mesh = &panels.mesh;
  panel_.potential = Eigen::VectorXd::Zero(panels.size());
  panel_.dphi_dt = Eigen::VectorXd::Zero(panels.size());
  panel_.sigma = Eigen::VectorXd::Zero(panels.size());
  dphi_dt_known_ = Eigen::VectorXd::Zero(panels.size());

  if (level_ == Level::froude_krylov) {
    fine_ = froude_krylov_mesh(*options.hull, options.fk_mesh, options.fk_subdivision);
    rest_residual_ = forces::rest_residual(fine_, options.mass, options.rho, options.g, options.rest_residual_tolerance, 2);
  }
}

PotentialForceModel::~PotentialForceModel() = default;

Eigen::VectorXd PotentialForceModel::normal_velocity(const BodyState& state) const {
  // v_n = V·n − ∂φ_I/∂n at the collocation points of the mean hull (n out of the body), plus at
  // speed U n_x + U (θ n_z − ψ n_y); the wave is taken at the earth position x* + U t.
  Eigen::VectorXd vn = modes_ * state.velocity;
  if (speed_ != 0.0) vn += steady_vn_ + m_modes_ * state.displacement;
  if (options_.wave) {
    const bem::BemPanels& p = solver_->panels();
    for (Index i = 0; i < p.size(); ++i) {
      const Vec3 x = earth(p.collocation.row(i).transpose(), state.t);
      vn[i] -= options_.wave->velocity(x, state.t).dot(p.normals.row(i).transpose());
    }
  }
  return vn;
}

Eigen::VectorXd PotentialForceModel::m_term_rate(const BodyState& state) const {
  return m_modes_ * state.velocity;
}

Vec6 PotentialForceModel::speed_impulsive_force(const Eigen::VectorXd& vn) const {
  return -options_.rho * speed_ * weights_.transpose() * solver_->impulsive_gradient_x(vn);
}

void PotentialForceModel::accept(const BodyState& state) {
  const int m = static_cast<int>(memory_projection_.size());
  SEAKEEP_VERIFY(std::abs(state.t - m * dt_) <= 1e-9 * std::max(1.0, state.t),
                 "force model: accepted time {} s is not step {} at Δt = {} s", state.t, m, dt_);
  const Eigen::VectorXd vn = normal_velocity(state);
  const bem::StepPotential sp = solver_->step(vn);
  memory_projection_.push_back(weights_.transpose() * sp.memory);
  const double rho = options_.rho;
  const auto& f = memory_projection_;
  const auto n = f.size();
  Vec6 force = Vec6::Zero();
  Eigen::VectorXd dmem = Eigen::VectorXd::Zero(sp.memory.size());
  if (n == 2) {
    force = rho * (f[1] - f[0]) / dt_;
  } else if (n > 2) {
    force = rho * (3.0 * f[n - 1] - 4.0 * f[n - 2] + f[n - 3]) / (2.0 * dt_);
  }
  if (speed_ != 0.0) {
    // The memory part of −ρ U ∬ ∂φ/∂x n dS: the total ∂φ/∂x less its impulsive part D_x A⁻¹ v_n.
    const Eigen::VectorXd dx_memory = sp.gradient_x - solver_->impulsive_gradient_x(vn);
    force -= rho * speed_ * weights_.transpose() * dx_memory;
  }
  memory_force_.push_back(force);
  // Panel values for derived responses: ∂φ_mem/∂t by the same differences, per panel.
  if (panel_memory_.size() >= 2) {
    dmem = (3.0 * sp.memory - 4.0 * panel_memory_[1] + panel_memory_[0]) / (2.0 * dt_);
  } else if (panel_memory_.size() == 1) {
    dmem = (sp.memory - panel_memory_[0]) / dt_;
  }
  if (panel_memory_.size() == 2) panel_memory_.erase(panel_memory_.begin());
  panel_memory_.push_back(sp.memory);
  panel_.potential = sp.impulsive + sp.memory;
  panel_.sigma = sp.sigma;
  if (field_stencil_.rows() > 0) stencil_values(field_stencil_, sp.field, panel_.field_potential, panel_.field_vertical_velocity);
  dphi_dt_known_ = dmem;
  if (options_.wave) dphi_dt_known_ -= solver_->impulsive_potential(incident_normal_acceleration(state.t));
  if (speed_ != 0.0) {
    // Earth-frame ∂φ/∂t = dφ/dt − U ∂φ/∂x at the moving panel; dφ/dt∞ gains the m-term rate.
    dphi_dt_known_ += solver_->impulsive_potential(m_term_rate(state)) - speed_ * sp.gradient_x;
  }
  panel_.dphi_dt = dphi_dt_known_;
}

void PotentialForceModel::set_accepted_acceleration(const Vec6& acceleration) {
  panel_.dphi_dt = dphi_dt_known_ + phi_inf_ * acceleration;
}

Eigen::VectorXd PotentialForceModel::incident_normal_acceleration(double t) const {
  const bem::BemPanels& p = solver_->panels();
  Eigen::VectorXd a(p.size());
  // d(u_I·n)/dt following the panel: ∂u_I/∂t + U ∂u_I/∂x at the earth position (∂/∂x by a
  // centred difference over ±1e-5 of the hull length: relative error (k h)²/6 < 1e-9).
  const double h = 1e-5 * std::max(1.0, options_.hull->particulars().length);
  for (Index i = 0; i < p.size(); ++i) {
    const Vec3 x = earth(p.collocation.row(i).transpose(), t);
    Vec3 du = options_.wave->acceleration(x, t);
    if (speed_ != 0.0) {
      const Vec3 dx(h, 0.0, 0.0);
      du += speed_ * (options_.wave->velocity(x + dx, t) - options_.wave->velocity(x - dx, t)) / (2.0 * h);
    }
    a[i] = du.dot(p.normals.row(i).transpose());
  }
  return a;
}

Vec6 PotentialForceModel::memory_force(double t) const {
  const auto n = memory_force_.size();
  SEAKEEP_VERIFY(n > 0, "force model: evaluate() before the first accept()");
  const double s = (t - static_cast<double>(n - 1) * dt_) / dt_;
  const Vec6& f0 = memory_force_[n - 1];
  const int order = options_.memory_extrapolation;
  if (n == 1 || order <= 0) return f0;
  const Vec6& f1 = memory_force_[n - 2];
  if (n == 2 || order == 1) return f0 + s * (f0 - f1);
  const Vec6& f2 = memory_force_[n - 3];
  // Quadratic through s = 0, −1, −2.
  return f0 * ((s + 1.0) * (s + 2.0) / 2.0) - f1 * (s * (s + 2.0)) + f2 * (s * (s + 1.0) / 2.0);
}

void PotentialForceModel::exact_wrench(const BodyState& state, Vec6* dynamic_part, Vec6* hydrostatic_part) const {
  forces::exact_wrench(fine_, state, options_.mass.cog, options_.wave.get(), speed_, options_.rho, options_.g,
                       dynamic_part, hydrostatic_part);
}

ForceBreakdown PotentialForceModel::evaluate(const BodyState& state) const {
  ForceBreakdown out;
  if (level_ == Level::linear) {
    out.hydrostatic = -restoring_ * state.displacement;
    if (options_.wave) {
      Eigen::VectorXd pd(fk_points_.rows());
      for (Index i = 0; i < fk_points_.rows(); ++i) {
        pd[i] = options_.wave->evaluate(earth(fk_points_.row(i).transpose(), state.t), state.t).dynamic_pressure;
      }
      out.froude_krylov = -fk_weights_.transpose() * pd;
    }
  } else {
    Vec6 dyn, hs;
    exact_wrench(state, &dyn, &hs);
    hs[2] -= options_.mass.mass * options_.g;
    out.froude_krylov = dyn;
    out.hydrostatic = hs - rest_residual_;
  }
  if (options_.wave) {
    // ∂φ∞_D/∂t = P A⁻¹ (−∂u_I/∂t·n): the impulsive diffraction pressure, exact in time.
    const Eigen::VectorXd dphi = -solver_->impulsive_potential(incident_normal_acceleration(state.t));
    out.diffraction_impulsive = options_.rho * weights_.transpose() * dphi;
  }
  if (speed_ != 0.0) {
    // −ρ U ∬ ∂φ∞/∂x n dS for the whole body condition (steady, radiation B∞ ẋ, m-terms,
    // diffraction), and the m-term rate's impulsive dφ/dt.
    out.forward_speed = speed_impulsive_force(normal_velocity(state)) +
                        options_.rho * weights_.transpose() * solver_->impulsive_potential(m_term_rate(state));
  }
  out.memory = memory_force(state.t);
  return out;
}

void PotentialForceModel::save_state(StateWriter& out) const {
  out.section("forces.potential_force_model");
  out.put(static_cast<std::int64_t>(level_));
  out.put(static_cast<std::int64_t>(wetted_.panel_count()));
  out.put(dt_);
  out.put(speed_);
  out.put(memory_projection_);
  out.put(memory_force_);
  out.put(static_cast<std::int64_t>(panel_memory_.size()));
  for (const Eigen::VectorXd& v : panel_memory_) out.put(v);
  out.put(panel_.potential);
  out.put(panel_.dphi_dt);
  out.put(panel_.sigma);
  out.put(dphi_dt_known_);
  out.put(panel_.field_potential);
  out.put(panel_.field_vertical_velocity);
  solver_->save_state(out);
}

void PotentialForceModel::restore_state(StateReader& in) {
  in.section("forces.potential_force_model");
  in.expect("force level", static_cast<std::int64_t>(level_));
  in.expect("wetted panels", static_cast<std::int64_t>(wetted_.panel_count()));
  in.expect("dt", dt_);
  in.expect("forward speed", speed_);
  std::vector<Vec6> projection = in.get_vec6s("the memory projections");
  std::vector<Vec6> force = in.get_vec6s("the memory forces");
  const Index n = solver_->panels().size();
  if (force.size() != projection.size() || projection.size() > static_cast<std::size_t>(options_.steps)) {
    throw CheckpointError(fmt::format("{}: {} memory projections and {} memory forces do not fit a run of {} steps",
                                      in.what(), projection.size(), force.size(), options_.steps));
  }
  const std::int64_t held = in.get_int();
  if (held < 0 || held > 2) throw CheckpointError(fmt::format("{}: {} panel memories (at most 2)", in.what(), held));
  std::vector<Eigen::VectorXd> panel_memory;
  for (std::int64_t k = 0; k < held; ++k) panel_memory.emplace_back(in.get_matrix("a panel memory", n, 1));
  Eigen::VectorXd potential = in.get_matrix("the panel potential", n, 1);
  Eigen::VectorXd dphi_dt = in.get_matrix("the panel dphi/dt", n, 1);
  Eigen::VectorXd sigma = in.get_matrix("the panel source strengths", n, 1);
  Eigen::VectorXd known = in.get_matrix("the panel dphi/dt without the radiation impulsive part", n, 1);
  // The field values: one per field point, none before the first accepted step.
  const Eigen::MatrixXd field = in.get_matrix();
  const Eigen::MatrixXd field_dz = in.get_matrix();
  const Index k = options_.field_points.rows();
  if ((field.size() != 0 && (field.rows() != k || field.cols() != 1)) || field_dz.rows() != field.rows() ||
      field_dz.cols() != field.cols()) {
    throw CheckpointError(fmt::format("{}: {} × {} field potentials and {} × {} vertical velocities for {} field points",
                                      in.what(), field.rows(), field.cols(), field_dz.rows(), field_dz.cols(), k));
  }
  solver_->restore_state(in);
  if (static_cast<std::size_t>(solver_->steps_taken()) != projection.size()) {
    throw CheckpointError(fmt::format("{}: the force model has {} accepted steps but its solver {}: the checkpoint is "
                                      "damaged",
                                      in.what(), projection.size(), solver_->steps_taken()));
  }
  memory_projection_ = std::move(projection);
  memory_force_ = std::move(force);
  panel_memory_ = std::move(panel_memory);
  panel_.potential = std::move(potential);
  panel_.dphi_dt = std::move(dphi_dt);
  panel_.sigma = std::move(sigma);
  dphi_dt_known_ = std::move(known);
  panel_.field_potential = field.size() != 0 ? Eigen::VectorXd(field.col(0)) : Eigen::VectorXd();
  panel_.field_vertical_velocity = field.size() != 0 ? Eigen::VectorXd(field_dz.col(0)) : Eigen::VectorXd();
}

std::unique_ptr<ForceModel> make_force_model(const PotentialModelOptions& options) {
  if (options.level == Level::body_nonlinear || options.level == Level::body_exact) {
    BodyNonlinearModelOptions o;
    o.common = options;
    o.body_exact = options.level == Level::body_exact;
    return std::make_unique<BodyNonlinearForceModel>(o);
  }
  return std::make_unique<PotentialForceModel>(options);
}

}  // namespace seakeep::forces
