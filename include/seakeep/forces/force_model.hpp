// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The force-model interface of the four levels of Singh & Sen (2007) §2 (METHOD.md §5–6), the
/// body state it reads and the generalised force it returns, split by physical origin.
#include <string_view>

#include <Eigen/Dense>

#include <seakeep/core/types.hpp>
#include <seakeep/geometry/hull_surface.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/geometry/panel_mesh.hpp>

namespace seakeep {
class StateWriter;
class StateReader;
}  // namespace seakeep

namespace seakeep::forces {

/// The paper's four computation levels (METHOD.md §6).
enum class Level { linear = 1, froude_krylov = 2, body_nonlinear = 3, body_exact = 4 };

/// "linear", "froude_krylov", "body_nonlinear", "body_exact".
std::string_view to_string(Level level);

/// Rigid-body mass properties: mass, centre of gravity (hull frame) and inertia about G (body axes).
struct MassProperties {
  double mass = 0.0;              ///< [kg]
  Vec3 cog = Vec3::Zero();        ///< G in the hull frame [m]
  Mat3 inertia = Mat3::Zero();    ///< about G, body axes [kg m²]
  /// The 6×6 rigid-body mass matrix about G: diag(m, m, m, I).
  [[nodiscard]] Mat6 matrix() const;
};

/// The default when the hull data give none (the motion issue; the paper gives no Wigley mass
/// properties): the displaced mass ρ∇, G at (LCB, 0, 0) (calm waterline, amidships for a
/// fore-aft symmetric hull), radii of gyration k_xx = 0.35 B (the usual 0.35–0.40 B of ships),
/// k_yy = 0.25 L (the common choice of published Wigley comparisons), k_zz = 0.25 L (≈ k_yy, as
/// for slender hulls).
MassProperties default_mass_properties(const geometry::HullParticulars& particulars,
                                       const geometry::Hydrostatics& mean_wetted, double rho);

/// Inertia diag(m k_xx², m k_yy², m k_zz²) from radii of gyration.
Mat3 inertia_from_radii(double mass, const Vec3& radii);

/// State of the body at one time: displacements ξ of G (earth axes; angles of R = Rz Ry Rx, pitch
/// positive bow down) and the rigid-body velocity (v_G, Ω), both in the earth frame.
/// At level 1 (small motions) Ω = dΘ/dt.
struct BodyState {
  double t = 0.0;                    ///< time [s]
  Vec6 displacement = Vec6::Zero();  ///< ξ: surge, sway, heave of G [m], roll, pitch, yaw [rad]
  Vec6 velocity = Vec6::Zero();  ///< (v_G, Ω) earth frame
};

/// Generalised force (force; moment about the instantaneous G) [N, N m], earth axes, by origin.
/// The impulsive added-mass reaction −A∞ a is not included: the integrator puts A∞ on the left.
struct ForceBreakdown {
  Vec6 froude_krylov = Vec6::Zero();  ///< incident dynamic pressure p_d over the wetted surface
  /// Level 1: the linear restoring −C ξ. Level 2: −∫ (−ρ g z) n dS over the exact wetted hull
  /// plus the weight, less its value at rest (so ξ = 0 is the equilibrium at both levels).
  Vec6 hydrostatic = Vec6::Zero();
  /// Diffraction, impulsive part: −ρ ∬ ∂φ∞_D/∂t n dS with ∂φ∞_D/∂t = −P A⁻¹ (∂u_I/∂t · n), exact.
  Vec6 diffraction_impulsive = Vec6::Zero();
  /// Radiation + diffraction memory part: ρ ∬ ∂φ_mem/∂t n dS (backward difference in time), and at
  /// forward speed U also −ρ U ∬ ∂φ_mem/∂x n dS; at levels 3–4 also −ρ ∬ (V·∇φ_mem) n dS (eq. 20).
  Vec6 memory = Vec6::Zero();
  /// Forward speed, impulsive part: −ρ U ∬ ∂φ∞/∂x n dS of the whole body condition (the steady
  /// translation, B∞ ẋ, the m-terms and diffraction) plus the m-term rate's ρ ∬ P A⁻¹ U(θ̇ n_z −
  /// ψ̇ n_y) n dS; its memory part is in `memory`. Zero at U = 0.
  Vec6 forward_speed = Vec6::Zero();
  /// Levels 3–4: the impulsive part of the convective term of eq. (20), −ρ ∬ (V·∇φ∞) n dS, V the
  /// panel's velocity in the ship frame (the hull's own motion), ∇φ∞ = ∇(P A⁻¹ v_n) of the stage's
  /// body condition; its memory part is in `memory`. Zero at levels 1–2 (their linearised pressure
  /// has no such term) and when switched off.
  Vec6 convective = Vec6::Zero();
  /// The sum of all parts [N, N m]: the right-hand side F of (M + A∞) a = F.
  [[nodiscard]] Vec6 total() const {
    return froude_krylov + hydrostatic + diffraction_impulsive + memory + forward_speed + convective;
  }
};

/// The disturbance potential φ on the BEM panels at the last accepted step (earth frame, mean
/// wetted hull at levels 1–2), for derived responses (rw2 = −(1/g) ∂φ/∂t, METHOD.md §8) and the
/// VTK surface output.
struct PanelPotential {
  const Points* collocation = nullptr;  ///< N × 3
  const Points* normals = nullptr;      ///< N × 3, out of the body
  /// The N panels these values belong to, panel for panel (whole surface, no mirror): levels 1–2 the
  /// mean wetted mesh in the hull frame (the body moves it rigidly); levels 3–4 the last accepted
  /// step's own wetted mesh, ship frame at the body's pose (level 4: the original panels below η_I,
  /// not their map to z = 0). Null when the model has none.
  const geometry::PanelMesh* mesh = nullptr;
  Eigen::VectorXd potential;            ///< φ = impulsive + memory [m²/s]
  Eigen::VectorXd dphi_dt;              ///< ∂φ/∂t (impulsive part from the accepted acceleration) [m²/s²]
  /// Source strength σ of the accepted step on the body panels [m/s] (the solution of the body
  /// condition A σ = v_n − memory, eq. 19; interior-lid strengths are not included).
  Eigen::VectorXd sigma;
  /// Levels 3–4: the whole ∇φ at the panels, N × 3 [m/s] (level 4: the mapped solution's gradient
  /// carried to the original panels by the map's chain rule); empty at levels 1–2.
  Points gradient;
  /// φ at the model's field points (PotentialModelOptions::field_points,
  /// BodyNonlinearModelOptions::field_points), fixed in the ship frame [m²/s]; empty when there are none.
  Eigen::VectorXd field_potential;
  /// ∂φ/∂z at the same points [m/s] (earth-frame z, level 4 the mapped z′ = z − η_I, ∂/∂z′ = ∂/∂z):
  /// the disturbance's vertical velocity, the paper's V_D at the relative-motion point (Singh & Sen
  /// 2007 below eq. 26; METHOD.md §8), by vertical_stencil() and stencil_values(); empty when there
  /// are no field points.
  Eigen::VectorXd field_vertical_velocity;
};

/// The points where a model evaluates φ for K field points given in its solution frame at or below
/// z = 0: the points themselves (rows 0 … K−1), each h above (at most at z = 0; rows K … 2K−1) and
/// each h below (rows 2K … 3K−1), for stencil_values(). h > 0 [m].
Points vertical_stencil(const Points& points, double h);

/// From φ at vertical_stencil(points, h) (3K values): φ at the points and ∂φ/∂z by the difference
/// between the point above and the point below over their distance (central; one-sided to first
/// order within h of z = 0).
void stencil_values(const Points& stencil, const Eigen::VectorXd& phi, Eigen::VectorXd& potential,
                    Eigen::VectorXd& dphi_dz);

/// A force model: one virtual call per time-step evaluation (never per panel).
///
/// Protocol: accept(state at t_0 = 0) first; then any number of evaluate() at times in
/// [t_M, t_M + Δt] (the integrator's stages, no side effects); then accept(state at t_{M+1}), which
/// advances the hydrodynamic history by one step; and so on. dt() is the fixed Δt.
class ForceModel {
 public:
  virtual ~ForceModel() = default;
  /// The computation level the model implements (Singh & Sen 2007 §2).
  [[nodiscard]] virtual Level level() const noexcept = 0;
  /// A∞ about the mean G, earth axes, that the integrator puts on the left-hand side.
  [[nodiscard]] virtual const Mat6& impulsive_added_mass() const noexcept = 0;
  /// The linear restoring matrix about G (F = −C ξ) of the mean hull, for bounds and predictions.
  [[nodiscard]] virtual const Mat6& restoring() const noexcept = 0;
  /// The fixed time step Δt [s] between accepts, which the integrator must use.
  [[nodiscard]] virtual double dt() const noexcept = 0;
  /// Forces at a trial state with t in [t_M, t_M + Δt]; no side effects.
  [[nodiscard]] virtual ForceBreakdown evaluate(const BodyState& state) const = 0;
  /// Commits the state at t_M = M Δt (M = number of earlier accepts): advances the hydrodynamic
  /// history by one step, after which evaluate() may be called for t in [t_M, t_M + Δt].
  virtual void accept(const BodyState& state) = 0;
  /// The accepted acceleration d(v_G, Ω)/dt at t_M (after accept), which completes the impulsive
  /// part of ∂φ/∂t in panel_potential(); optional.
  virtual void set_accepted_acceleration(const Vec6& /*acceleration*/) {}
  /// Disturbance potential at the last accepted step; null when the model has none.
  [[nodiscard]] virtual const PanelPotential* panel_potential() const noexcept { return nullptr; }
  /// Whether save_state()/restore_state() are implemented (checkpoint and restart).
  [[nodiscard]] virtual bool supports_checkpoint() const noexcept { return false; }
  /// Checkpoint: the hydrodynamic history after the last accept (everything the next steps read
  /// that the constructor does not rebuild). Default: ParameterError naming the level.
  virtual void save_state(StateWriter& out) const;
  /// Restores save_state()'s state into a model built from the same options; the accepts and
  /// evaluations that follow are bit for bit those of the model that saved it.
  virtual void restore_state(StateReader& in);

 protected:
  ForceModel() = default;
  /// Copy for derived classes only (protected: no slicing through the interface).
  ForceModel(const ForceModel&) = default;
  /// Assignment for derived classes only (protected: no slicing through the interface).
  ForceModel& operator=(const ForceModel&) = default;
};

/// The 6×6 linear restoring matrix about an arbitrary point `about` (e.g. G above or below the
/// waterline): C_G = Tᵀ C_R T with R = (about_x, about_y, 0), T the rigid map ξ_R = T ξ_G.
Mat6 restoring_about(const geometry::Hydrostatics& h, double mass, const Vec3& cog, double rho, double g,
                     const Vec3& about);

}  // namespace seakeep::forces
