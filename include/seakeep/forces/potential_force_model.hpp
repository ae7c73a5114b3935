// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Levels 1 and 2 (Singh & Sen 2007 §2(a)–(b), METHOD.md §5–6): the linear disturbance potential
/// on the mean wetted hull by the transient solver, with Froude–Krylov and hydrostatics on the
/// mean hull (level 1) or exactly over the instantaneous hull under the incident wave (level 2).
#include <memory>
#include <vector>

#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/forces/force_model.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/transient_table.hpp>
#include <seakeep/waves/incident_wave.hpp>

namespace seakeep::forces {

/// What a level-1/2 model needs.
struct PotentialModelOptions {
  Level level = Level::linear;                 ///< linear or froude_krylov
  geometry::HullPtr hull;                      ///< hull surface, hull frame (required)
  MassProperties mass;                         ///< mass, G (hull frame), inertia
  std::shared_ptr<const waves::IncidentWave> wave;  ///< null: calm water
  double dt = 0.0;                             ///< Δt [s]
  int steps = 0;                               ///< number of steps of the run (history length)
  double g = default_gravity;                  ///< gravitational acceleration [m/s²]; must equal the wave's
  double rho = default_sea_water_density;      ///< water density [kg/m³]; must equal the wave's
  geometry::PanelisationOptions wetted_mesh{}; ///< mean wetted mesh for φ (and level-1 forces)
  geometry::PanelisationOptions fk_mesh{};     ///< level 2: base to-deck mesh
  /// Sub-panels per side of each panel for the Froude–Krylov quadrature: of the to-deck mesh at
  /// level 2, of the mean wetted mesh at level 1.
  int fk_subdivision = 4;
  /// Largest memory of the run [bytes]: the cached history and solver (bem::HistoryOptions), at
  /// level 3 the past surfaces (bem::BodyNonlinearOptions); over it: ResourceError.
  std::size_t memory_budget_bytes = std::size_t{4} << 30;
  /// Precision of the cached memory coefficients (bem::HistoryOptions::storage; single: half the memory).
  bem::CoefficientStorage history_storage = bem::CoefficientStorage::double_precision;
  /// Level 2: largest |heave-force residual| at rest, as a fraction of the weight, accepted before
  /// the mass is refused as not floating at ξ = 0 (the residual is subtracted either way).
  double rest_residual_tolerance = 0.05;
  /// Order of the polynomial through the memory force of the last accepted steps that gives its
  /// value at the integrator's stage times inside a step: 0 holds F_mem(t_M), 1 extrapolates
  /// linearly from t_{M−1}, t_M, 2 quadratically from t_{M−2}..t_M (investigation switch; see
  /// memory_force()).
  int memory_extrapolation = 2;
  /// Forward speed U [m/s] along +x (METHOD.md §1–2): the mesh and G translate with the ship,
  /// x = x* + U t in the earth frame, and every incident-wave quantity is taken at the earth
  /// position of the point. 0 (default): the zero-speed model, bit for bit.
  double speed = 0.0;
  /// At speed: include the steady translation U n_x in the body condition (the paper's steady
  /// disturbance: wave resistance, sinkage and trim forces and the steady wave at the bow). The
  /// ship is started impulsively at t = 0 (the cached history needs a constant U), so the steady
  /// flow carries a start-up transient at ω ≈ g/(4U) that decays with time.
  bool steady_disturbance = true;
  /// At speed: the Neumann–Kelvin m-terms of the uniform stream, U e_x·(Θ × n) = U (θ n_z − ψ n_y)
  /// in the body condition: the steady translation seen by the rotated hull (Ogilvie & Tuck 1969;
  /// King, Beck & Magee 1988).
  bool m_terms = true;
  /// At speed: the waterline line integral of eq. (12) (bem::HistoryOptions::waterline_integral;
  /// an investigation switch).
  bool waterline_integral = true;
  /// Gauss points per side for the memory coefficients of near panel pairs
  /// (bem::HistoryOptions::near_quadrature; 1: the centroid rule, the default).
  int near_quadrature = 1;
  /// Adaptive integration of near pairs (bem::HistoryOptions::near_adaptive, its default resolution
  /// and threshold; false, the default: near_quadrature for every near pair).
  bool near_adaptive = false;
  /// Levels 1–2: points fixed in the ship frame (K × 3, at or below z = 0, in the water) where φ and
  /// ∂φ/∂z are evaluated at every accepted step by eq. (12) at the point (bem::TransientSolver::
  /// set_field_points on each point's vertical stencil, forces::vertical_stencil with steps of
  /// 1e-4 L), into PanelPotential::field_potential and field_vertical_velocity. The history keeps
  /// 3K × panels coefficients a step. Levels 3–4 take BodyNonlinearModelOptions::field_points instead.
  Points field_points;
};

/// Levels 1 and 2 through one class: φ = φ∞ + φ_mem on the mean wetted hull (bem::TransientSolver),
/// body condition v_n = V·n − ∂φ_I/∂n at the collocation points, V = v_G + Ω × (x − G).
/// Hydrodynamic force ρ ∬ ∂φ/∂t n dS (p = −ρ ∂φ/∂t, n out of the body) split as
///   −A∞ dV/dt (left-hand side) − ρ W P A⁻¹ (∂u_I/∂t·n) (exact) + ρ W ∂φ_mem/∂t,
/// W the area-weighted generalised normals, ∂φ_mem/∂t by the second-order backward difference of
/// the accepted steps and extrapolated quadratically to stage times inside a step.
///
/// Forward speed U (options.speed; Singh & Sen 2007 §2, earth-fixed frame, Neumann–Kelvin
/// linearisation about the uniform stream): the panels move with the ship, so the body condition
/// is v_n = U n_x (steady) + U (θ n_z − ψ n_y) (m-terms) + V·n − u_I(x* + U t, t)·n, and the
/// earth-frame ∂φ/∂t at a panel is dφ/dt − U ∂φ/∂x (METHOD.md §5, eq. 20), dφ/dt following the
/// panel. The force gains −ρ U W ∂φ/∂x: its impulsive part D_x A⁻¹ v_n exactly at every stage (the
/// B∞ ẋ term of radiation, the steady and diffraction parts), its memory part from the history
/// like ∂φ_mem/∂t. The impulsive part of dφ/dt also takes the m-term rate U (θ̇ n_z − ψ̇ n_y), and
/// the diffraction term the rate of u_I·n following the panel, ∂u_I/∂t + U ∂u_I/∂x.
class PotentialForceModel final : public ForceModel {
 public:
  /// Builds the mean wetted mesh, the transient solver and (level 2) the fine to-deck mesh. Throws
  /// ParameterError for an invalid option (level not 1–2, no hull, Δt ≤ 0, a wave built with
  /// another g or ρ, at level 2 a mass that does not float at ξ = 0, ...) and ResourceError over
  /// the memory budget.
  explicit PotentialForceModel(const PotentialModelOptions& options);
  ~PotentialForceModel() override;

  /// Level::linear or Level::froude_krylov, as in the options.
  [[nodiscard]] Level level() const noexcept override { return level_; }
  [[nodiscard]] const Mat6& impulsive_added_mass() const noexcept override { return added_mass_; }
  [[nodiscard]] const Mat6& restoring() const noexcept override { return restoring_; }
  /// The options' Δt [s].
  [[nodiscard]] double dt() const noexcept override { return dt_; }
  [[nodiscard]] ForceBreakdown evaluate(const BodyState& state) const override;
  void accept(const BodyState& state) override;
  void set_accepted_acceleration(const Vec6& acceleration) override;
  [[nodiscard]] const PanelPotential* panel_potential() const noexcept override { return &panel_; }
  [[nodiscard]] bool supports_checkpoint() const noexcept override { return true; }
  /// The memory projections and forces of the accepted steps, the panel values and the solver's
  /// source-strength history (the meshes, factorisation and coefficients are rebuilt, not saved).
  void save_state(StateWriter& out) const override;
  /// Restores save_state()'s state into a model built from the same options (ForceModel::restore_state).
  void restore_state(StateReader& in) override;

  /// Hydrostatics of the mean wetted mesh (hull frame = earth frame at rest).
  [[nodiscard]] const geometry::Hydrostatics& mean_hydrostatics() const noexcept { return hydrostatics_; }
  /// The mean wetted mesh φ is solved on.
  [[nodiscard]] const geometry::PanelMesh& wetted_mesh() const noexcept { return wetted_; }
  /// Level 2: number of fine panels of the to-deck mesh (0 at level 1).
  [[nodiscard]] Index fine_panels() const noexcept { return fine_.panel_count(); }
  /// Level 2: the generalised force at rest in calm water (exact hydrostatics + weight) that is
  /// subtracted; its heave entry is ρ g ∇_fine − m g.
  [[nodiscard]] const Vec6& rest_residual() const noexcept { return rest_residual_; }

  /// Level-2 incident + hydrostatic wrench at a pose, without the rest correction: −∫ p n dS over
  /// the fine hull clipped below the incident surface (p = p_d − ρ g z), moments about the
  /// displaced G; split into its dynamic (p_d) and hydrostatic (−ρ g z) parts.
  void exact_wrench(const BodyState& state, Vec6* dynamic_part, Vec6* hydrostatic_part) const;

 private:
  [[nodiscard]] Vec6 memory_force(double t) const;
  [[nodiscard]] Eigen::VectorXd normal_velocity(const BodyState& state) const;
  [[nodiscard]] Eigen::VectorXd incident_normal_acceleration(double t) const;
  /// Earth-frame position of a hull-frame (ship-frame) point at time t: x* + U t e_x.
  [[nodiscard]] Vec3 earth(const Vec3& x, double t) const { return Vec3(x.x() + speed_ * t, x.y(), x.z()); }
  /// The rates of the body condition that are known from the state (m-term rate) at speed.
  [[nodiscard]] Eigen::VectorXd m_term_rate(const BodyState& state) const;
  /// −ρ U Wᵀ D_x A⁻¹ v_n: the impulsive part of the −U ∂φ/∂x force for a body condition v_n.
  [[nodiscard]] Vec6 speed_impulsive_force(const Eigen::VectorXd& vn) const;

  Level level_;
  PotentialModelOptions options_;
  double dt_;
  double speed_ = 0.0;
  Eigen::VectorXd steady_vn_;   ///< U n_x (zero vector at U = 0 or without the steady disturbance)
  Eigen::MatrixXd m_modes_;     ///< N × 6: body condition per unit displacement, U (θ n_z − ψ n_y)
  geometry::PanelMesh wetted_;
  geometry::Hydrostatics hydrostatics_;
  std::unique_ptr<bem::TransientSolver> solver_;
  Eigen::MatrixXd modes_;       ///< N × 6 generalised normals about G
  Eigen::MatrixXd weights_;     ///< N × 6: modes · area
  Eigen::MatrixXd diffraction_; ///< 6 × N: −ρ Wᵀ P A⁻¹ (force per unit ∂(∂φ_I/∂n)/∂t)
  Points fk_points_;            ///< level 1: sub-panel centroids of the mean hull
  Eigen::MatrixXd fk_weights_;  ///< level 1: their area-weighted generalised normals about G
  Mat6 added_mass_ = Mat6::Zero();
  Mat6 restoring_ = Mat6::Zero();
  geometry::PanelMesh fine_;    ///< level 2: subdivided to-deck mesh, hull frame
  Vec6 rest_residual_ = Vec6::Zero();
  std::vector<Vec6> memory_projection_;  ///< Wᵀ φ_mem at accepted steps
  std::vector<Vec6> memory_force_;       ///< ρ Wᵀ ∂φ_mem/∂t at accepted steps
  PanelPotential panel_;
  std::vector<Eigen::VectorXd> panel_memory_;  ///< φ_mem at the last two accepted steps
  Eigen::VectorXd dphi_dt_known_;  ///< ∂φ/∂t at the last accept without the radiation impulsive part
  Eigen::MatrixXd phi_inf_;        ///< N × 6 φ∞ of the modes about G
  std::unique_ptr<green::TransientKernelTable> table_;  ///< when it pays off
  Points field_stencil_;  ///< vertical_stencil() of options.field_points (empty without them)
};

/// Builds the model of a level: 1–2 PotentialForceModel, 3 BodyNonlinearForceModel (default
/// BodyNonlinearModelOptions around these options); level 4 throws ParameterError until it exists.
std::unique_ptr<ForceModel> make_force_model(const PotentialModelOptions& options);

}  // namespace seakeep::forces
