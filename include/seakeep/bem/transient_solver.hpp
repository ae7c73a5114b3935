// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Time stepping of the source formulation on a fixed mean wetted surface (level 1), at zero speed
/// or translating at forward speed U along +x (HistoryOptions::speed; earth frame, x = x* + U t),
/// Singh & Sen (2007) eqs. (17)–(19): at step M, A σ^M = v_n^M − Σ_{m<M} w_m Δt C_n^{M−m} σ^m
/// (trapezoidal weights w_0 = ½, else 1; the m = M term vanishes since Gf_t(lag 0) = 0), then
/// φ^M = P σ^M + Σ_{m<M} w_m Δt C_φ^{M−m} σ^m. The potential is returned split into its impulsive
/// (Rankine) part, linear in the current normal velocity, and its memory part, so that the motion
/// solver can put the infinite-frequency added mass on the left-hand side (METHOD.md §5, Decision).
#include <vector>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/bem/rankine_system.hpp>

namespace seakeep::bem {

/// The potential on the panels after a step: φ = impulsive + memory, with
/// impulsive = P A⁻¹ v_n (the φ∞ response to the current normal velocity) and memory the rest.
struct StepPotential {
  Eigen::VectorXd impulsive;  ///< P A⁻¹ v_n on the body panels [m²/s]
  /// φ − impulsive on the body panels: the memory sum of φ plus the Rankine response that cancels
  /// the memory sum's ∂φ/∂n (eqs. 17–19) [m²/s].
  Eigen::VectorXd memory;
  Eigen::VectorXd sigma;  ///< source strengths σ^M on the body panels
  Eigen::VectorXd lid_sigma;  ///< source strengths σ^M on the interior-lid panels (empty without a lid)
  /// ∂φ/∂x on the body panels (fluid side), only at forward speed (empty at U = 0): the earth-frame
  /// ∂φ/∂t at a moving panel is dφ/dt (following the panel) − U ∂φ/∂x.
  Eigen::VectorXd gradient_x;
  /// The whole ∇φ on the body panels (fluid side), N × 3, from the level-3 solver only (empty from
  /// TransientSolver): for the −V·∇φ of eq. (20) at a panel that moves with the body.
  Points gradient;
  /// φ at the field points of TransientSolver::set_field_points (K; empty without them) [m²/s].
  Eigen::VectorXd field;
};

/// Level-1 transient solver for one fixed mesh; owns its Rankine factorisation and history. On
/// request (HistoryOptions::lid, off by default) the body carries an interior lid with the condition
/// φ = 0 against the irregular frequencies (rankine_system.hpp, LidOptions); the lid is internal:
/// v_n, φ and σ are on the body panels as without it.
class TransientSolver {
 public:
  /// Prepares the panels of `wetted` (whole surface below z = 0, normals out of the body; MeshError
  /// naming a panel otherwise), the lid when HistoryOptions::lid asks for it, the history (its
  /// ParameterError and ResourceError come before the O(N²) assembly) and the Rankine factorisation.
  TransientSolver(const geometry::PanelMesh& wetted, const HistoryOptions& options);

  /// Advances to t_M = M Δt (M = 0 for the first call) with the body-condition normal velocity
  /// v_n = ∂φ/∂n on the panels (N values, n out of the body), the disturbance's whole Neumann
  /// condition: at forward speed in the earth frame the caller supplies v_n = U n_x (the steady
  /// translation, which creates the steady disturbance) + the oscillatory body velocity V·n
  /// − ∂φ_I/∂n; the solver adds nothing of its own.
  StepPotential step(const Eigen::VectorXd& normal_velocity);

  /// The impulsive response P A⁻¹ v (e.g. for ∂/∂t of the impulsive part from dv/dt).
  [[nodiscard]] Eigen::VectorXd impulsive_potential(const Eigen::VectorXd& normal_velocity) const;
  /// ∂/∂x of the impulsive response on the body panels (fluid side), D_x A⁻¹ v: the φ∞ part of
  /// StepPotential::gradient_x, for the −U ∂φ/∂x pressure at stage times inside a step. Works at
  /// any speed (the Rankine part does not depend on U).
  [[nodiscard]] Eigen::VectorXd impulsive_gradient_x(const Eigen::VectorXd& normal_velocity) const;

  /// Points fixed in the mesh's (ship) frame, K × 3 at or below z = 0, at which every step() also
  /// gives φ (StepPotential::field) by eq. (12) at the point: the Rankine part of σ^M
  /// (rankine_potential_at) and the memory sum with per-lag coefficients computed once
  /// (ConvolutionHistory::field_potential; K × sources × steps doubles). At a collocation point this
  /// is step()'s φ there. Replaces any earlier set; ParameterError for a point that is not finite or
  /// lies above z = 0.
  void set_field_points(const Points& points);

  /// Collocation data of the body panels (and of the lid, when there is one).
  [[nodiscard]] const BemPanels& panels() const noexcept { return panels_; }
  /// Steps taken so far (M of the next step()).
  [[nodiscard]] int steps_taken() const noexcept { return steps_; }
  /// The time step Δt [s] of the history.
  [[nodiscard]] double dt() const noexcept { return history_.options().dt; }

  /// Computes the memory coefficients of lags 1 … last_lag now (ConvolutionHistory::prefill).
  void prefill_history(int last_lag) { history_.prefill(last_lag); }
  /// Checkpoint: the steps taken and the source strengths of every step (through the memory sums);
  /// the Rankine factorisation and the memory coefficients are rebuilt from the mesh, not saved.
  void save_state(StateWriter& out) const;
  /// Restores save_state()'s state into a solver built on the same mesh and options
  /// (CheckpointError when they differ): the steps that follow are bit for bit those of the run
  /// that saved it.
  void restore_state(StateReader& in);

  /// The history, e.g. for its kernel_evaluations() and bytes_required().
  [[nodiscard]] const ConvolutionHistory& history() const noexcept { return history_; }

 private:
  static BemPanels with_lid(const geometry::PanelMesh& wetted, const LidOptions& lid);
  BemPanels panels_;
  RankineSystem rankine_;
  ConvolutionHistory history_;
  /// The memory sums, blocked (HistoryOptions::block_size > 1); with block_size = 1 the plain
  /// per-step loop over sigma_ is used instead.
  MemoryConvolution memory_;
  std::vector<Eigen::VectorXd> sigma_;  ///< body and lid strengths of each step (plain sum only)
  Points field_points_;                 ///< set_field_points() (K × 3; none by default)
  std::vector<Eigen::MatrixXd> field_coefficients_;  ///< per lag (index L ≥ 1) K × sources, on first use
  /// φ at the field points after a step with σ (body, then lid) at step M.
  [[nodiscard]] Eigen::VectorXd field_potential(const Eigen::VectorXd& sigma, int M);
  int steps_ = 0;
};

}  // namespace seakeep::bem
