// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Level 3, body nonlinear (Singh & Sen 2007 §2(c), Fig. 3; METHOD.md §4–6): the disturbance
/// potential is solved on the instantaneous wetted hull below z = 0, re-panelised from the hull
/// surface at every accepted step (bem::BodyNonlinearSolver: memory over the past surfaces at their
/// past positions, all transient coefficients recomputed); Froude–Krylov and hydrostatics as at
/// level 2, exactly over the instantaneous hull under the incident wave (forces/exact_wrench.hpp).
/// Level 4, body exact (Fig. 4, METHOD.md §6), is the same model with another surface provider:
/// the hull is meshed below the incident surface η_I(x, y, t) and mapped to z = 0 by z → z − η_I
/// (geometry::map_to_mean_surface); φ is solved on the mapped panels (memory over the past mapped
/// surfaces), the body condition and the pressures are taken on the original panels.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <seakeep/bem/body_nonlinear_solver.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/forces/force_model.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/transient_table.hpp>

namespace seakeep::forces {

/// Which transient kernel the level-3 memory sums use.
enum class KernelChoice {
  automatic,  ///< the table when N² · steps² / 2 evaluations exceed 5·10⁵ (the near pairs' adaptive
              ///< rule adds several times more; the exact evaluator is ≈ 5× slower)
  table,      ///< green::TransientKernelTable (≤ 3.2e-7 of the exact scale, ≈ 5× faster)
  exact,      ///< green::transient_green (the level-1 default below 5·10⁶ evaluations)
};

/// Whether a level-3 model with this choice sums its memory with the kernel table: `table`, or
/// `automatic` where N² · steps² / 2 exceeds 5·10⁵ (N: the mean wetted mesh's panels, steps: the run's).
[[nodiscard]] bool uses_kernel_table(KernelChoice kernel, Index mean_panels, int steps);

/// The φ of an earlier step at a body-fixed point that was dry then (above z = 0; level 4: above
/// η_I), in the backward difference of ∂φ/∂t at a panel that has (re-)entered the water.
enum class DryPointRule {
  /// φ = 0 there (Singh & Sen 2007, METHOD.md §5; the default). A panel whose centroid was dry at
  /// the step before gets ∂φ/∂t ≈ 1.5 φ/Δt from the difference.
  zero,
  /// The earlier step's φ continued to the point: its Rankine part evaluated there exactly (the
  /// 1/r − 1/r' sheet is defined and continuous above z = 0, odd about it) plus its convolution part
  /// extrapolated by the local linear fit from that step's nearest wet points (bem::carry_to_points).
  /// Consistent for a field smooth across the waterline. Measured on the Wigley fig06 case
  /// (docs/validation.md, level 4): it reduces the re-entering panels' ∂φ/∂t outliers but removes neither
  /// the rw2 spikes nor the breakdown, whose cause lies elsewhere; hence not the default.
  continued,
};

/// What the level-3 model needs beyond the level-1/2 options.
struct BodyNonlinearModelOptions {
  /// hull, mass, wave, Δt, steps, g, ρ, speed, steady_disturbance, waterline_integral, fk_mesh,
  /// fk_subdivision, rest_residual_tolerance, memory_extrapolation as at levels 1–2; wetted_mesh is
  /// the panelisation of the instantaneous wetted hull (counts per side at the largest station).
  /// `level` is ignored (3); the stream on the instantaneous normals U n_x splits as at level 1
  /// into steady_disturbance (U n'_x, n' the body-frame normal) and m_terms (U (n_x − n'_x), the
  /// rotated stream, exact rather than linearised);
  /// near_quadrature must be 1 (the centroid rule of the memory coefficients).
  PotentialModelOptions common;
  KernelChoice kernel = KernelChoice::automatic;  ///< transient kernel of the memory sums
  /// Near-pair integration of the memory coefficients (bem::BodyNonlinearOptions::near_adaptive;
  /// default off, the level-1 rule).
  bool near_adaptive = false;
  /// Adaptive rule: largest cell size as a fraction of a lower bound of its distance from the point's image
  /// (bem::BodyNonlinearOptions::near_resolution).
  double near_resolution = 0.5;
  /// Adaptive rule only for past panels wider than this × near_resolution × their image distance
  /// (bem::BodyNonlinearOptions::near_adaptive_threshold; 0: every near pair).
  double near_adaptive_threshold = 4.0;
  /// Memory length T_mem [s] of the memory sums (bem::BodyNonlinearOptions::memory_length; +∞: all).
  double memory_length = std::numeric_limits<double>::infinity();
  /// Far-history coarsening of the memory sums beyond T_far [s], blocks of `far_history_stride` steps
  /// (bem::BodyNonlinearOptions::far_history_lag and far_history_stride; +∞: off, the direct sums).
  double far_history_lag = std::numeric_limits<double>::infinity();
  int far_history_stride = 3;  ///< odd, 1 … 99
  /// Far history on the mean wetted surface beyond T_ref [s] (bem::BodyNonlinearOptions::reference_lag;
  /// +∞: off, every past surface where it was).
  double reference_lag = std::numeric_limits<double>::infinity();
  /// Mirror symmetry in y = 0 where the surfaces have it (bem::BodyNonlinearOptions::mirror_symmetry
  /// and the carried Rankine part, bem::rankine_potential_at): half the memory kernels and Rankine
  /// integrals, the same results to rounding. false: every pair evaluated.
  bool mirror_symmetry = true;
  /// true (default): the earlier steps' Rankine part of φ evaluated exactly at the body-fixed points,
  /// only the convolution part interpolated; false: all of φ interpolated (carry_to_points).
  bool exact_rankine_carry = true;
  /// Least number of neighbours of the local linear fit that carries φ to body-fixed points; the fit
  /// takes more where they do not spread along both tangent directions (bem::carry_to_points).
  int carry_neighbours = 6;
  /// φ of an earlier step at the points that were dry then (default: the paper's 0).
  DryPointRule dry_points = DryPointRule::zero;
  /// Level 4 (body exact): mesh below the incident surface η_I and solve on the mapped panels.
  bool body_exact = false;
  /// The convective term −V·∇φ of eq. (20) (ForceBreakdown::convective): ∂φ/∂t at a panel moving
  /// with the hull at V (ship frame) is Dφ/Dt − U ∂φ/∂x − V·∇φ. First order in the motion wherever
  /// ∇φ has a steady part (the steady disturbance U n'_x at speed moves with the hull, so its Dφ/Dt
  /// vanishes and −V·∇φ is its whole ∂φ/∂t at a point fixed in the ship frame); second order at zero
  /// speed. true (default, METHOD.md §5); false: the term left out (seakeep before 2026-12-22).
  bool convective_term = true;
  /// The disturbance's share of the quadratic pressure term of eq. (15), −ρ (∇φ_I·∇φ + ½|∇φ|²), φ
  /// the disturbance (steady, radiation, diffraction) and φ_I the incident wave at the panel
  /// centres (the incident wave's own ½|∇φ_I|² stays out, as at level 2's Froude–Krylov). At speed
  /// it holds the steady flow's ½|∇φ_s|² (the double-body suction) and the first-order products
  /// ∇φ_s·∇φ_I and ∇φ_s·∇φ_u. Taken at each accepted step into the memory force and extrapolated over
  /// the step with it. false (default): left out, the linearised Bernoulli pressure.
  bool quadratic_pressure = false;
  /// Level 4: the mapped solution's gradient carried to the original panels by the chain rule of the
  /// map z' = z − η_I(x, y): ∂/∂x = ∂/∂x' − η_x ∂/∂z', ∂/∂y likewise, in −U ∂φ/∂x, −V·∇φ and the
  /// quadratic pressure. At speed η_x U ∂φ_s/∂z' is first order in the wave. true (default, 2026-12-22);
  /// false: the mapped gradient taken as it is (seakeep before).
  bool mapped_gradient_correction = true;
  /// Level 4: the run stops (BodyExactBreakdown) when a mapped panel's normal makes more than this
  /// angle with its original panel's [deg] (180: inversion only). The mapping shears each panel by
  /// the change of η_I across it; the mapped panel turns by about atan(|∇η_I| · its height / its
  /// width) and inverts beyond 90°.
  double mapping_max_turn_deg = 60.0;
  /// Points fixed in the ship frame (K × 3, m) where φ is evaluated at every accepted step by eq. (12)
  /// at the point (bem::BodyNonlinearSolver::potential_at; level 4: at the point mapped by
  /// z → z − η_I), and at z = 0 where it lies above the free surface (level 4: the incident one), into
  /// PanelPotential::field_potential: e.g. the relative-motion probe's station,
  /// which a re-panelised mesh may leave far from any wetted panel. Empty (default): none.
  Points field_points;
  /// Per field point the unit normal of the hull side it belongs to (K × 3; e.g. the mean wetted panel's
  /// it was taken from), for the fit that carries the reference far history to it (reference_lag).
  Points field_normals;
};

/// Level 4 broke down: the mapped surface is not a usable boundary (METHOD.md §6; the paper's level
/// 4 broke down for the Wigley hull at λ/L 2, kA 0.08). Names the time, the step, the offending
/// panels (indices of that step's wetted mesh) and the cause; `seakeep run` treats it as a stopped
/// run (a DivergenceError: exit status 4).
class BodyExactBreakdown final : public DivergenceError {
 public:
  /// The breakdown at `time` [s], accepted step `step`, with the offending panels, a short cause
  /// and the full message `what`.
  BodyExactBreakdown(double time, int step, std::vector<Index> panels, std::string cause, const std::string& what)
      : DivergenceError(time, step, what), panels_(std::move(panels)), cause_(std::move(cause)) {}
  /// Panels of the wetted mesh at that step where the cause was found.
  [[nodiscard]] const std::vector<Index>& panels() const noexcept { return panels_; }
  /// A short name of the cause ("panel inversion", "mapping distortion", "hull emergence", ...).
  [[nodiscard]] const std::string& cause() const noexcept { return cause_; }

 private:
  std::vector<Index> panels_;
  std::string cause_;
};

/// One accepted step's wetted mesh, for bounds over a run.
struct WettedMeshRecord {
  double t = 0.0;                 ///< time of the accepted step [s]
  Index panels = 0;               ///< panels of the wetted mesh (whole surface)
  int triangles = 0;              ///< how many of them are triangles
  double max_aspect_ratio = 0.0;  ///< of the quadrilaterals (geometry::PanelisationInfo)
  double min_area = 0.0;          ///< [m²]
  double max_area = 0.0;          ///< [m²]
  double volume = 0.0;            ///< displaced volume below z = 0 (level 4: below η_I) [m³]
  /// Level 4: the largest angle between a mapped panel's normal and its original's [deg], the
  /// smallest ratio of mapped to original area, and the range of η_I over the wetted hull [m]
  /// (zero at level 3).
  double mapping_max_turn_deg = 0.0;
  double mapping_min_area_ratio = 1.0;  ///< level 4: smallest mapped / original panel area (see above)
  double elevation_min = 0.0;     ///< level 4: lowest η_I over the wetted mesh's vertices [m]
  double elevation_max = 0.0;     ///< level 4: highest η_I over the wetted mesh's vertices [m]
  /// Fraction of the hull's length parameter u where the keel line was wet but left unmeshed
  /// (a short end piece beside the longest wet one; geometry::PanelisationInfo).
  double dropped_keel_fraction = 0.0;
};

/// Wall-clock seconds by part, summed over the run, and counts.
struct BodyNonlinearProfile {
  double meshing = 0.0;       ///< re-panelisation below z = 0 (geometry::panelise_below)
  double rankine = 0.0;       ///< Rankine assembly + LU per step
  double coefficients = 0.0;  ///< memory sums: transient kernels current × all past panels
  double solve = 0.0;         ///< σ, φ, ∂φ/∂x and the six φ∞ of A∞
  double carry = 0.0;         ///< φ carried to body-fixed points, the rate of φ, the memory force
  double forces = 0.0;        ///< evaluate(): Froude–Krylov, hydrostatics, impulsive pressures
  int accepts = 0;                      ///< accepted steps
  int evaluations = 0;                  ///< evaluate() calls
  std::size_t kernel_evaluations = 0;   ///< transient-kernel evaluations of the memory sums
  /// Collocation points that were dry at an earlier step whose φ was carried (φ taken as 0 there;
  /// continued under DryPointRule::continued).
  int dry_carried = 0;
};

/// Level 3. Body condition on the instantaneous panels (n out of the body, eq. 6):
///   v_n = (v_G + Ω × (x − G))·n + U n_x − u_I(x + U t e_x, t)·n,
/// the rotated normals carrying the level-1 m-terms exactly (U n_x = U n'_x + U (n_x − n'_x),
/// steady disturbance and m-terms, each switchable as at level 1). The hydrodynamic force is
/// ρ ∬ ∂φ/∂t n dS over the mesh of the last accepted step, moments about the displaced G, with
/// (eq. 20) ∂φ/∂t = Dφ/Dt − U ∂φ/∂x − V·∇φ at a panel moving with the hull, and Dφ/Dt split so that the
/// acceleration stays on the left (METHOD.md §5, Decision): with φ = φ_mem + Q v_n, Q = P A⁻¹ of
/// the current mesh,
///   Dφ/Dt = [BDF of φ at body-fixed points − Q · BDF of v_n at the same points]   (memory)
///         + Q (n_k a_k)                                   (−A∞ a, A∞ refreshed every step)
///         + Q (the other terms of Dv_n/Dt, exact at stage times):
///             −[∂u_I/∂t + ((U e_x + V)·∇) u_I]·n − u_I·(Ω × n)        (diffraction_impulsive)
///             (Ω × n)·V + n·(Ω × (Ω × r)) + U (Ω × n)_x [m-terms]      (forward_speed)
/// BDF the second-order backward difference over the last three accepted steps; the values of the
/// earlier steps at the current body-fixed points are: φ = its Rankine part P σ^m evaluated exactly
/// there from the earlier mesh and its σ^m (bem::rankine_potential_at; this part carries the steady
/// flow U n_x at speed, large and varying fast near the ends) plus its convolution part carried by a
/// local linear fit (bem::carry_to_points), φ = 0 at points that were above z = 0 then (the paper's
/// rule; options.dry_points = continued keeps the carried value there); v_n evaluated exactly there.
/// On an unchanged mesh the bracket is level 1's ∂φ_mem/∂t to rounding.
/// Level 4 (options.body_exact): the mesh is the hull below η_I; φ, σ and the Rankine system live on its
/// map to z = 0 (panel for panel), v_n, the modes, A∞ and the pressures on the original panels; an
/// earlier step's φ is evaluated at the body-fixed points mapped by that step's own η_I (dry above η_I).
/// The gradient of the speed and convective terms is the mapped solution's carried back by the map's
/// chain rule (options.mapped_gradient_correction).
/// The convective −V·∇φ of eq. (20) (options.convective_term, on by default) at stage times:
/// its memory part −ρ ∬ (V·∇φ_mem) n dS at each accept (∇φ_mem the step's ∇φ less the impulsive
/// (D_x, D_y, D_z) A⁻¹ v_n, V = v_G + Ω × (x − G) of the accepted state) goes into the memory force
/// and is extrapolated over the step with it (as the memory part of −U ∂φ/∂x is); its impulsive part
/// −ρ ∬ (V·(D_x, D_y, D_z) A⁻¹ v_n) n dS is exact at the stage (ForceBreakdown::convective).
/// The quadratic term of eq. (15) is optional (options.quadratic_pressure, off by default); the
/// waterline line integral sees the stream U only.
/// The forward_speed entry of ForceBreakdown holds, at level 3, also the rotation-of-normal terms
/// above (non-zero at zero speed when Ω ≠ 0).
class BodyNonlinearForceModel final : public ForceModel {
 public:
  /// Builds the mean wetted mesh (A∞ and restoring until the first accept), the fine to-deck mesh
  /// and the solver. Throws ParameterError for an invalid option (no hull, near_quadrature ≠ 1,
  /// carry_neighbours outside 3..32, mapping_max_turn_deg outside (0, 180], a wave built with
  /// another g or ρ, a mass that does not float at ξ = 0, ...).
  explicit BodyNonlinearForceModel(const BodyNonlinearModelOptions& options);
  ~BodyNonlinearForceModel() override;

  /// Level::body_exact with options.body_exact, else Level::body_nonlinear.
  [[nodiscard]] Level level() const noexcept override {
    return options_.body_exact ? Level::body_exact : Level::body_nonlinear;
  }
  /// A∞ of the last accepted step's mesh about its G (of the mean mesh before the first accept).
  [[nodiscard]] const Mat6& impulsive_added_mass() const noexcept override { return added_mass_; }
  [[nodiscard]] const Mat6& restoring() const noexcept override { return restoring_; }
  /// The options' Δt [s].
  [[nodiscard]] double dt() const noexcept override { return dt_; }
  [[nodiscard]] ForceBreakdown evaluate(const BodyState& state) const override;
  void accept(const BodyState& state) override;
  void set_accepted_acceleration(const Vec6& acceleration) override;
  [[nodiscard]] const PanelPotential* panel_potential() const noexcept override { return &panel_; }
  [[nodiscard]] bool supports_checkpoint() const noexcept override { return true; }
  /// Checkpoint: the memory forces and mesh records of the accepted steps, the last accepted step's
  /// meshes (wetted and solved), modes, φ∞ and A∞, the last two accepted steps' poses, states, φ,
  /// meshes, σ and convolution parts (which the backward difference of ∂φ/∂t carries to the next
  /// step's body-fixed points), the panel values, and the solver's past surfaces. The Rankine
  /// factorisation is rebuilt from the saved mesh; the constructor rebuilds the rest.
  void save_state(StateWriter& out) const override;
  /// Restores save_state()'s state into a model built from the same options (ForceModel::restore_state).
  void restore_state(StateReader& in) override;

  /// Hydrostatics of the mean wetted mesh.
  [[nodiscard]] const geometry::Hydrostatics& mean_hydrostatics() const noexcept { return hydrostatics_; }
  /// The mean wetted mesh (the hull at rest below z = 0, the options' panelisation).
  [[nodiscard]] const geometry::PanelMesh& mean_wetted_mesh() const noexcept { return mean_; }
  /// The wetted mesh of the last accepted step (ship frame): the hull below z = 0 at level 3, below
  /// η_I at level 4 (the original panels, on which v_n and the pressures are taken).
  [[nodiscard]] const geometry::PanelMesh& wetted_mesh() const noexcept { return body_.mesh; }
  /// The mesh φ is solved on: the wetted mesh at level 3, its map to z = 0 at level 4.
  [[nodiscard]] const geometry::PanelMesh& solved_mesh() const noexcept { return solver_.panels().mesh; }
  /// Number of fine panels of the to-deck mesh of the exact Froude–Krylov and hydrostatics.
  [[nodiscard]] Index fine_panels() const noexcept { return fine_.panel_count(); }
  /// The generalised force at rest in calm water (exact hydrostatics + weight) that is subtracted
  /// so that ξ = 0 is the equilibrium [N, N m].
  [[nodiscard]] const Vec6& rest_residual() const noexcept { return rest_residual_; }
  /// One record per accepted step.
  [[nodiscard]] const std::vector<WettedMeshRecord>& meshes() const noexcept { return meshes_; }
  /// Wall-clock seconds by part and counts so far (the solver's timings and kernel evaluations included).
  [[nodiscard]] BodyNonlinearProfile profile() const;
  /// The level-3 solver: its past surfaces, current mesh, kernel evaluations and timings.
  [[nodiscard]] const bem::BodyNonlinearSolver& solver() const noexcept { return solver_; }

 private:
  /// The level-1 extrapolation of the memory force to a stage time (PotentialForceModel).
  [[nodiscard]] Vec6 memory_force(double t) const;
  /// v_n at points x (ship frame) with normals n for a state, moments about g_now.
  [[nodiscard]] Eigen::VectorXd normal_velocity(const Points& x, const Points& n, const BodyState& state,
                                                const Vec3& g_now) const;
  /// The velocity v_G + Ω × (x − g_now) of the body at points x (ship frame), N × 3.
  [[nodiscard]] static Points point_velocities(const Points& x, const BodyState& state, const Vec3& g_now);
  /// Level 4 with the chain rule on: the mapped solution's gradient g' (N × 3) as the gradient at the
  /// original panels, (g'_x − η_x g'_z, g'_y − η_y g'_z, g'_z); otherwise g unchanged.
  [[nodiscard]] Points physical_gradient(Points g) const;
  /// The non-acceleration terms of Dv_n/Dt at the current panels: incident (column 0) and the
  /// rotation of the normals (column 1), for a state.
  [[nodiscard]] Eigen::MatrixXd known_rates(const BodyState& state) const;
  /// The surface φ's mesh is cut and mapped by at time t, ship frame: η_I(x + U t, y, t) at level 4
  /// with a wave, z = 0 otherwise.
  [[nodiscard]] geometry::SurfaceElevation mapping_surface(double t) const;
  /// Level 4: the mapped panels against the original ones (turn of the normal, area ratio) into
  /// `record`; throws BodyExactBreakdown where a panel turns beyond the options' bound or collapses.
  void check_mapping(const geometry::PanelMesh& wet, const geometry::PanelMesh& mapped,
                     const geometry::SurfaceElevation& eta, const BodyState& state, int step,
                     WettedMeshRecord* record) const;

  struct Accepted {
    Pose pose;
    BodyState state;
    Vec3 g_now;
    Points body_points;   ///< collocation points, body frame
    Points body_normals;  ///< normals, body frame
    Eigen::VectorXd phi;  ///< φ on those points
    geometry::PanelMesh mesh;     ///< the step's solved mesh (ship frame at its time; mapped at level 4)
    Eigen::VectorXd sigma;        ///< its source strengths
    Eigen::VectorXd convolution;  ///< the convolution (Gf_t memory-sum) part of φ at its points
  };

  BodyNonlinearModelOptions options_;
  double dt_;
  double speed_;
  std::unique_ptr<green::TransientKernelTable> table_;
  bem::BodyNonlinearSolver solver_;
  /// The original panels of the last accepted step (level 3: the solver's; level 4: below η_I).
  bem::BemPanels body_;
  geometry::PanelMesh mean_;
  geometry::Hydrostatics hydrostatics_;
  geometry::PanelMesh fine_;
  Vec6 rest_residual_ = Vec6::Zero();
  Mat6 added_mass_ = Mat6::Zero();
  Mat6 restoring_ = Mat6::Zero();
  Vec3 g_now_ = Vec3::Zero();
  Eigen::MatrixXd modes_;    ///< N × 6 about g_now_
  Eigen::MatrixXd weights_;  ///< N × 6 modes · area
  Eigen::MatrixXd phi_inf_;  ///< N × 6
  std::vector<Accepted> previous_;  ///< the last two accepted steps (oldest first)
  std::vector<Vec6> memory_force_;
  std::vector<WettedMeshRecord> meshes_;
  PanelPotential panel_;
  Eigen::VectorXd dphi_dt_known_;
  /// Level 4: (∂η_I/∂x, ∂η_I/∂y) at the last accepted step's original panels (N × 2); empty at level 3.
  Eigen::MatrixXd eta_slope_;
  BodyNonlinearProfile profile_;
  mutable double evaluate_seconds_ = 0.0;
  mutable int evaluate_calls_ = 0;
};

}  // namespace seakeep::forces
