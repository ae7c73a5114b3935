// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The driver-facing simulation loop: a plain setup struct in, time samples out (Singh & Sen 2007
/// eqs. (1)–(2) integrated with the level-1/2 force models of seakeep::forces).
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/progress.hpp>
#include <seakeep/core/types.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/force_model.hpp>
#include <seakeep/geometry/hull_surface.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/integrator.hpp>
#include <seakeep/waves/incident_wave.hpp>

namespace seakeep::motion {

/// Everything a run needs; every field has a default except hull, dt and duration.
///
/// Frames (METHOD.md §1): the hull frame is the earth frame at rest (x forward from midship, z up
/// from the calm waterline). Displacements ξ = (surge, sway, heave, roll, pitch, yaw) are those of
/// the centre of gravity, earth axes, angles of R = Rz(ψ) Ry(θ) Rx(φ); heave positive up, pitch
/// positive bow down (right-handed about +y). Velocities are dξ/dt.
struct SimulationSetup {
  geometry::HullPtr hull;                      ///< required
  /// Mass [kg]; default: the displaced mass ρ∇ of the mean wetted mesh.
  std::optional<double> mass;
  /// Centre of gravity in the hull frame [m]; default (LCB, 0, 0): on the calm waterline, at the
  /// centre of buoyancy lengthwise (amidships for fore-aft symmetric hulls such as the Wigley).
  std::optional<Vec3> cog;
  /// Inertia tensor about G, body axes [kg m²]; overrides radii_of_gyration.
  std::optional<Mat3> inertia;
  /// Radii of gyration (k_xx, k_yy, k_zz) [m]; default (0.35 B, 0.25 L, 0.25 L) (forces::default_mass_properties).
  std::optional<Vec3> radii_of_gyration;
  /// Forward speed U [m/s] along +x: the hull frame advances with the ship (x = x* + U t in the
  /// earth frame of the wave); the displacements are about the advancing mean position.
  double speed = 0.0;
  /// At speed: the steady disturbance of the translation (forces::PotentialModelOptions).
  bool steady_disturbance = true;
  /// At speed: the Neumann–Kelvin m-terms (forces::PotentialModelOptions).
  bool m_terms = true;
  /// Incident wave; null: calm water (free decay from initial_displacement / initial_velocity).
  std::shared_ptr<const waves::IncidentWave> wave;
  forces::Level level = forces::Level::linear;  ///< computation level 1–4 (default 1, linear)
  double dt = 0.0;                             ///< time step Δt [s], > 0 and within the integrator's bound
  double duration = 0.0;                       ///< simulated time [s]
  /// Free degrees of freedom (surge, sway, heave, roll, pitch, yaw); default heave and pitch.
  std::array<bool, 6> free_dofs{false, false, true, false, true, false};
  IntegratorKind integrator = IntegratorKind::rk4;  ///< time integrator (default RK4)
  Vec6 initial_displacement = Vec6::Zero();    ///< ξ(0) (free DOFs only; frozen ones stay 0)
  Vec6 initial_velocity = Vec6::Zero();        ///< dξ/dt(0)
  /// Mesh of the mean wetted hull on which φ is solved (levels 1–2); at level 3 the panelisation of
  /// the instantaneous wetted hull, re-meshed every step.
  geometry::PanelisationOptions wetted_mesh{};
  /// Base mesh of the whole hull to the deck for level-2 Froude–Krylov and hydrostatics; each
  /// panel is split fk_subdivision × fk_subdivision times (level 1 uses the same split of the mean
  /// wetted mesh for its Froude–Krylov quadrature).
  geometry::PanelisationOptions fk_mesh{};
  int fk_subdivision = 4;                      ///< sub-panels per panel side (1..16), see fk_mesh
  double g = default_gravity;                  ///< gravitational acceleration [m/s²]; must equal the wave's
  double rho = default_sea_water_density;      ///< water density [kg/m³]; must equal the wave's
  /// Memory the run may take [bytes]: the cached convolution history, the influence matrices and the
  /// memory sum (levels 1–2; bem::ConvolutionHistory::bytes_solver()), or the level-3 history; a run
  /// over it is refused by check_setup() with a seakeep::ResourceError, before the assembly.
  std::size_t memory_budget_bytes = std::size_t{4} << 30;
  /// Levels 1–2: precision of the cached memory coefficients (single: half the memory, memory sums
  /// to ~1e-6 relative).
  bem::CoefficientStorage history_storage = bem::CoefficientStorage::double_precision;
  ProgressReporter progress;                   ///< optional
  /// Level 1 keeps the mean wetted hull even when the motions take the bow or stern out of the
  /// water (the relative motion beyond the keel: Ochi's slam criterion counts these events). By
  /// default the run goes on and reports the first such event through `notice`; true stops it
  /// with a ParameterError instead.
  bool stop_on_emergence = false;
  /// Optional: one-line notices of the run (e.g. the first bow emergence at level 1).
  std::function<void(std::string_view)> notice;
  /// Gauss points per side for the memory coefficients of near panel pairs (1: centroid rule).
  int near_quadrature = 1;
  /// Adaptive integration of the near pairs' memory coefficients at every level
  /// (bem::HistoryOptions::near_adaptive at levels 1–2, bem::BodyNonlinearOptions::near_adaptive at
  /// levels 3–4, with their default resolution and threshold); false (default): near_quadrature.
  bool near_adaptive = false;
  /// Levels 3–4: memory length T_mem [s] of the memory sums (bem::BodyNonlinearOptions::memory_length,
  /// an approximation; +∞, the default: the whole history).
  double memory_length = std::numeric_limits<double>::infinity();
  /// Levels 3–4: far-history coarsening of the memory sums (bem::BodyNonlinearOptions::far_history_lag,
  /// far_history_stride; an approximation; +∞, the default: off).
  double far_history_lag = std::numeric_limits<double>::infinity();
  int far_history_stride = 3;  ///< steps per block beyond far_history_lag (odd, 1 … 99)
  /// Levels 3–4: the far history beyond this lag on the mean wetted surface
  /// (bem::BodyNonlinearOptions::reference_lag) [s]; +∞: off.
  double reference_lag = std::numeric_limits<double>::infinity();
  /// Levels 3–4: least number of neighbours of the local linear fit that carries φ to the body-fixed
  /// points of the next step (forces::BodyNonlinearModelOptions::carry_neighbours; 3 … 32, default 6).
  int carry_neighbours = 6;
  /// Levels 3–4: φ at body points dry at an earlier step (forces::BodyNonlinearModelOptions::dry_points;
  /// default the paper's φ = 0).
  forces::DryPointRule dry_points = forces::DryPointRule::zero;
  /// Levels 3–4: the convective −V·∇φ of eq. (20) (forces::BodyNonlinearModelOptions::convective_term).
  bool convective_term = true;
  /// Levels 3–4: the quadratic pressure of eq. (15) (forces::BodyNonlinearModelOptions::quadratic_pressure).
  bool quadratic_pressure = false;
  /// Points fixed in the ship frame where φ and ∂φ/∂z are evaluated every accepted step
  /// (forces::PotentialModelOptions::field_points at levels 1–2, forces::BodyNonlinearModelOptions::
  /// field_points at levels 3–4; TimeSample::panel_potential->field_potential, field_vertical_velocity).
  Points field_points;
  /// Levels 3–4: per field point its hull side's normal (forces::BodyNonlinearModelOptions::field_normals).
  Points field_normals;
  /// Watchdog bounds: the run stops with a seakeep::DivergenceError (time, step, DOF, cause) when a
  /// translation of G exceeds `watchdog_translation` [m] (default: the hull length) or an angle
  /// exceeds `watchdog_angle` [rad] (default 1 rad ≈ 57°), or when the state or the forces stop
  /// being finite. Non-positive values: the default.
  double watchdog_translation = 0.0;
  double watchdog_angle = 0.0;  ///< bound on roll, pitch, yaw [rad], see above (≤ 0: 1 rad)
};

/// One output sample at t = M Δt.
struct TimeSample {
  double t = 0.0;                    ///< time t = M Δt [s]
  Vec6 displacement = Vec6::Zero();  ///< ξ
  Vec6 velocity = Vec6::Zero();      ///< dξ/dt
  forces::ForceBreakdown forces;     ///< generalised forces about G at (t, ξ, dξ/dt), excluding −A∞ ξ̈
  Vec6 acceleration = Vec6::Zero();  ///< d²ξ/dt² (the free DOFs' solution of (M + A∞) a = F)
  /// Disturbance potential on the BEM panels at this step, valid only inside the callback
  /// (null in SimulationResult::samples).
  const forces::PanelPotential* panel_potential = nullptr;
};

/// What the run derived from the setup, for reports and checks.
struct SimulationInfo {
  forces::MassProperties mass_properties;   ///< mass, G and inertia of the run (defaults filled in)
  Mat6 added_mass_infinite = Mat6::Zero();  ///< A∞ about G [kg, kg m, kg m²]
  Mat6 restoring = Mat6::Zero();            ///< linear C about G (F = −C ξ)
  double displaced_mass = 0.0;              ///< ρ∇ of the mean wetted mesh [kg]
  double omega_max = 0.0;                   ///< largest ω of C v = ω² (M + A∞) v over the free DOFs
  double dt_limit = 0.0;                    ///< the integrator's bound on Δt for that ω
  Index wetted_panels = 0;                  ///< panels of the mean wetted mesh (whole surface)
  Index fk_panels = 0;                      ///< fine panels (level 2; 0 at level 1)
  int steps = 0;                            ///< number of time steps, duration / Δt rounded
};

/// What simulate() returns: the derived setup, the time samples and, at levels 3–4, the cost and
/// the mesh of every accepted step.
struct SimulationResult {
  SimulationInfo info;  ///< what check_setup() derives from the setup
  /// Level 1: samples at which the bow or stern keel was out of the water (linear theory carried on).
  int emerged_samples = 0;
  std::vector<TimeSample> samples;  ///< t = 0, Δt, ..., steps Δt
  /// Levels 3–4: the cost of the run by part and the wetted mesh of every accepted step (empty otherwise).
  forces::BodyNonlinearProfile level3_profile;
  std::vector<forces::WettedMeshRecord> wetted_meshes;  ///< levels 3–4: one per accepted step (else empty)
  /// Stopped on RunControl::stop_requested before the end (samples up to the stop step).
  bool interrupted = false;
  /// The step a resumed run continued after (0 for a run from t = 0): samples start at the step after it.
  int resumed_from_step = 0;
};

/// Called once per sample as the run goes (write results as they come); may be empty.
using SampleCallback = std::function<void(const TimeSample&)>;

/// Checkpoint and restart, and a stop on request (e.g. Ctrl-C), for simulate(). Supported at all
/// four levels (forces::ForceModel::supports_checkpoint()); for a force model without it,
/// checkpoint_every > 0 or resume throws ParameterError naming its level, and a stop request ends
/// the run without a checkpoint.
struct RunControl {
  /// Save the state after every N-th step (0: never), N ≥ 1.
  int checkpoint_every = 0;
  /// Receives the state after step `step` at time t, once that step's sample has been emitted: an
  /// opaque archive (section "motion.simulation", then the force model's) that `resume` takes back.
  std::function<void(int step, double t, const std::string& state)> on_checkpoint;
  /// Polled after every step; true: a final checkpoint (when supported), then simulate() returns
  /// with SimulationResult::interrupted.
  std::function<bool()> stop_requested;
  /// A state from on_checkpoint of a run of the same setup; null: start at t = 0. The run
  /// continues after its step; the samples up to it are not emitted again, and the rest are bit
  /// for bit those of the uninterrupted run (integrators are one-step: no state of their own; an
  /// irregular sea's phases are drawn from its seed when it is built, so a rebuilt sea is the same
  /// sea, which the state checks through the incident elevation at the step's time).
  const std::string* resume = nullptr;
};

/// Checks the setup and derives what the run needs, without running it (throws ParameterError
/// naming the value: Δt ≤ 0 or beyond the integrator's stability bound, duration, a speed that is
/// not finite, a level-1 wave deeper than the keel at the bow or stern, ...).
SimulationInfo check_setup(const SimulationSetup& setup);

/// Runs the simulation; calls `on_sample` for t = 0 and after every step.
SimulationResult simulate(const SimulationSetup& setup, const SampleCallback& on_sample = {});

/// Runs the simulation with checkpoints, restart and stop requests (RunControl).
SimulationResult simulate(const SimulationSetup& setup, const SampleCallback& on_sample, const RunControl& control);

}  // namespace seakeep::motion
