// SPDX-License-Identifier: Apache-2.0
#include <seakeep/motion/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <seakeep/core/error.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/motion/rigid_body.hpp>

namespace seakeep::motion {

namespace {

/// Bow and stern points of the mean waterline with the keel depth there (the deepest vertex within
/// 5 % of the length from each end), for the level-1 dry-end check.
struct HullEnd {
  const char* name;
  double x;
  double depth;
};

std::array<HullEnd, 2> hull_ends(const geometry::PanelMesh& wetted) {
  const auto x = wetted.vertices.col(0);
  const double x_min = x.minCoeff(), x_max = x.maxCoeff();
  const double band = 0.05 * (x_max - x_min);
  double d_aft = 0.0, d_fwd = 0.0;
  for (Index v = 0; v < wetted.vertex_count(); ++v) {
    const double z = wetted.vertices(v, 2);
    if (x[v] <= x_min + band) d_aft = std::max(d_aft, -z);
    if (x[v] >= x_max - band) d_fwd = std::max(d_fwd, -z);
  }
  return {HullEnd{"bow", x_max, d_fwd}, HullEnd{"stern", x_min, d_aft}};
}

struct Prepared {
  SimulationInfo info;
  std::unique_ptr<forces::PotentialForceModel> model;
  std::array<HullEnd, 2> ends{};
};

Prepared prepare(const SimulationSetup& s) {
  SEAKEEP_VERIFY(s.hull != nullptr, "simulation: no hull");
  SEAKEEP_VERIFY(std::isfinite(s.dt) && s.dt > 0.0, "simulation: time step dt = {} s must be positive", s.dt);
  SEAKEEP_VERIFY(std::isfinite(s.duration) && s.duration >= s.dt,
                 "simulation: duration {} s must be at least one time step (dt = {} s)", s.duration, s.dt);
  SEAKEEP_VERIFY(std::isfinite(s.speed), "simulation: forward speed {} m/s must be finite", s.speed);
  SEAKEEP_VERIFY(s.level == forces::Level::linear || s.level == forces::Level::froude_krylov,
                 "simulation: level {} ({}) is not implemented yet: levels 1 (linear) and 2 (froude_krylov) are",
                 static_cast<int>(s.level), forces::to_string(s.level));
  SEAKEEP_VERIFY(std::any_of(s.free_dofs.begin(), s.free_dofs.end(), [](bool b) { return b; }),
                 "simulation: no free degree of freedom");
  SEAKEEP_VERIFY(s.g > 0.0 && s.rho > 0.0, "simulation: gravity {} and density {} must be positive", s.g, s.rho);
  SEAKEEP_VERIFY(s.fk_subdivision >= 1 && s.fk_subdivision <= 16,
                 "simulation: fk_subdivision {} must lie in 1..16", s.fk_subdivision);
  const double steps_real = s.duration / s.dt;
  SEAKEEP_VERIFY(steps_real < 1e7, "simulation: {} steps of dt = {} s is too many", steps_real, s.dt);
  const int steps = static_cast<int>(std::lround(steps_real));

  // Mass properties: defaults from the mean wetted hull, then the setup's overrides.
  geometry::PanelisationOptions wet = s.wetted_mesh;
  wet.half = false;
  const geometry::PanelMesh mean = geometry::panelise_wetted(*s.hull, wet);
  const geometry::Hydrostatics h = geometry::compute_hydrostatics(mean);
  const geometry::HullParticulars particulars = s.hull->particulars();
  forces::MassProperties mp = forces::default_mass_properties(particulars, h, s.rho);
  if (s.mass) {
    SEAKEEP_VERIFY(std::isfinite(*s.mass) && *s.mass > 0.0, "simulation: mass {} kg must be positive", *s.mass);
    mp.mass = *s.mass;
  }
  if (s.cog) {
    SEAKEEP_VERIFY(s.cog->allFinite(), "simulation: centre of gravity is not finite");
    mp.cog = *s.cog;
  }
  const Vec3 radii(0.35 * particulars.beam, 0.25 * particulars.length, 0.25 * particulars.length);
  mp.inertia = forces::inertia_from_radii(mp.mass, s.radii_of_gyration.value_or(radii));
  if (s.inertia) {
    SEAKEEP_VERIFY(s.inertia->allFinite() && (s.inertia->diagonal().array() > 0.0).all(),
                   "simulation: inertia diagonal ({}, {}, {}) kg m² must be positive", (*s.inertia)(0, 0),
                   (*s.inertia)(1, 1), (*s.inertia)(2, 2));
    mp.inertia = *s.inertia;
  }

  forces::PotentialModelOptions o;
  o.level = s.level;
  o.hull = s.hull;
  o.mass = mp;
  o.wave = s.wave;
  o.dt = s.dt;
  o.steps = steps + 1;
  o.g = s.g;
  o.rho = s.rho;
  o.wetted_mesh = wet;
  o.fk_mesh = s.fk_mesh;
  o.fk_subdivision = s.fk_subdivision;
  o.memory_budget_bytes = s.memory_budget_bytes;
  o.speed = s.speed;
  o.steady_disturbance = s.steady_disturbance;
  o.m_terms = s.m_terms;

  Prepared p;
  p.ends = hull_ends(mean);
  // Level 1 is linear about the mean hull: refuse an incident wave whose trough uncovers the keel
  // at the bow or stern (motions are checked again as the run goes).
  if (s.wave && s.level == forces::Level::linear) {
    for (const HullEnd& end : p.ends) {
      for (int n = 0; n <= steps; ++n) {
        const double eta = s.wave->elevation(end.x + s.speed * n * s.dt, 0.0, n * s.dt);
        SEAKEEP_VERIFY(eta >= -end.depth,
                       "level 1: the incident wave leaves the {} dry: elevation {:.4g} m at x = {:.4g} m, t = {:.4g} s "
                       "is below the keel there ({:.4g} m); level 1 is linear about the mean hull: use a smaller wave "
                       "or level 2",
                       end.name, eta, end.x, n * s.dt, -end.depth);
      }
    }
  }
  p.model = std::make_unique<forces::PotentialForceModel>(o);

  SimulationInfo& info = p.info;
  info.mass_properties = mp;
  info.added_mass_infinite = p.model->impulsive_added_mass();
  info.restoring = p.model->restoring();
  info.displaced_mass = s.rho * h.volume;
  info.wetted_panels = p.model->wetted_mesh().panel_count();
  info.fk_panels = p.model->fine_panels();
  info.steps = steps;
  // Stiffest free mode: C v = ω² (M + A∞) v on the free block.
  std::vector<int> idx;
  for (int k = 0; k < 6; ++k) {
    if (s.free_dofs[static_cast<std::size_t>(k)]) idx.push_back(k);
  }
  const auto nf = static_cast<Index>(idx.size());
  Eigen::MatrixXd mf(nf, nf), cf(nf, nf);
  const Mat6 m = mp.matrix() + info.added_mass_infinite;
  for (Index i = 0; i < nf; ++i) {
    for (Index j = 0; j < nf; ++j) {
      mf(i, j) = m(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
      cf(i, j) = info.restoring(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
    }
  }
  const Eigen::MatrixXd a = mf.partialPivLu().solve(cf);
  const Eigen::VectorXcd ev = a.eigenvalues();
  double omega2 = 0.0;
  for (Index i = 0; i < ev.size(); ++i) omega2 = std::max(omega2, std::abs(ev[i]));
  info.omega_max = std::sqrt(omega2);
  const auto integrator = make_integrator(s.integrator);
  info.dt_limit = info.omega_max > 0.0 ? integrator->stability_limit() / info.omega_max : INFINITY;
  SEAKEEP_VERIFY(s.dt <= info.dt_limit,
                 "simulation: time step dt = {} s is beyond the stability bound of {} (ω_max Δt ≤ {}, ω_max = {:.4g} "
                 "rad/s from C and M + A∞ of the free modes): use dt ≤ {:.4g} s",
                 s.dt, to_string(s.integrator), integrator->stability_limit(), info.omega_max, info.dt_limit);
  return p;
}

}  // namespace

SimulationInfo check_setup(const SimulationSetup& setup) { return prepare(setup).info; }

SimulationResult simulate(const SimulationSetup& setup, const SampleCallback& on_sample) {
  Prepared p = prepare(setup);
  const bool small = setup.level == forces::Level::linear;
  RigidBodySystem system(*p.model, p.info.mass_properties, setup.free_dofs, small);
  const auto integrator = make_integrator(setup.integrator);

  Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
  for (int k = 0; k < 6; ++k) {
    if (!setup.free_dofs[static_cast<std::size_t>(k)]) continue;
    y[k] = setup.initial_displacement[k];
    y[6 + k] = setup.initial_velocity[k];
  }
  if (!small) {
    // Ω = R [TΘ]⁻¹ dΘ/dt.
    const Mat3 r = Pose::from_displacements(y.head<6>()).rotation;
    y.segment<3>(9) = r * euler_rate_matrix(y.segment<3>(3)).inverse() * Vec3(y.segment<3>(9));
  }

  SimulationResult result;
  result.info = p.info;
  result.samples.reserve(static_cast<std::size_t>(p.info.steps) + 1);
  const Vec3 cog = p.info.mass_properties.cog;
  auto emit = [&](double t) {
    TimeSample sample;
    sample.t = t;
    sample.displacement = y.head<6>();
    sample.velocity = system.displacement_rate(y);
    sample.forces = system.accepted_forces();
    sample.acceleration = system.accepted_acceleration();
    if (small && setup.wave) {
      for (const HullEnd& end : p.ends) {
        const double x_rel = end.x - cog.x();
        const double z_body = sample.displacement[2] - x_rel * sample.displacement[4];
        const double relative = setup.wave->elevation(end.x + setup.speed * t, 0.0, t) - z_body;
        if (relative >= -end.depth) continue;
        const std::string message = fmt::format(
            "level 1: at t = {:.4g} s the {} is out of the water: relative elevation {:.4g} m below the mean "
            "waterline exceeds the keel depth {:.4g} m there; level 1 stays linear about the mean hull (level 2 "
            "integrates the incident and hydrostatic pressures over the instantaneous hull)",
            t, end.name, -relative, end.depth);
        if (setup.stop_on_emergence) throw ParameterError(message);
        if (result.emerged_samples++ == 0 && setup.notice) setup.notice(message);
        break;
      }
    }
    if (on_sample) {
      sample.panel_potential = p.model->panel_potential();
      on_sample(sample);
      sample.panel_potential = nullptr;
    }
    result.samples.push_back(sample);
  };

  system.accept(0.0, y);
  emit(0.0);
  for (int n = 0; n < p.info.steps; ++n) {
    const double t = n * setup.dt;
    integrator->step(system, t, setup.dt, y);
    SEAKEEP_VERIFY(y.allFinite(), "simulation: the state is no longer finite at t = {} s (dt = {} s)",
                   t + setup.dt, setup.dt);
    const double t1 = (n + 1) * setup.dt;
    system.accept(t1, y);
    emit(t1);
    if (setup.progress) setup.progress("simulation", static_cast<double>(n + 1) / p.info.steps);
  }
  return result;
}

}  // namespace seakeep::motion
