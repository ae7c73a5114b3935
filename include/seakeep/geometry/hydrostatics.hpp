// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Hydrostatics of a wetted mesh: volume, areas, centres, metacentric heights, the 6×6 linear
/// restoring matrix, and the free-floating equilibrium.
#include <optional>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hull_surface.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/geometry/panelise.hpp>

namespace seakeep::geometry {

/// Hydrostatic properties of a wetted surface whose waterline lies on z = 0 (earth frame; a mesh
/// whose open edges lie elsewhere, e.g. at the deck, gives meaningless values: see volume_below),
/// x, y, z in the mesh's frame. All integrals are exact for the flat-panel polyhedron.
struct Hydrostatics {
  double volume = 0.0;           ///< displaced volume ∇ [m³]
  double wetted_area = 0.0;      ///< [m²]
  double waterplane_area = 0.0;  ///< A_WP [m²]
  Vec3 centre_of_buoyancy = Vec3::Zero();  ///< (LCB, TCB, VCB) [m], VCB from z = 0
  Vec3 centre_of_flotation = Vec3::Zero(); ///< centroid of the waterplane (z = 0) [m]
  double waterplane_ixx = 0.0;   ///< ∫ (y − y_F)² dA about the flotation centre [m⁴]
  double waterplane_iyy = 0.0;   ///< ∫ (x − x_F)² dA about the flotation centre [m⁴]
  double bm_t = 0.0;             ///< transverse metacentric radius I_T / ∇ [m]
  double bm_l = 0.0;             ///< longitudinal metacentric radius I_L / ∇ [m]
  /// Waterplane moments about the origin, for the restoring matrix.
  double waterplane_sx = 0.0, waterplane_sy = 0.0;                        ///< ∫ x dA, ∫ y dA
  double waterplane_sxx = 0.0, /**< ∫ x² dA [m⁴] */ waterplane_syy = 0.0, /**< ∫ y² dA [m⁴] */ waterplane_sxy = 0.0; ///< ∫ x², y², xy dA
};

/// Computes the hydrostatics of a wetted mesh (normals out of the body, waterline on z = 0).
/// A Symmetry::port_starboard mesh counts both halves.
Hydrostatics compute_hydrostatics(const PanelMesh& wetted);

/// GM_T = VCB + BM_T − VCG and GM_L likewise, with VCG measured from z = 0 [m].
double gm_t(const Hydrostatics& h, double vcg);
/// GM_L = VCB + BM_L − VCG [m], with VCG measured from z = 0.
double gm_l(const Hydrostatics& h, double vcg);

/// The 6×6 linear hydrostatic-gravitational restoring matrix C (F = −C ξ) for motions ξ of the
/// point `reference` (which must lie on z = 0), of a body of mass `mass` with centre of gravity
/// `cog`, in density `rho` and gravity `g`. The usual expressions (e.g. Newman, Marine
/// Hydrodynamics §6.16; the WAMIT manual eq. 3.1): C33 = ρgA_WP, C34 = ρg∫y dA,
/// C35 = −ρg∫x dA, C44 = ρg(∫y² dA + ∇ z_B) − m g z_G, C45 = −ρg∫xy dA, C46 = −ρg∇x_B + m g x_G,
/// C55 = ρg(∫x² dA + ∇ z_B) − m g z_G, C56 = −ρg∇y_B + m g y_G, symmetric counterparts of the
/// waterplane terms; coordinates relative to `reference`.
Mat6 restoring_matrix(const Hydrostatics& h, double mass, const Vec3& cog, double rho, double g,
                      const Vec3& reference = Vec3::Zero());

/// Result of the free-floating equilibrium search.
struct Equilibrium {
  double sinkage = 0.0;  ///< heave of the hull-frame origin, positive up [m]
  double trim = 0.0;     ///< pitch angle, positive bow down [rad]
  double heel = 0.0;     ///< roll angle [rad]
  Pose pose;             ///< earth = pose(hull frame)
  Hydrostatics hydrostatics;  ///< at the equilibrium, in the earth frame
  int iterations = 0;         ///< Newton iterations taken (0: the design waterline already balanced; at most 40)
};

/// Finds heave, pitch (and roll, when `solve_heel`) such that buoyancy balances the weight of
/// `mass` at `cog` (hull frame), re-panelising the hull at each Newton iterate. Throws
/// seakeep::ConvergenceError naming the residual when it does not converge, and
/// seakeep::ParameterError when the mass exceeds the displacement to the deck.
Equilibrium find_equilibrium(const HullSurface& hull, double mass, const Vec3& cog,
                             const PanelisationOptions& options, double rho = default_sea_water_density,
                             bool solve_heel = false);

}  // namespace seakeep::geometry
