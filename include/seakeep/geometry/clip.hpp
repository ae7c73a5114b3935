// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Wetted-surface operations on panel meshes: exact clipping below a surface, fine sub-panels with
/// wet/dry classification (level-2 Froude–Krylov), the level-4 mapping z → z − η(x, y), and the
/// waterline as line segments with their in-plane normals.
#include <vector>

#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/geometry/panelise.hpp>

namespace seakeep::geometry {

/// The part of `mesh` (placed at `pose`) below z = η(x, y), in the earth frame. Panels crossing η
/// are cut where their edges cross it (edge roots found to 1e-12 m), and the cut polygons split
/// into triangles and quadrilaterals; the cut edges become `waterline` segments. This is the
/// re-panelisation method for imported meshes, which have no parametric surface.
PanelMesh clip_below(const PanelMesh& mesh, const SurfaceElevation& eta, const Pose& pose = Pose{});

/// Splits every panel into factor × factor sub-panels (bilinear on quadrilaterals, the regular
/// subdivision on triangles); whole surface for half meshes.
PanelMesh subdivide(const PanelMesh& mesh, int factor);

/// Wet/dry flags of panels by the position of their centroid relative to η.
std::vector<bool> wet_by_centroid(const PanelMesh& mesh, const SurfaceElevation& eta);

/// Level 4 (Singh & Sen 2007 §2.4): maps a mesh lying below η onto one bounded by z = 0 by
/// z → z − η(x, y) at every vertex.
PanelMesh map_to_mean_surface(const PanelMesh& mesh, const SurfaceElevation& eta);

/// Volume enclosed between a wetted mesh and the surface η above it: ∫ (z − η) n_z dS, by a
/// 7-point degree-5 Gauss rule on each triangle (exact for η polynomial of degree ≤ 5 in x, y).
double volume_below(const PanelMesh& wetted, const SurfaceElevation& eta);

/// Hydrostatic force and moment (about the origin) of p = ρ g (η − z) on the panels of `mesh`
/// flagged wet (all when `wet` is empty), F = −∫ p n dS, by a degree-5 rule per triangle.
/// For a wetted surface closed by η this is Archimedes' ρ g ∇ upward.
void hydrostatic_wrench_below(const PanelMesh& mesh, const SurfaceElevation& eta, double rho, double g,
                              const std::vector<bool>& wet, Vec3* force, Vec3* moment);

/// Waterline segments as geometry: end points, lengths and unit normals N̄ lying in the horizontal
/// plane, perpendicular to the segment and pointing out of the body into the fluid.
struct WaterlineGeometry {
  Points start;              ///< segment start points, one row per segment [m], in the mesh's frame
  Points end;                ///< segment end points [m]
  Points normals;            ///< unit normals N̄ (z component 0), out of the body; zero for a vertical segment
  Eigen::VectorXd lengths;   ///< segment lengths [m]
  std::vector<int> panels;  ///< the wetted panel each segment bounds
};

/// The segments of `mesh.waterline` as WaterlineGeometry, in their order, with each normal oriented
/// by its panel's outward normal; empty when the mesh has no waterline.
WaterlineGeometry waterline_geometry(const PanelMesh& mesh);

}  // namespace seakeep::geometry
