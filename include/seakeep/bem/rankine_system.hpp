// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The Rankine (impulsive) part of the source formulation, Singh & Sen (2007) eqs. (12), (14) and
/// (17)–(19) with G0 = 1/r − 1/r': influence matrices for a fixed wetted mesh, factorised once;
/// optionally extended by an interior lid that removes the irregular frequencies (see LidOptions).
#include <Eigen/Dense>

#include <seakeep/core/types.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/green/panel_green_function.hpp>

namespace seakeep::bem {

/// The interior lid of the extended boundary integral equation (irregular-frequency removal).
///
/// A source formulation on the body alone fails at the eigenfrequencies of the interior sloshing
/// problem (Laplace inside the body, φ = 0 on the body surface, the free-surface condition on the
/// interior waterplane; John 1950): there the interior potential oscillates without forcing. In the
/// time domain that mode is excited by the impulse, rings for ever in the source strengths (no
/// radiation damping inside) and leaks into the exterior potential through the discretisation
/// error: measured on the hemisphere, K33 carries a ring at ka = 2.69 (64 panels), 2.61 (144),
/// 2.60 (576) of amplitude 0.085, 0.057, 0.020 K33(0) at t√(g/a) ≈ 30, which grows by e^{γt},
/// γ√(a/g) ≈ 0.0045 on 64 and 144 panels, the same for Δt√(g/a) = 0.2 and 0.1 (so not the
/// trapezoidal convolution) and faster (γ ≈ 0.008) with a 3×3 near-pair quadrature of the memory
/// coefficients (so a property of the spatially discretised interior mode, not of the time stepping).
/// The cure of the frequency-domain codes (Kleinman 1982; Lee, Newman & Zhu 1996, the "extended
/// boundary integral equation") adds sources on the interior waterplane with the extra condition
/// φ = 0 there, which makes the interior problem a Dirichlet problem without eigenvalues while the
/// exterior problem, and so its unique solution, is untouched.
/// Here the lid lies at z = −depth, below z = 0: a source on z = 0 has no Rankine part
/// (G0 = 1/r − 1/r' ≡ 0 there), so a lid on z = 0 would enter only through the memory term, one
/// step late, and through the singular waterline kernel (μ = 0, r0 → 0), which is not implemented.
/// The interior layer left above the lid still has sloshing modes, at ω² ≈ g k coth(k·depth)
/// (k a ≈ 2.4 for the hemisphere): measured ka ≈ 4–6, 7, 13 for the default depth on 64, 144, 576 panels.
/// Status (measured, tests/bem/test_irregular_frequency.cpp): the lid removes the ring and its
/// growth and gives A33, B33 within 2.5 % of the peaks for 2 ≤ ka ≤ 3 on 144 panels, but the layer
/// above it, one panel row thick, costs accuracy at low frequency (B33 −6.7 % of its peak at
/// ka = 0.2 on 144 panels, −10 % there and −12 % at ka 0.3 on 576) and the result depends strongly on the depth (the rim
/// must stay clear of the collocation rows): it does not converge with panel count as placed now.
/// The lid changes K33(0) (a quadratic form in the impulsive source strengths with the near-surface
/// kernel −2gtZ/r0³) by −8 … +15 % against 0.6 % without it (Hulme: K33(0) = 0.1264 ρgπa²), which is
/// where the low-frequency damping is lost; a free-standing disc (rim_fraction 0.6–0.8) fits the
/// shape of K33(t)/K33(0) better (rms 0.010 against 0.025 without lid for t√(g/a) ≤ 12, 144 panels)
/// but K33(0) itself by +10 … +15 %. A lid on z = 0 (the literature's position, no layer) needs the
/// waterline kernel's panel integrals and is the way forward. Hence off by default.
struct LidOptions {
  bool enabled = false;  ///< add the lid; false (default): the body-only source formulation
  /// Lid depth below z = 0 [m]; 0: depth_fraction × the depth of the panel row at the waterline.
  double depth = 0.0;
  double depth_fraction = 0.75;  ///< measured best of 0.6, 0.75, 0.9, 1, 1.25, 2 on 144 panels
  /// Rings of lid panels between the lid's centre and its rim; 0: about one body-panel size apart.
  int rings = 0;
  /// The lid's rim as a fraction of the way from its centre to the body's section (1: the lid
  /// fills the section and meets the hull; < 1: a free-standing disc inside it).
  double rim_fraction = 1.0;
};

/// Collocation data of a wetted mesh (whole surface; normals out of the body into the fluid), and
/// the interior-lid panels when there are any (sources of their own, with the condition φ = 0).
struct BemPanels {
  Points collocation;     ///< N × 3 panel area centroids (seakeep::green::panel_centroid)
  Points normals;         ///< N × 3 unit normals, out of the body
  Eigen::VectorXd areas;  ///< N panel areas
  geometry::PanelMesh mesh;      ///< the body mesh, whole surface (a half mesh mirrored), row for row with collocation
  geometry::PanelMesh lid_mesh;  ///< the interior lid (no panels when none)
  Points lid_collocation;        ///< N_lid × 3 lid panel centroids (z = −lid_depth)
  Eigen::VectorXd lid_areas;     ///< N_lid lid panel areas
  double lid_depth = 0.0;        ///< [m]
  /// Number of body panels (the rows of v_n and φ the solver takes and returns).
  [[nodiscard]] Index size() const noexcept { return collocation.rows(); }
  /// Number of lid panels (0 without a lid).
  [[nodiscard]] Index lid_size() const noexcept { return lid_collocation.rows(); }
  /// Body and lid panels: the number of source strengths (body first, then lid).
  [[nodiscard]] Index source_count() const noexcept { return size() + lid_size(); }
};

/// Checks a mesh for the linear (mean wetted surface) problem and prepares collocation data:
/// the whole surface below z = 0, no panel above it. Throws seakeep::MeshError naming the panel.
/// No lid (use add_interior_lid).
BemPanels prepare_panels(const geometry::PanelMesh& wetted);

/// Adds the interior lid: the section of the (flat-panel) body at z = −depth, meshed in rings
/// about its centroid (triangles at the centre, quadrilaterals outside). Needs a waterplane that is
/// star-shaped about its centroid (ships, bodies of revolution); throws seakeep::MeshError otherwise
/// or when the section is not a single closed curve. A no-op when options.enabled is false.
void add_interior_lid(BemPanels& panels, const LidOptions& options);

/// Generalised normals n_k of the six rigid-body modes at the collocation points, about
/// `reference`: (n, (x − reference) × n), N × 6 (body panels only).
Eigen::MatrixXd mode_normals(const BemPanels& panels, const Vec3& reference);

/// φ = P σ and ∂φ/∂n = A σ for the Rankine part of the source distribution
/// φ(p) = −(1/4π) Σ_j σ_j ∬_j G0(p, q) dS, G0 = 1/r − 1/r'; ∂/∂n is the limit from the fluid side,
/// so A carries the self term σ_i/2 (the 2π jump of the solid angle, times 1/4π).
/// With a lid (N_lid panels, sources N + N_lid, body first): P is N × (N + N_lid), the body
/// potential; A is the (N + N_lid)² extended system whose first N rows are ∂φ/∂n on the body and
/// whose last N_lid rows are lid_scale_ℓ · φ on the lid (the condition φ = 0 there; the scale
/// 1/√(lid panel area) makes those rows of the size of the body rows, for the pivoting).
struct RankineSystem {
  Eigen::MatrixXd potential;          ///< P (N × sources)
  Eigen::MatrixXd normal_derivative;  ///< A (sources × sources)
  /// D_x (N × sources): ∂φ/∂x on the body from the fluid side, the x component of the gradient of
  /// the Rankine part, self jump σ_i n_x/2 included (for the −U ∂φ/∂x pressure term at speed).
  Eigen::MatrixXd gradient_x;
  /// D_y, D_z (N × sources): the y and z components likewise (self jump σ_i n_y/2, σ_i n_z/2), for
  /// the whole ∇φ on the body at levels 3–4 (the −V·∇φ of eq. 20; n·(D_x, D_y, D_z) is A's body rows).
  Eigen::MatrixXd gradient_y;
  Eigen::MatrixXd gradient_z;  ///< D_z (N × sources), as D_y above
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  ///< factorisation of A, reused for every right-hand side
  Eigen::VectorXd lid_scale;          ///< row scale of the lid rows (N_lid)
  /// Reciprocal condition estimate of A; tiny values flag an (almost) singular system.
  double rcond = 0.0;
  /// Source strengths (body, then lid) for body normal velocities v (N rows, any columns) and lid
  /// right-hand sides `lid_rhs` (the values −φ_mem must cancel; N_lid rows or empty for zero).
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& v, const Eigen::MatrixXd& lid_rhs) const;
};

/// Assembles and factorises the Rankine system; throws seakeep::Error when A is singular.
RankineSystem assemble_rankine(const BemPanels& panels);

/// The same with the impulsive kernel `green` in place of the built-in G0 = 1/r − 1/r', asked for
/// its influence block by block (green/panel_green_function.hpp; sources and field points are the
/// body panels, then the lid's). With green::builtin_green_function() it is assemble_rankine(panels).
RankineSystem assemble_rankine(const BemPanels& panels, const green::PanelGreenFunction& green);

/// The same, with mirror = true using the mirror symmetry in y = 0 where it holds (a kernel that
/// declares it, green::PanelGreenFunction::mirror_symmetric; panels symmetric by surface_mirror_map;
/// no lid): the columns of one panel of each mirror pair are asked for and the image's column is the
/// same values at the image rows, A(i′, j′) = A(i, j) (half the evaluations, the same to rounding).
RankineSystem assemble_rankine(const BemPanels& panels, const green::PanelGreenFunction& green, bool mirror);

/// The mirror image in y = 0 of each point (geometry::mirror_map at 1e-10 of the points' extent),
/// also requiring each normal's image (n_x, −n_y, n_z) to 1e-10 when normals are given: the pairs the
/// BEM's symmetric evaluations use. Empty when the surface is not symmetric.
std::vector<Index> surface_mirror_map(const Points& points, const Points* normals = nullptr);

/// The Rankine part of φ, −(1/4π) Σ_j σ_j ∬_j (1/r − 1/r') dS, of the sources σ on `mesh` (whole
/// surface, earth or ship frame) at arbitrary points (eq. 12 with G0 only; continuous across the panels,
/// so points on the surface are fine). mirror: when the points and the panels are both symmetric in
/// y = 0 (geometry::mirror_map), one of each pair of points is evaluated and its image's sum taken
/// from the same panel integrals (half the work, the same to rounding).
Eigen::VectorXd rankine_potential_at(const geometry::PanelMesh& mesh, const Eigen::VectorXd& sigma, const Points& points,
                                     bool mirror = true);

/// Field points × sources per block handed to a PanelGreenFunction by the assembler: every field
/// point against this many source panels.
inline constexpr Index green_block_sources = 16;

}  // namespace seakeep::bem
