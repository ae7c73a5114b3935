// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Flat-panel surface meshes: the plain data that every layer above geometry consumes.
#include <string>
#include <string_view>
#include <vector>

#include <seakeep/core/types.hpp>

namespace seakeep {
class StateWriter;
class StateReader;
}  // namespace seakeep

namespace seakeep::geometry {

/// Vertex indices of the panels, one row per panel. A quadrilateral uses all four columns; a
/// triangle has -1 in column 3.
using PanelIndices = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

/// Symmetry of a stored mesh.
enum class Symmetry {
  none,            ///< the mesh is the whole surface
  port_starboard,  ///< the mesh is the y >= 0 half; the surface is this half and its mirror in y = 0
};

/// One segment of a waterline (the intersection of a hull with the free surface or a cutting
/// surface), carried with the panel it bounds.
struct WaterlineSegment {
  int vertex_a = -1;  ///< first end (index into PanelMesh::vertices)
  int vertex_b = -1;  ///< second end
  int panel = -1;     ///< the wetted panel this segment bounds
};

/// A surface of flat triangular and quadrilateral panels.
///
/// Normal convention: panel normals point OUT OF THE BODY, INTO THE FLUID (the convention of WAMIT
/// .gdf, Nemoh and STL files). Vertices of each panel run counter-clockwise when the panel is seen
/// from the fluid. Singh & Sen (2007) and METHOD.md §2 use the opposite normal (out of the fluid,
/// into the body); the BEM and force layers flip the sign where they use the paper's equations.
///
/// A non-planar quadrilateral is represented, as in Hess & Smith (1964), by its projection on the
/// mean plane: normal ∝ d1 × d2 (d1, d2 the diagonals), area = |d1 × d2| / 2, centroid the
/// area-weighted mean of the two triangles' centroids.
struct PanelMesh {
  Points vertices;       ///< Nv × 3 vertex coordinates [m]
  PanelIndices panels;   ///< Np × 4 vertex indices (-1 in column 3 for triangles)
  Points centroids;      ///< Np × 3 panel centroids [m]
  Points normals;        ///< Np × 3 unit normals, out of the body into the fluid
  Eigen::VectorXd areas; ///< Np panel areas [m²]
  Symmetry symmetry = Symmetry::none;  ///< whole surface, or the y >= 0 half of a port–starboard symmetric one
  /// Waterline segments, when the mesh was cut by a free or cutting surface (empty otherwise).
  std::vector<WaterlineSegment> waterline;
  /// Where the mesh came from, for error messages (file name or hull description).
  std::string source;

  /// Number of panels Np (of the stored half only, for a half mesh).
  [[nodiscard]] Index panel_count() const noexcept { return panels.rows(); }
  /// Number of vertices Nv.
  [[nodiscard]] Index vertex_count() const noexcept { return vertices.rows(); }
  /// Whether panel `panel` is a triangle (-1 in column 3).
  [[nodiscard]] bool is_triangle(Index panel) const noexcept { return panels(panel, 3) < 0; }
  /// 3 for a triangular panel, 4 for a quadrilateral.
  [[nodiscard]] int corner_count(Index panel) const noexcept { return is_triangle(panel) ? 3 : 4; }
  /// Coordinates of vertex `v` [m], in the mesh's frame.
  [[nodiscard]] Vec3 vertex(Index v) const { return vertices.row(v).transpose(); }
  /// Corner `k` (0 … corner_count − 1, counter-clockwise seen from the fluid) of panel `panel` [m].
  [[nodiscard]] Vec3 corner(Index panel, int k) const { return vertex(panels(panel, k)); }
  /// Stored centroid of panel `panel` [m] (as of the last update_properties()).
  [[nodiscard]] Vec3 centroid(Index panel) const { return centroids.row(panel).transpose(); }
  /// Stored unit normal of panel `panel`, out of the body into the fluid (as of the last update_properties()).
  [[nodiscard]] Vec3 normal(Index panel) const { return normals.row(panel).transpose(); }

  /// Recomputes centroids, normals and areas from vertices and panels.
  void update_properties();
};

/// Builds a mesh from vertices and panels and computes its panel properties.
PanelMesh make_mesh(Points vertices, PanelIndices panels, std::string source = {});

/// The whole surface of a half mesh (mirror added, orientation kept outward); a copy otherwise.
PanelMesh full_mesh(const PanelMesh& mesh);

/// Applies a rigid pose to every vertex (earth = pose(body)) and updates the properties.
PanelMesh transformed(const PanelMesh& mesh, const Pose& pose);

/// Appends `b` to `a` (vertices are not merged; use merge_coincident_vertices).
PanelMesh concatenate(const PanelMesh& a, const PanelMesh& b);

/// Merges vertices closer than `tolerance` [m], then turns quadrilaterals with a repeated corner
/// into triangles and drops panels with fewer than three distinct corners.
void merge_coincident_vertices(PanelMesh& mesh, double tolerance);

/// Total area [m²].
double total_area(const PanelMesh& mesh);

/// The mirror image in the centre plane y = 0 of each point: m[k] is the one point within
/// `tolerance` [m] of (x_k, −y_k, z_k) (m[k] = k on the plane), so that m[m[k]] = k. Empty when some
/// point has no such image or more than one: the set is not mirror-symmetric (a hull heeled, swayed
/// or yawed, an oblique wave's surface).
std::vector<Index> mirror_map(const Points& points, double tolerance);

/// Checkpoint: the mesh bit for bit (vertices, panels, their centroids, normals and areas, symmetry,
/// waterline segments, source) into a section of `out`.
void save_mesh(StateWriter& out, const PanelMesh& mesh);
/// Reads save_mesh()'s mesh back (CheckpointError naming `what` when the shapes or indices do not fit).
PanelMesh restore_mesh(StateReader& in, std::string_view what);

}  // namespace seakeep::geometry
