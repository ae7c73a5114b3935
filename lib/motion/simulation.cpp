// SPDX-License-Identifier: Apache-2.0
#include <seakeep/motion/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/motion/rigid_body.hpp>

namespace seakeep::motion {

namespace {

/// The watchdog's check of the accepted forces (a singular or broken hydrodynamic history shows here first).
void check_forces_finite(const Vec6& f, int step, double t) {
  if (f.allFinite()) return;
  throw DivergenceError(t, step,
                        fmt::format("simulation stopped at t = {:.6g} s (step {}): the hydrodynamic or wave forces "
                                    "are no longer finite ({}, {}, {}, {}, {}, {}); check the mesh (degenerate "
                                    "panels), the wave and the time step",
                                    t, step, f[0], f[1], f[2], f[3], f[4], f[5]));
}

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
  std::unique_ptr<forces::ForceModel> model;
  forces::BodyNonlinearForceModel* level3 = nullptr;  ///< the model at levels 3 and 4
  std::array<HullEnd, 2> ends{};
  Points deck_vertices;  ///< levels 2–3: the hull to the deck, for the wetted-surface watchdog
};

/// The wetted-surface watchdog (levels 2–3): the hull's vertices to the deck at the body's pose
/// against the incident surface. None below it: the wetted surface has vanished (the hull left the
/// water); all below: it has no waterline (the deck is under water). Empty when neither.
std::string wetted_surface_fault(const Points& deck, const Vec6& displacement, const Vec3& cog,
                                 const waves::IncidentWave* wave, double speed, double t) {
  if (deck.rows() == 0) return {};
  const Pose pose = Pose::from_displacements(displacement, cog);
  Index below = 0;
  double lowest = INFINITY, highest = -INFINITY;  // clearance z − η of the vertices
  for (Index v = 0; v < deck.rows(); ++v) {
    const Vec3 x = pose.apply(deck.row(v).transpose());
    const double eta = wave != nullptr ? wave->elevation(x.x() + speed * t, x.y(), t) : 0.0;
    const double clearance = x.z() - eta;
    if (clearance < 0.0) ++below;
    lowest = std::min(lowest, clearance);
    highest = std::max(highest, clearance);
  }
  const std::string pose_text = fmt::format("heave {:.4g} m, roll {:.4g} rad, pitch {:.4g} rad", displacement[2],
                                            displacement[3], displacement[4]);
  if (below == 0) {
    return fmt::format("the wetted surface has vanished: the whole hull is out of the water (its lowest point {:.4g} m "
                       "above the surface; {}); likely a motion or a wave too large for the hull (a resonance, an "
                       "initial state far from equilibrium, a wave higher than the draft): use a smaller wave or "
                       "initial state, check the mass and the inertia, or a smaller dt",
                       lowest, pose_text);
  }
  if (below == deck.rows()) {
    return fmt::format("the wetted surface has lost its waterline: the whole hull to the deck is under water (its "
                       "highest point {:.4g} m below the surface; {}); the levels need a surface-piercing hull: use a "
                       "smaller wave or initial state, check the mass (heavier than the displacement?) and the "
                       "freeboard of the hull, or a smaller dt",
                       -highest, pose_text);
  }
  return {};
}

Prepared prepare(const SimulationSetup& s) {
  SEAKEEP_VERIFY(s.hull != nullptr, "simulation: no hull");
  SEAKEEP_VERIFY(std::isfinite(s.dt) && s.dt > 0.0, "simulation: time step dt = {} s must be positive", s.dt);
  SEAKEEP_VERIFY(std::isfinite(s.duration) && s.duration >= s.dt,
                 "simulation: duration {} s must be at least one time step (dt = {} s)", s.duration, s.dt);
  SEAKEEP_VERIFY(std::isfinite(s.speed), "simulation: forward speed {} m/s must be finite", s.speed);
  SEAKEEP_VERIFY(s.level == forces::Level::linear || s.level == forces::Level::froude_krylov ||
                     s.level == forces::Level::body_nonlinear || s.level == forces::Level::body_exact,
                 "simulation: level {} is not valid: levels 1 (linear), 2 (froude_krylov), 3 (body_nonlinear) and 4 "
                 "(body_exact) are",
                 static_cast<int>(s.level));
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
  o.history_storage = s.history_storage;
  o.speed = s.speed;
  o.steady_disturbance = s.steady_disturbance;
  o.m_terms = s.m_terms;
  o.near_quadrature = s.near_quadrature;
  o.near_adaptive = s.near_adaptive;

  Prepared p;
  p.ends = hull_ends(mean);
  if (s.level != forces::Level::linear) {
    geometry::PanelisationOptions deck = s.fk_mesh;
    deck.half = false;
    p.deck_vertices = geometry::panelise_to_deck(*s.hull, deck).vertices;
  }
  // Level 1 is linear about the mean hull: refuse an incident wave whose troughs uncover the keel at
  // the bow and the stern at the same time (the hull would hang in the air at both ends); one end
  // alone is a notice (a transom or a forefoot emerging is what slam statistics count).
  if (s.wave && s.level == forces::Level::linear) {
    bool noticed = false;
    for (int n = 0; n <= steps; ++n) {
      const double t = n * s.dt;
      int dry = 0;
      for (const HullEnd& end : p.ends) {
        if (s.wave->elevation(end.x + s.speed * t, 0.0, t) < -end.depth) ++dry;
      }
      if (dry == 0) continue;
      const double eta_bow = s.wave->elevation(p.ends[0].x + s.speed * t, 0.0, t);
      const double eta_stern = s.wave->elevation(p.ends[1].x + s.speed * t, 0.0, t);
      const std::string where = fmt::format(
          "at t = {:.4g} s the incident elevation is {:.4g} m at the bow (keel {:.4g} m) and {:.4g} m at the "
          "stern (keel {:.4g} m)",
          t, eta_bow, -p.ends[0].depth, eta_stern, -p.ends[1].depth);
      SEAKEEP_VERIFY(dry < 2,
                     "level 1: the incident wave leaves the bow and the stern dry: {}; level 1 is linear about the "
                     "mean hull: use a smaller wave or level 2",
                     where);
      if (!noticed && s.notice) {
        s.notice("level 1: the incident wave alone uncovers the keel at one end: " + where +
                 "; level 1 stays linear about the mean hull");
      }
      noticed = true;
    }
  }
  Index fine_panels = 0;
  if (s.level == forces::Level::body_nonlinear || s.level == forces::Level::body_exact) {
    forces::BodyNonlinearModelOptions o3;
    o3.common = o;
    o3.body_exact = s.level == forces::Level::body_exact;
    o3.memory_length = s.memory_length;
    o3.far_history_lag = s.far_history_lag;
    o3.reference_lag = s.reference_lag;
    o3.far_history_stride = s.far_history_stride;
    o3.carry_neighbours = s.carry_neighbours;
    o3.dry_points = s.dry_points;
    o3.convective_term = s.convective_term;
    o3.quadratic_pressure = s.quadratic_pressure;
    o3.field_points = s.field_points;
    o3.field_normals = s.field_normals;
    o3.near_adaptive = s.near_adaptive;
    auto model = std::make_unique<forces::BodyNonlinearForceModel>(o3);
    p.level3 = model.get();
    fine_panels = model->fine_panels();
    p.model = std::move(model);
  } else {
    o.field_points = s.field_points;
    auto model = std::make_unique<forces::PotentialForceModel>(o);
    fine_panels = model->fine_panels();
    p.model = std::move(model);
  }

  SimulationInfo& info = p.info;
  info.mass_properties = mp;
  info.added_mass_infinite = p.model->impulsive_added_mass();
  info.restoring = p.model->restoring();
  info.displaced_mass = s.rho * h.volume;
  info.wetted_panels = mean.panel_count();
  info.fk_panels = fine_panels;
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
  return simulate(setup, on_sample, RunControl{});
}

namespace {

/// What identifies the run a checkpoint belongs to, besides the force model's own checks.
void put_identity(StateWriter& out, const SimulationSetup& s, const Prepared& p) {
  out.put(static_cast<std::int64_t>(s.level));
  out.put(static_cast<std::int64_t>(s.integrator));
  out.put(static_cast<std::int64_t>(p.info.steps));
  out.put(s.dt);
  std::int64_t mask = 0;
  for (int k = 0; k < 6; ++k) mask |= s.free_dofs[static_cast<std::size_t>(k)] ? (1 << k) : 0;
  out.put(mask);
  out.put(p.info.mass_properties.mass);
}

void check_identity(StateReader& in, const SimulationSetup& s, const Prepared& p) {
  in.expect("level", static_cast<std::int64_t>(s.level));
  in.expect("integrator", static_cast<std::int64_t>(s.integrator));
  in.expect("steps", static_cast<std::int64_t>(p.info.steps));
  in.expect("dt", s.dt);
  std::int64_t mask = 0;
  for (int k = 0; k < 6; ++k) mask |= s.free_dofs[static_cast<std::size_t>(k)] ? (1 << k) : 0;
  in.expect("free-DOF mask", mask);
  in.expect("mass", p.info.mass_properties.mass);
}

/// The incident elevation at the centre of gravity and 1 m off it at t: a different wave (height,
/// length, heading, seed and so its phases) shows here.
std::array<double, 2> wave_probe(const SimulationSetup& s, const Vec3& cog, double t) {
  if (!s.wave) return {0.0, 0.0};
  return {s.wave->elevation(cog.x() + s.speed * t, cog.y(), t), s.wave->elevation(cog.x() + 1.0 + s.speed * t, cog.y() + 1.0, t)};
}

}  // namespace

SimulationResult simulate(const SimulationSetup& setup, const SampleCallback& on_sample, const RunControl& control) {
  Prepared p = prepare(setup);
  const bool checkpoints = control.checkpoint_every > 0 || control.resume != nullptr;
  SEAKEEP_VERIFY(control.checkpoint_every >= 0, "simulation: checkpoint every {} steps: give N ≥ 1 (0: none)",
                 control.checkpoint_every);
  // Every built-in level saves its state; the check stays for a force model that does not.
  SEAKEEP_VERIFY(!checkpoints || p.model->supports_checkpoint(),
                 "simulation: the force model of level {} ({}) does not save its state: checkpoint and restart are "
                 "not available for it",
                 static_cast<int>(setup.level), forces::to_string(setup.level));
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

  // The watchdog (issue 8): a non-finite state or a motion beyond its bound stops the run with
  // the time, step and degree of freedom; the samples emitted so far stay valid.
  static constexpr const char* dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const double max_translation =
      setup.watchdog_translation > 0.0 ? setup.watchdog_translation : setup.hull->particulars().length;
  const double max_angle = setup.watchdog_angle > 0.0 ? setup.watchdog_angle : 1.0;
  const char* likely =
      "likely a numerical instability (try a smaller dt, the rk4 integrator, or a finer mesh) or an "
      "undamped resonance; the results up to the previous step are written";
  auto watchdog = [&](int step, double t) {
    for (int k = 0; k < 12; ++k) {
      if (std::isfinite(y[k])) continue;
      throw DivergenceError(t, step,
                            fmt::format("simulation stopped at t = {:.6g} s (step {}, dt = {} s): the {} {} is no "
                                        "longer finite; {}",
                                        t, step, setup.dt, dof_names[k % 6], k < 6 ? "displacement" : "velocity",
                                        likely));
    }
    for (int k = 0; k < 6; ++k) {
      const double bound = k < 3 ? max_translation : max_angle;
      if (std::abs(y[k]) <= bound) continue;
      throw DivergenceError(t, step,
                            fmt::format("simulation stopped at t = {:.6g} s (step {}, dt = {} s): {} = {:.6g} {} is "
                                        "beyond the watchdog bound {:.6g} {}; {}",
                                        t, step, setup.dt, dof_names[k], y[k], k < 3 ? "m" : "rad", bound,
                                        k < 3 ? "m" : "rad", likely));
    }
  };
  // Levels 2–3: the wetted surface at a state; a step that fails inside the force model (the clip
  // of a hull out of the water throws) is diagnosed at the states it was heading for.
  auto wetted_watchdog = [&](const Vec6& displacement, int step, double t) {
    const std::string fault = wetted_surface_fault(p.deck_vertices, displacement, cog, setup.wave.get(), setup.speed, t);
    if (fault.empty()) return;
    throw WettedSurfaceError(t, step, fmt::format("simulation stopped at t = {:.6g} s (step {}, dt = {} s, level {}): {}; "
                                                  "the results up to the previous step are written",
                                                  t, step, setup.dt, static_cast<int>(setup.level), fault));
  };
  auto guarded = [&](int step, double t, const auto& work) {
    try {
      work();
    } catch (const SingularSystemError& e) {
      // Level 3 re-assembles the influence matrix of the re-panelised hull every step.
      if (e.step() > 0) throw;
      throw SingularSystemError(t, step, e.panel(), e.rcond(),
                                fmt::format("simulation stopped at t = {:.6g} s (step {}, dt = {} s): {}", t, step,
                                            setup.dt, e.what()));
    } catch (const DivergenceError&) {
      throw;
    } catch (const Error&) {
      if (p.deck_vertices.rows() == 0) throw;
      for (double ahead : {0.5, 1.0, 1.5, 2.0}) {
        const Vec6 predicted = y.head<6>() + ahead * setup.dt * y.tail<6>();
        wetted_watchdog(predicted, step, t);
      }
      throw;
    }
  };
  auto save = [&](int step, double t) {
    if (!control.on_checkpoint || !p.model->supports_checkpoint()) return;
    StateWriter out;
    out.section("motion.simulation");
    put_identity(out, setup, p);
    out.put(static_cast<std::int64_t>(step));
    out.put(t);
    const std::array<double, 2> probe = wave_probe(setup, cog, t);
    out.put(probe[0]);
    out.put(probe[1]);
    out.put(y);
    out.put(static_cast<std::int64_t>(result.emerged_samples));
    p.model->save_state(out);
    control.on_checkpoint(step, t, out.bytes());
  };
  int first_step = 0;
  if (control.resume != nullptr) {
    StateReader in(*control.resume, "checkpoint");
    in.section("motion.simulation");
    check_identity(in, setup, p);
    const std::int64_t step = in.get_int();
    if (step < 0 || step > p.info.steps) {
      throw CheckpointError(fmt::format("checkpoint: step {} is outside this run of {} steps", step, p.info.steps));
    }
    const double t = in.get_double();
    const std::array<double, 2> probe = wave_probe(setup, cog, t);
    in.expect("the incident elevation at G at the checkpoint's time (another wave, seed or heading)", probe[0]);
    in.expect("the incident elevation off G at the checkpoint's time (another wave, seed or heading)", probe[1]);
    y = in.get_matrix("the state", 12, 1);
    result.emerged_samples = static_cast<int>(in.get_int());
    p.model->restore_state(in);
    if (!in.at_end()) throw CheckpointError("checkpoint: unread data after the force model's state: another seakeep version");
    first_step = static_cast<int>(step);
    result.resumed_from_step = first_step;
  } else {
    guarded(0, 0.0, [&] {
      wetted_watchdog(y.head<6>(), 0, 0.0);
      system.accept(0.0, y);
    });
    emit(0.0);
  }
  for (int n = first_step; n < p.info.steps; ++n) {
    const double t = n * setup.dt;
    const double t1 = (n + 1) * setup.dt;
    guarded(n + 1, t1, [&] {
      integrator->step(system, t, setup.dt, y);
      watchdog(n + 1, t1);
      wetted_watchdog(y.head<6>(), n + 1, t1);
      system.accept(t1, y);
    });
    check_forces_finite(system.accepted_forces().total(), n + 1, t1);
    emit(t1);
    if (setup.progress) setup.progress("simulation", static_cast<double>(n + 1) / p.info.steps);
    if (control.stop_requested && control.stop_requested() && n + 1 < p.info.steps) {
      save(n + 1, t1);
      result.interrupted = true;
      break;
    }
    if (control.checkpoint_every > 0 && (n + 1) % control.checkpoint_every == 0 && n + 1 < p.info.steps) save(n + 1, t1);
  }
  if (p.level3 != nullptr) {
    result.level3_profile = p.level3->profile();
    result.wetted_meshes = p.level3->meshes();
  }
  return result;
}

}  // namespace seakeep::motion
