// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Level 3 (body nonlinear) time stepping of the source formulation, Singh & Sen (2007) §2(c),
/// eqs. (12), (14), (17)–(19), METHOD.md §4–6: the wetted surface S_B(t) changes from step to step
/// (the hull re-panelised below z = 0 at its instantaneous pose), so
///   - the Rankine system A σ = b of (19) is assembled and factorised for every step's mesh;
///   - the memory integral of (12) and (14) runs over the past surfaces S_B(τ_m) at their past
///     positions with their own source strengths σ^m: the transient-kernel coefficients between the
///     current collocation points and every past panel are recomputed at every step (N_M Σ_m N_m
///     evaluations), nothing depends on the lag alone any more (no ConvolutionHistory cache).
/// Forward speed U enters through the positions: a past source shed at τ lies at q*(τ) + U τ e_x in
/// the earth frame, a current point at p*(t) + U t e_x, so the horizontal offset is
/// p*_x − q*_x + U (t − τ) (the ship frame O*x*y*z* of METHOD.md §1 advances at U).
#include <array>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/green/transient_table.hpp>

namespace seakeep::bem {

/// Time discretisation and kernel of the level-3 solver.
struct BodyNonlinearOptions {
  double dt = 0.0;   ///< Δt [s]
  int steps = 0;     ///< largest number of steps after t = 0 (the run length)
  double g = default_gravity;  ///< gravitational acceleration [m/s²] of the transient kernel and the waterline weight
  /// Forward speed U [m/s] of the ship frame along +x (0: zero speed).
  double speed = 0.0;
  /// At speed: the waterline line integral of eq. (12) over every past waterline Γ(τ_m), with the
  /// weight U² N̄_x n_x L_s/(4π g) of ConvolutionHistory (Neumann–Kelvin: the stream U only).
  bool waterline_integral = true;
  /// Fast tabulated kernel owned by the caller; null: the accurate evaluator green::transient_green.
  const green::TransientKernelTable* kernel_table = nullptr;
  /// Near pairs (distance from the current point to the image of a past panel's centroid below
  /// near_ratio × that panel's radius): true: adaptive integration over the past panel (cells split
  /// across their longer side until smaller than near_resolution × their distance from the point's
  /// image, 2×2 Gauss each; the kernel's small-lag form −2gtZ/r0³ varies on the scale r0, far below
  /// the size of a wide, shallow waterline panel); false (default): the centroid rule for every pair,
  /// the level-1 history's rule. Level 3 must use level 1's rule to agree with it on a fixed mesh:
  /// when level 1 changes its default, change this one (tests/bem/level1_near_rule.hpp checks).
  bool near_adaptive = false;
  /// Adaptive rule: the largest cell size as a fraction of a lower bound of the cell's distance
  /// from the point's image (HistoryOptions::near_resolution); must be > 0 when near_adaptive.
  double near_resolution = 0.5;
  /// The adaptive rule takes a near pair only when the past panel's longest side exceeds
  /// near_adaptive_threshold × near_resolution × a lower bound of its image distance from the
  /// point (ConvolutionHistory's rule); other near pairs keep the centroid rule. 0: every near pair.
  double near_adaptive_threshold = 4.0;
  /// A pair is near when the distance from the current point to the image (in z = 0) of the past
  /// panel's centroid is below near_ratio × that panel's radius (largest centroid-to-corner distance).
  double near_ratio = 2.0;
  /// Largest memory the stored past surfaces may take [bytes] (about 18 doubles a panel and step).
  std::size_t memory_budget_bytes = std::size_t{4} << 30;
  /// Memory length T_mem [s] (an approximation, issue 6 "Cost"): the memory sums take only the past
  /// surfaces at lags (M − m) Δt ≤ T_mem; older ones are dropped. The cost of a step is then bounded
  /// by N_M Σ_{lag ≤ T_mem} N_m instead of growing with the run. +∞ (default): every past surface,
  /// the direct computation; any T_mem ≥ steps·Δt gives the same numbers bit for bit. Must be ≥ Δt.
  /// At forward speed the kernel at the shifted source falls off only like 1/lag (benchmarks/README.md,
  /// "Level-3 memory length"); at zero speed it does not decay near the free surface: measured
  /// errors of heave and pitch there, not a rule of thumb, decide a value.
  double memory_length = std::numeric_limits<double>::infinity();
  /// Far-history coarsening (an approximation, issue 6 "Cost"): past surfaces at lags beyond
  /// T_far = far_history_lag [s] enter the memory sums in blocks of far_history_stride consecutive
  /// steps from the oldest on, each block by its middle step weighted by the block's quadrature
  /// weight (the composite midpoint rule of h = stride·Δt over the old history, the trapezoidal rule
  /// of Δt before it); the steps left over next to T_far are summed step by step, and the junction
  /// of the two rules gets its Euler–Maclaurin correction (h² − Δt²)/24 · f' from the three steps
  /// before it (memory_terms). The cost of the old history falls by the stride. +∞ (default): off,
  /// the direct sums; any T_far ≥ steps·Δt gives the same numbers bit for bit, as does stride 1.
  /// Must be ≥ 3 Δt; the stride odd (the middle step exists), 1 … 99.
  double far_history_lag = std::numeric_limits<double>::infinity();
  int far_history_stride = 3;  ///< steps per block beyond T_far (odd, 1 … 99)
  /// Far history on the reference surface (an approximation, issue 6 "Cost"; the level-1
  /// linearisation applied to the old history only): past surfaces at lags beyond T_ref =
  /// reference_lag [s] enter the memory sums with their sources moved to the reference (mean wetted)
  /// surface of set_reference_surface() — each past panel's strength spread over the reference panels
  /// by the transpose of carry_to_points' fit (carry_weights: total and tangential first moment kept),
  /// each waterline segment's put on the nearest reference segment — and the sums evaluated at the
  /// reference collocation points with coefficients that depend on the lag alone, computed once per
  /// lag and kept (4 N̄ K̄ doubles a lag: Gf_t and its gradient), then carried to the current points by
  /// carry_to_points with the first-order correction ∇φ·(x − x̄) for the points' offset from the
  /// reference surface. Lags up to T_ref keep the exact past surfaces. The cost of the old history
  /// becomes one matrix–vector product per lag instead of N_M K_m kernels. On an unmoved hull (every
  /// wetted surface the reference one) it gives the direct sums to rounding. +∞ (default): off. Must be ≥ Δt.
  /// The far-history coarsening and T_mem apply to the reference terms as to the direct ones.
  double reference_lag = std::numeric_limits<double>::infinity();
  /// Use the mirror symmetry in y = 0 where the current and past surfaces have it (head or following
  /// seas, no sway, roll or yaw): a current point's mirror image sees every past source's image at the
  /// same horizontal distance and depth, so the memory sums of both come from one set of kernels (half
  /// the evaluations), the same to rounding. Surfaces that are not symmetric (geometry::mirror_map at
  /// 1e-10 of their extent) take the direct sums, and so does the exact kernel (kernel_table null),
  /// whose power series magnifies the ulp by which an image pair's distances differ.
  bool mirror_symmetry = true;
};

/// The past steps m of the memory sums at step M and the factor on each one's stored strength
/// (BodyNonlinearOptions: the memory length drops lags beyond T_mem, the far-history coarsening
/// takes one step a block beyond T_far with the block's weight; 1 for the direct sums). Ascending m.
std::vector<std::pair<int, double>> memory_terms(const BodyNonlinearOptions& options, int M);

/// Wall-clock seconds spent so far, by part of the step.
struct BodyNonlinearTimings {
  double rankine = 0.0;       ///< assembly and LU factorisation of the Rankine system
  double coefficients = 0.0;  ///< memory sums: transient kernels current × past panels (recomputed)
  double solve = 0.0;         ///< back substitutions and the P, D_x products
};

/// One step's wetted surface as a memory source: where its sources were and how strong.
struct PastSurface {
  /// Source points: the panel collocation centroids, then the waterline segment midpoints (z = 0),
  /// ship frame at τ_m [m] (K × 3).
  Points points;
  /// Strength of each point in the memory sums: −(1/4π) a_j w_m σ_j^m for panels, and
  /// w_m U² N̄_x n_x L_s/(4π g) σ^m_panel(s) for waterline segments (w_m = ½Δt at m = 0, else Δt).
  Eigen::VectorXd strength;
  /// Per panel: −(1/4π) w_m σ_j^m (the strength per unit area, for the near-pair integration).
  Eigen::VectorXd density;
  /// Per panel: the corners (a triangle with its last corner repeated) and the square of the
  /// near-pair distance (near_ratio × the largest distance from the centroid to a corner)².
  std::vector<std::array<Vec3, 4>> corners;
  Eigen::VectorXd near_distance2;  ///< per panel: (near_ratio × radius)² [m²]
  Eigen::VectorXd radius;  ///< the largest distance from the centroid to a corner
  Index panels = 0;  ///< the first `panels` points are panels, the rest waterline segments
  double time = 0.0; ///< τ_m [s]
  /// With the reference far history (BodyNonlinearOptions::reference_lag): the strengths lumped onto
  /// the reference surface's source points (empty when off).
  Eigen::VectorXd reference_strength;
  /// The mirror image in y = 0 of each source point (surface_mirror_map), empty when the surface
  /// has none; derived from the points, not saved in checkpoints.
  std::vector<Index> mirror;
};

/// Level-3 solver: call set_surface() with the step's wetted mesh, then step() with its body
/// condition, once per accepted step (t_M = M Δt, M = 0, 1, ...).
class BodyNonlinearSolver {
 public:
  /// Checks the options (ParameterError: Δt ≤ 0, steps < 1, g ≤ 0, U not finite, T_mem < Δt, a
  /// non-positive near_resolution with near_adaptive, ...); no surface yet: set_surface() comes first.
  explicit BodyNonlinearSolver(const BodyNonlinearOptions& options);

  /// The wetted mesh of the next step (ship frame at t_M, whole surface below z = 0, normals out of
  /// the body): assembles and factorises its Rankine system. The impulsive operators below then
  /// act on this mesh.
  void set_surface(const geometry::PanelMesh& wetted);

  /// The reference surface of the far history (BodyNonlinearOptions::reference_lag): the mean
  /// wetted mesh (ship frame, below z = 0). Required before the first step() when reference_lag is
  /// finite (ParameterError otherwise); ignored when it is not.
  void set_reference_surface(const geometry::PanelMesh& reference);

  /// Advances to t_M (M = steps_taken()) with the body condition v_n = ∂φ/∂n on the current panels
  /// (n out of the body): A σ^M = v_n − Σ_{m<M} Σ_j C_n σ^m_j (eq. 19, the memory sum over the past
  /// surfaces), φ^M = P σ^M + Σ_{m<M} Σ_j C_φ σ^m_j (eq. 17), ∂φ/∂x likewise at speed; then keeps
  /// σ^M with this step's panel geometry. StepPotential::impulsive = P A⁻¹ v_n, memory = the rest;
  /// StepPotential::gradient the whole ∇φ (its Rankine part by D_x, D_y, D_z, its memory part from
  /// the kernels' gradients), at any speed.
  StepPotential step(const Eigen::VectorXd& normal_velocity);

  /// P A⁻¹ v on the current mesh (columns: right-hand sides).
  [[nodiscard]] Eigen::MatrixXd impulsive_potential(const Eigen::MatrixXd& normal_velocity) const;
  /// (D_x, D_y, D_z) A⁻¹ v on the current mesh for one right-hand side: the whole ∇ of the impulsive
  /// response (fluid side), N × 3.
  [[nodiscard]] Points impulsive_gradient(const Eigen::VectorXd& normal_velocity) const;

  /// φ after the last step() at field points (ship frame at t_M, the frame of the surfaces: at level 4
  /// the mapped one), by eq. (12) at the point: the Rankine part of σ^M on the current mesh
  /// (rankine_potential_at), the memory sums over the past surfaces m < M with step()'s kernel, lags,
  /// weights and near-pair rule, and beyond T_ref (reference_lag) the reference far history's sums
  /// carried from the reference collocation points as step() carries them (`normals`: the side of the
  /// surface each point belongs to, for that fit). At the current collocation points this is step()'s φ.
  /// Sources make φ continuous across the panels, so a point on, inside or outside the wetted surface is
  /// fine. Costs Σ_m K_m kernels a point over the direct lags (one row of step()'s sums).
  [[nodiscard]] Eigen::VectorXd potential_at(const Points& points, const Points& normals) const;

  /// Collocation data of the current wetted mesh (that of the last set_surface()).
  [[nodiscard]] const BemPanels& panels() const noexcept { return panels_; }
  /// Steps taken so far, i.e. past surfaces stored (M of the next step()).
  [[nodiscard]] int steps_taken() const noexcept { return static_cast<int>(past_.size()); }
  /// The time step Δt [s] of the options.
  [[nodiscard]] double dt() const noexcept { return options_.dt; }
  /// The options the solver was built with.
  [[nodiscard]] const BodyNonlinearOptions& options() const noexcept { return options_; }
  /// The stored past surfaces, oldest first.
  [[nodiscard]] const std::vector<PastSurface>& history() const noexcept { return past_; }
  /// Transient-kernel evaluations so far (all recomputed: Σ_M N_M Σ_{m<M} K_m).
  [[nodiscard]] std::size_t kernel_evaluations() const noexcept { return evaluations_; }
  /// Wall-clock seconds spent so far, by part of the step.
  [[nodiscard]] const BodyNonlinearTimings& timings() const noexcept { return timings_; }
  /// The convolution part of φ at the current collocation points after the last step: the memory
  /// sum Σ_m Σ_j C_φ σ^m_j alone (φ = P σ^M + this), smooth along the hull.
  [[nodiscard]] const Eigen::VectorXd& convolution_potential() const noexcept { return convolution_; }
  /// Reciprocal condition estimate of the current Rankine matrix.
  [[nodiscard]] double rcond() const noexcept { return rankine_.rcond; }

  /// Checkpoint: everything the next steps read: the past surfaces (geometry and strengths), the
  /// current wetted mesh, the last convolution potential and the counters. The Rankine factorisation
  /// is not saved: restore_state() rebuilds it from the mesh by set_surface(), the same deterministic
  /// assembly, so the steps that follow are bit for bit those of the solver that saved it.
  void save_state(StateWriter& out) const;
  /// Restores save_state()'s state into a solver built with the same options (CheckpointError naming
  /// the option or shape that differs).
  void restore_state(StateReader& in);

 private:
  BodyNonlinearOptions options_;
  BemPanels panels_;
  RankineSystem rankine_;
  bool surface_set_ = false;
  std::vector<PastSurface> past_;
  /// The current surface's mirror map (collocation points and normals; empty: not symmetric).
  std::vector<Index> mirror_;
  /// The reference far history: the reference surface's panels and source points (as a PastSurface,
  /// strengths unused), and the coefficients per lag (index: lag in steps; empty until needed):
  /// 4 N̄ × K̄, rows Gf_t, ∂/∂x, ∂/∂y, ∂/∂z of Gf_t at the reference collocation points.
  BemPanels reference_;
  PastSurface reference_sources_;
  /// The reference points whose coefficient rows are kept: all, or with the mirror symmetry (the
  /// reference surface symmetric, the tabulated kernel) one of each pair, the image's sums then
  /// taken from the same rows against the image strengths (reference_mirror_, empty when not).
  std::vector<Index> reference_rows_;
  std::vector<Index> reference_mirror_;
  std::vector<Eigen::MatrixXd> reference_cache_;
  std::size_t reference_bytes_ = 0;  ///< held by reference_cache_ (not saved: rebuilt on use)
  /// Per lag: 1 once its coefficients' kernels are in evaluations_ (saved, so that a restored solver
  /// rebuilding them counts them once).
  std::vector<char> reference_counted_;
  /// The memory sums of the reference terms at the current points (adds to the three vectors).
  void add_reference_history(const std::vector<std::pair<int, double>>& terms, int M, Eigen::VectorXd& memory_n,
                             Eigen::VectorXd& memory_phi, Points& memory_gradient);
  /// The reference far history of the last step (reference_values_) at points on either side of the
  /// surface given by their normals: per point φ and its gradient (N × 4).
  [[nodiscard]] Eigen::MatrixXd reference_at(const Points& points, const Points& normals) const;
  /// The reference coefficients at `lag` steps (computed on first use).
  const Eigen::MatrixXd& reference_coefficients(int lag);
  Eigen::VectorXd convolution_;
  /// The reference far history's sums of the last step at the reference collocation points (N̄ × 7:
  /// Gf_t's sum, its gradient, the points), for potential_at(); empty when the step had none.
  Eigen::MatrixXd reference_values_;
  std::size_t bytes_ = 0;
  std::size_t evaluations_ = 0;
  BodyNonlinearTimings timings_;
};

/// The most source points one target's fit of carry_to_points takes when it adds points for their
/// spread (more only when more are asked for).
inline constexpr std::size_t max_carry_neighbours = 32;

/// Carries a field known at the collocation points of a previous step's mesh to other points of the
/// same body (METHOD.md §5: φ carried to body-fixed points between re-meshed steps), all in the body
/// frame: each target takes the weighted (1/d²) least-squares linear fit, in its tangent plane, through
/// at least the `neighbours` nearest source points on the same side of the surface (source normal ·
/// target normal > 0.3), more while they do not spread along both tangent directions (the smaller
/// principal second moment of their weighted offsets below `min_spread` × the larger; up to
/// max(neighbours, max_carry_neighbours) points; min_spread 0: exactly `neighbours`). A target within
/// 1e-9 of the surface's size of a source point takes that point's values exactly (so an unchanged
/// mesh carries its values unchanged). values: N_from × k. The spread rule keeps the fit's gradient
/// determined where the nearest points lie along one line — on a mesh whose panels lie closer along
/// the girth than the stations do, along one station — which matters when the stations re-space
/// between steps (measured on fig19 at level 3: docs/validation.md, "The carry's spread rule").
Eigen::MatrixXd carry_to_points(const Points& from_points, const Points& from_normals, const Eigen::MatrixXd& values,
                                const Points& to_points, const Points& to_normals, int neighbours = 6,
                                double min_spread = 0.1);

/// The weights of carry_to_points' fits: carry_to_points(values) = W · values for any values (W is
/// N_to × N_from, one row per target with its neighbours' weights, summing to 1). Its transpose
/// spreads quantities at the `to` points over the `from` points, keeping their total and their first
/// moment in each `to` point's tangent plane (the reference far history lumps past sources with it).
Eigen::SparseMatrix<double, Eigen::RowMajor> carry_weights(const Points& from_points, const Points& from_normals,
                                                           const Points& to_points, const Points& to_normals,
                                                           int neighbours = 6, double min_spread = 0.1);

}  // namespace seakeep::bem
