// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Validity checks of panel meshes: each failure throws seakeep::MeshError naming the panel (or
/// vertex and panels) at fault and what would be valid.
#include <vector>

#include <seakeep/geometry/panel_mesh.hpp>

namespace seakeep::geometry {

/// Which checks check_mesh runs and with what tolerances. Lengths are relative to the diagonal L
/// of the mesh's bounding box.
struct MeshCheckOptions {
  /// Panels with area below relative_area_tolerance · L² are degenerate.
  double relative_area_tolerance = 1e-10;
  /// Corners closer than relative_length_tolerance · L are coincident (a degenerate edge).
  double relative_length_tolerance = 1e-9;
  /// A quadrilateral's corners lie ±h off its mean plane; it is too warped when h exceeds
  /// warp_tolerance times its mean diagonal length.
  double warp_tolerance = 0.1;
  /// Check warp of quadrilaterals.
  bool check_warp = true;
  /// Check edges: at most two panels per edge (manifold), traversed in opposite directions by
  /// the two (consistent orientation).
  bool check_topology = true;
  /// Require a closed surface: every edge shared by exactly two panels, except those allowed below.
  bool require_closed = false;
  /// With require_closed: boundary edges on z = 0 are allowed (a wetted surface closed by the
  /// free surface). Boundary edges on y = 0 of a Symmetry::port_starboard half mesh are always
  /// allowed, its mirror image closing them.
  bool allow_waterline_boundary = true;
  /// Distance (relative to L) within which a boundary edge counts as lying on z = 0 or y = 0.
  double relative_plane_tolerance = 1e-6;
  /// When the surface is closed (up to allowed boundaries), require the signed volume
  /// ∮ z n_z dS to be positive, i.e. normals out of the body.
  bool check_outward_normals = true;

  /// Only the checks the readers run: finite coordinates, indices in range, degenerate panels.
  [[nodiscard]] static MeshCheckOptions basic() {
    MeshCheckOptions o;
    o.check_warp = false;
    o.check_topology = false;
    o.check_outward_normals = false;
    return o;
  }
  /// Everything, with a closed (or waterline- and symmetry-plane-closed) surface required.
  [[nodiscard]] static MeshCheckOptions closed() {
    MeshCheckOptions o;
    o.require_closed = true;
    return o;
  }
};

/// Checks the mesh; throws seakeep::MeshError at the first failure.
///
/// Order: panel indices in range (and -1 only in column 3); finite vertex coordinates;
/// repeated or coincident corners and degenerate area; warp; manifold edges and consistent orientation;
/// open boundaries (require_closed); outward normals (signed volume).
void check_mesh(const PanelMesh& mesh, const MeshCheckOptions& options = {});

/// An edge bounding exactly one panel, traversed from vertex_a to vertex_b by that panel.
struct BoundaryEdge {
  int vertex_a = -1;  ///< first vertex in the panel's traversal (index into PanelMesh::vertices)
  int vertex_b = -1;  ///< second vertex in the panel's traversal
  int panel = -1;     ///< the one panel the edge bounds (row of PanelMesh::panels)
};

/// The edges of the mesh that bound exactly one panel (the waterline of an open wetted surface,
/// the centre-plane edges of a half mesh, or holes). The mesh's indices must be valid.
std::vector<BoundaryEdge> boundary_edges(const PanelMesh& mesh);

/// The signed enclosed volume ∮ z n_z dS [m³] (both halves of a half mesh), exact for flat
/// triangles and for quadrilaterals split along their 0–2 diagonal. Positive for outward normals
/// when the surface is closed or its boundaries lie on z = 0 or on the y = 0 symmetry plane.
double signed_volume(const PanelMesh& mesh);

}  // namespace seakeep::geometry
