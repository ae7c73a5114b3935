// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The cached convolution history of the transient (memory) part of the Green function, Singh &
/// Sen (2007) eqs. (12), (14), (17)–(18): for a fixed mesh at zero speed the memory influence
/// coefficients depend only on the lag L = M − m, so each lag's matrices are computed once and
/// kept ("store, then re-compute" in the paper).
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/green/transient_table.hpp>

namespace seakeep {
class StateWriter;
class StateReader;
}  // namespace seakeep

namespace seakeep::bem {

/// Storage precision of the cached memory coefficients.
enum class CoefficientStorage {
  double_precision,  ///< 8 bytes a coefficient (default)
  single_precision,  ///< 4 bytes: half the memory, twice the arithmetic rate of the memory sum;
                     ///< the memory sums then carry a relative error ≲ 1e-6 (measured in
                     ///< tests/bem/test_blocked_memory.cpp; benchmarks/README.md)
};

/// The three coefficient matrices a lag carries.
enum class MemoryKind { normal, potential, gradient_x };

/// Time discretisation and the memory budget of the history.
struct HistoryOptions {
  double dt = 0.0;        ///< time step Δt [s]
  int steps = 0;          ///< number of lags kept (the run length in steps)
  double g = default_gravity;  ///< gravitational acceleration [m/s²] of the transient kernel and the waterline weight
  /// Largest memory the cached coefficients may take [bytes]; a run that would need more is
  /// refused before any work starts, with the numbers.
  std::size_t memory_budget_bytes = std::size_t{4} << 30;
  /// Fast tabulated kernel (error ≤ 3.2e-7 of the exact evaluator's scale, 5× faster), owned by
  /// the caller; null: the exact evaluator.
  const green::TransientKernelTable* kernel_table = nullptr;
  /// The interior lid against the irregular frequencies (TransientSolver adds it; off by default).
  LidOptions lid;
  /// Gauss points per panel side for the memory coefficients of near pairs (r0 = distance from
  /// the field point to the image of the source centroid below near_ratio × the source panel's
  /// radius); 1: one-point (centroid) quadrature for every pair (the default; measured on the
  /// hemisphere: 3 changes K33(0) by 4 % on 64 panels and makes the interior mode grow faster).
  int near_quadrature = 1;
  /// A pair is near when the distance from the field point to the image (in z = 0) of the source
  /// centroid is below near_ratio × the source panel's radius (largest centroid-to-corner distance).
  double near_ratio = 2.0;
  /// Adaptive panel integration of near pairs (off by default, see below): the source panel of a near pair
  /// is split, across its longer side, until every cell is at most near_resolution × a lower bound
  /// of its distance from the field point's image in z = 0, each cell then carrying a 2×2 Gauss
  /// rule. The kernel's small-t form −2gtZ/r0³ (a vertical dipole at the image) varies on the scale
  /// r0, which for a wide, shallow waterline panel is far below the panel's size: one centroid point
  /// overestimated the lag-1 self coefficient of the S175's stern-counter panel (11 m long, 0.4 m
  /// deep, n_z −0.83; 160 panels, Δt 0.3 s) 16× (11.0 against 0.672, converged to 1e-4 at
  /// resolution 0.5), which gave the step matrix −Δt A⁻¹ C¹ of the zero-speed recursion an
  /// eigenvalue −10.75: the ×10-per-step divergence (0.636 with this rule). Measured: converged at
  /// lags 1–5 at resolution 0.5 (1e-3 of the largest value against 0.1); at later lags the waterline
  /// wave needs finer cells (resolution 0.1 for 1 % at lag 20), which does not change the stability.
  /// The S175 still carries a slower spurious mode on that panel (docs/validation.md, "The S175 at
  /// zero speed"), so the rule alone does not make that case usable. Cost: 4–15 % more kernel
  /// evaluations (Wigley 480, S175 700 panels), 1.9× on the S175's 160 panels. Off by default
  /// (false: near_quadrature for every near pair, bit for bit as before); a run switches it on at
  /// every level with motion::SimulationSetup::near_adaptive, a case file with hull.near_pairs =
  /// "adaptive"; tests/bem/test_near_pair_quadrature.cpp tests the rule.
  bool near_adaptive = false;
  /// Adaptive rule: the largest cell size as a fraction of a lower bound of the cell's distance
  /// from the field point's image (see near_adaptive); must be > 0 when near_adaptive.
  double near_resolution = 0.5;
  /// The adaptive rule takes a near pair only when the source panel's longest side exceeds
  /// near_adaptive_threshold × near_resolution × a lower bound of its image distance from the field
  /// point (the panel is many acceptance cells wide); the other near pairs keep the near_quadrature
  /// rule (the centroid by default, bit for bit as before). 0: every near pair. With 0 the hemisphere's
  /// impulse-response A33 at ka 0.8 (64 panels, 8 periods, which carries the growing interior mode)
  /// moves 0.474 against 0.478 and the forced path 0.4874 against 0.4879 (tests/bem/test_forced_motion.cpp
  /// asserts the two within 2.5 %: 2.8 % then); with 4 the forced path is 0.4876.
  double near_adaptive_threshold = 4.0;
  /// Forward speed U [m/s] of the mesh along +x in the earth-fixed frame (x = x* + U t, METHOD.md
  /// §1); 0 (default): the zero-speed solver, bit for bit. See ConvolutionHistory for the shift.
  double speed = 0.0;
  /// Include the waterline line integral of eq. (12) (only matters when speed ≠ 0; it needs
  /// PanelMesh::waterline, and is skipped for a mesh without waterline segments).
  bool waterline_integral = true;
  /// Precision of the cached coefficients (double by default; see CoefficientStorage).
  CoefficientStorage storage = CoefficientStorage::double_precision;
  /// true (default): keep every lag once computed ("store"); false: keep only the lag computed
  /// last and recompute any other on use ("re-compute": the memory of one lag, each use costs
  /// sources² kernel evaluations).
  bool cache = true;
  /// Steps per block of the memory sum (MemoryConvolution, TransientSolver): every lag's
  /// coefficients are read once per block and multiplied against block_size steps' source
  /// strengths at once (a matrix–matrix product), the lags shorter than the block per step.
  /// 1: the plain sum, one matrix–vector product per lag per step (memory-bandwidth bound).
  int block_size = 32;
};

/// Whether building a TransientKernelTable (≈ 0.5 s) pays off for n panels × steps lags: true
/// beyond 5·10⁶ kernel evaluations (≈ 2 s with the exact evaluator).
bool kernel_table_pays_off(Index panels, int steps);

/// Per-lag memory coefficients, with one-point (collocation-centroid) quadrature over each panel
/// (or near_quadrature² points for near pairs):
///   C^L_n(i, j) = −(1/4π) a_j ∂Gf_t/∂n_i (p_i, c_j, LΔt),  C^L_φ(i, j) = −(1/4π) a_j Gf_t(p_i, c_j, LΔt),
/// so that the memory parts of ∂φ/∂n and φ at step M are Σ_m w_m Δt C^{M−m} σ^m. Sources j are the
/// body panels then the lid panels (BemPanels::source_count()); C_n has the N body rows, C_φ a row
/// for every source panel (body, then lid).
///
/// Forward speed (HistoryOptions::speed = U). The mesh is given in O*x*y*z* and translates with
/// x = x* + U t. A field point p at time t = MΔt lies at p* + U t e_x and a source q at time
/// τ = mΔt at q* + U τ e_x, so the kernel is taken at the horizontal offset
///   (x_p − x_q, y_p − y_q) = (p*_x − q*_x + U (t − τ), p*_y − q*_y),  t − τ = LΔt:
/// a function of the lag only, hence still cached per lag. The waterline line integral of (12),
///   φ ∋ −(1/4π) ∫0^t dτ [−(1/g) ∮_Γ σ Gf_t U_N U_n dL],
/// adds, for each waterline segment s (length L_s, midpoint c_s on z = 0, unit in-plane normal N̄_s
/// and the normal n of the panel j_s it bounds, both out of the body: U_N U_n is the same product
/// with the paper's normals, which point the other way, into the body),
///   C^L(i, j_s) += (1/(4π g)) U² N̄_x n_x L_s · {Gf_t, ∂Gf_t/∂n_i}(p_i, c_s, LΔt)
/// (derivation in convolution_history.cpp). With U ≠ 0 the history also keeps
///   C^L_x(i, j) = −(1/4π) a_j ∂Gf_t/∂x_p (plus the line term), the memory part of ∂φ/∂x on the
/// body, for the pressure term −ρ(−U ∂φ/∂x) of a moving panel.
class ConvolutionHistory {
 public:
  /// A history of `panels` (kept by reference: they must outlive it); no lag is computed yet. Throws
  /// ParameterError for an invalid option (Δt ≤ 0, steps < 1, g ≤ 0, U not finite, ...) and
  /// ResourceError when bytes_required() + bytes_solver() exceed the memory budget.
  ConvolutionHistory(const BemPanels& panels, const HistoryOptions& options);

  /// C_n for lag L (1 ≤ L ≤ steps), computed on first use (N × sources). With single-precision
  /// storage, or without the cache, the reference is to a working copy, valid until the next call
  /// of the same accessor.
  const Eigen::MatrixXd& normal(int lag);
  /// C_φ for lag L, computed on first use (sources × sources); validity as for normal().
  const Eigen::MatrixXd& potential(int lag);
  /// C_x for lag L (N × sources), only with forward speed (throws seakeep::Error at U = 0).
  const Eigen::MatrixXd& gradient_x(int lag);
  /// The stored matrix of one kind and lag, double-precision storage only (no copy). Without the
  /// cache it is valid until another lag is asked for.
  const Eigen::MatrixXd& coefficients(MemoryKind kind, int lag);
  /// The stored matrix of one kind and lag, single-precision storage only (no copy).
  const Eigen::MatrixXf& coefficients_single(MemoryKind kind, int lag);
  /// Whether forward speed makes the history keep C_x.
  [[nodiscard]] bool moving() const noexcept { return options_.speed != 0.0; }
  /// Rows of a kind's matrices (N, or sources for the potential); the columns are sources.
  [[nodiscard]] Index rows(MemoryKind kind) const noexcept {
    return kind == MemoryKind::potential ? panels_.source_count() : panels_.size();
  }
  /// Number of source panels, body then lid (BemPanels::source_count()): the columns of every matrix.
  [[nodiscard]] Index sources() const noexcept { return panels_.source_count(); }
  /// Number of waterline segments the line integral uses (0 at zero speed or without a waterline).
  [[nodiscard]] Index waterline_segments() const noexcept { return static_cast<Index>(line_panel_.size()); }
  /// Bytes the coefficients take when every lag the run needs is held (all of them with the cache,
  /// one without), in the chosen precision.
  [[nodiscard]] std::size_t bytes_required() const noexcept { return bytes_required_; }
  /// Bytes the rest of a run of this history holds (influence matrices and their LU factors, the
  /// weighted source strengths, the memory sum's partial sums), for one right-hand side. The
  /// constructor refuses (seakeep::ResourceError, with the numbers and what would fit) a history
  /// whose bytes_required() + bytes_solver() exceed HistoryOptions::memory_budget_bytes.
  [[nodiscard]] std::size_t bytes_solver() const noexcept { return bytes_solver_; }
  /// The options in use (kernel_table as last set by use_kernel_table()).
  [[nodiscard]] const HistoryOptions& options() const noexcept { return options_; }
  /// Switches to the tabulated kernel (owned by the caller) before any coefficient is computed;
  /// ParameterError once a lag has been computed (the history must not mix kernels).
  void use_kernel_table(const green::TransientKernelTable* table);
  /// Memory coefficients of φ at K field points (K × sources, ship frame, below z = 0) for lag L:
  /// the row C_φ^L would have if the point were a collocation point (the same kernel, near-pair
  /// rule and waterline line term), so that Σ_m w_m Δt C_f^{M−m} σ^m is the memory part of φ at
  /// the points (TransientSolver::set_field_points). Not kept: the caller caches what it needs.
  [[nodiscard]] Eigen::MatrixXd field_potential(const Points& points, int lag);
  /// Computes lags 1 … last_lag now rather than on first use (e.g. before a timed run); with the
  /// cache off it only computes last_lag.
  void prefill(int last_lag);
  /// Number of transient-kernel evaluations done so far (for benchmarks and tests of the cache).
  [[nodiscard]] std::size_t kernel_evaluations() const noexcept { return evaluations_; }

 private:
  void compute(int lag);
  /// Whether the adaptive rule takes the near pair (source j, point p at the horizontal shift).
  [[nodiscard]] bool needs_adaptive(Index j, const Vec3& p, double shift) const;
  /// Storage slot of a lag: the lag itself with the cache, else the single slot 0.
  [[nodiscard]] std::size_t slot(int lag) const noexcept { return options_.cache ? static_cast<std::size_t>(lag) : 0; }
  const Eigen::MatrixXd& widened(MemoryKind kind, int lag);
  const BemPanels& panels_;
  HistoryOptions options_;
  std::size_t bytes_required_ = 0;
  std::size_t bytes_solver_ = 0;
  std::size_t evaluations_ = 0;
  /// Coefficients by kind (normal, potential, gradient_x) and slot, in the storage precision.
  std::array<std::vector<Eigen::MatrixXd>, 3> double_;
  std::array<std::vector<Eigen::MatrixXf>, 3> single_;
  /// Double working copies: the target of compute() for single storage, and what the double
  /// accessors return then.
  std::array<Eigen::MatrixXd, 3> work_;
  std::array<Eigen::MatrixXd, 3> widened_;
  std::array<int, 3> widened_lag_{{0, 0, 0}};
  int held_lag_ = 0;  ///< without the cache: the lag in slot 0 (0: none)
  /// Waterline segments of the line integral: midpoint, panel, weight U² N̄_x n_x L_s / (4π g).
  std::vector<Vec3> line_point_;
  std::vector<Index> line_panel_;
  std::vector<double> line_weight_;
  std::vector<char> ready_;
  /// Quadrature points and weights (area included) of each source panel, for near pairs.
  std::vector<std::vector<Eigen::Vector4d>> source_points_;
  std::vector<double> source_radius_;
  /// Corners of each source panel (a triangle with its last corner repeated), for the adaptive rule.
  std::vector<std::array<Vec3, 4>> source_corners_;
};

/// The memory sums of a run, S_X^M = Σ_{m<M} w_m C_X^{M−m} σ^m for X = n, φ (and x at speed),
/// for one or several right-hand sides (columns: e.g. six radiation modes), computed as blocked
/// matrix–matrix work: with the block size B of HistoryOptions, at a step M0 that is a multiple of
/// B the contributions of every lag L to the steps M0 … M0+B−1 whose sources are already known
/// (m < M0) are formed as C^L [σ̃_{M0+b−L}]_b, one N × sources coefficient matrix against up to
/// B·columns known strengths (σ̃ = w σ, kept contiguous, so the block is a slice), and kept as partial
/// sums; the remaining lags L ≤ b of step M0+b, whose sources are in the current block, are added
/// per step as matrix–vector products. Same sums as the plain loop to rounding (≤ 1e-12 relative,
/// tests/bem/test_blocked_memory.cpp); a lag L ≥ B is read once per B steps instead of B times (the
/// B − 1 shorter lags as in the plain sum). The history's storage precision is used as stored (single: float products, double sums).
struct MemorySums {
  Eigen::MatrixXd normal;      ///< N × columns: the memory part of ∂φ/∂n on the body
  Eigen::MatrixXd potential;   ///< sources × columns: the memory part of φ (body, then lid)
  Eigen::MatrixXd gradient_x;  ///< N × columns at forward speed (empty at U = 0)
};

/// Computes the memory sums (MemorySums) of a run step by step against a ConvolutionHistory:
/// push() each step's source strengths σ^M, read sums() for the next step.
class MemoryConvolution {
 public:
  /// Sums against `history` (kept by reference; it must outlive this) for `columns` right-hand
  /// sides, in blocks of `block_size` steps (0: HistoryOptions::block_size of the history).
  MemoryConvolution(ConvolutionHistory& history, Index columns, int block_size = 0);

  /// Number of source strengths pushed so far: the step M whose sums sums() gives.
  [[nodiscard]] int size() const noexcept { return pushed_; }
  /// The weighted strengths w_m σ^m of step m < size() (sources × columns), double precision.
  [[nodiscard]] Eigen::Ref<const Eigen::MatrixXd> weighted(int m) const {
    return weighted_.middleCols(static_cast<Index>(m) * columns_, columns_);
  }
  /// The memory sums at step M = size() (zero at M = 0); valid until the next push.
  const MemorySums& sums();
  /// Appends σ^M (sources × columns), M = size(), with its weight w_M (e.g. ½Δt at M = 0, then Δt).
  void push(const Eigen::Ref<const Eigen::MatrixXd>& sigma, double weight);

  /// Checkpoint: the weighted strengths pushed so far and the far-part sums of the current block
  /// (the coefficients are not saved: they depend on the mesh alone and are recomputed on use).
  void save_state(StateWriter& out) const;
  /// Restores save_state()'s state into a convolution built for the same history and columns
  /// (CheckpointError when the shapes differ); the sums that follow are bit for bit those of the
  /// run that saved it.
  void restore_state(StateReader& in);

 private:
  void far_part(int block_start);
  void add_product(MemoryKind kind, int lag, Index source_col, Index cols, Eigen::Ref<Eigen::MatrixXd> out);
  ConvolutionHistory& history_;
  Index columns_;
  int block_;
  int pushed_ = 0;
  int far_done_ = -1;  ///< block start whose far part is in partial_
  std::vector<MemoryKind> kinds_;
  Eigen::MatrixXd weighted_;   ///< sources × (steps+1)·columns: w_m σ^m, step m at columns m·columns…
  Eigen::MatrixXf weighted_single_;  ///< the same in single precision (single storage only)
  std::array<Eigen::MatrixXd, 3> partial_;  ///< rows × B·columns: far-part sums of the block's steps
  Eigen::MatrixXf product_single_;
  MemorySums sums_;
  int sums_step_ = -1;
};

}  // namespace seakeep::bem
