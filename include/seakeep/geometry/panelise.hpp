// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Panelisation of hull surfaces below a cutting surface (z = 0, a wave surface, or the deck),
/// at any rigid-body pose: the re-panelisation that levels 3 and 4 do at every time step.
#include <functional>

#include <seakeep/geometry/hull_surface.hpp>
#include <seakeep/geometry/panel_mesh.hpp>

namespace seakeep::geometry {

/// A cutting surface z = η(x, y) in the earth frame (z = 0 for the calm water plane).
using SurfaceElevation = std::function<double(double x, double y)>;

/// The calm water plane η = 0.
SurfaceElevation calm_water();

/// Spacing of stations along u.
enum class StationSpacing { uniform, cosine };

/// User control of the panelisation.
struct PanelisationOptions {
  int panels_length = 40;  ///< panels along the hull (u direction), per side
  int panels_girth = 10;   ///< panels along the girth (v direction) at the largest wetted station
  /// Stations uniform in u, or cosine-spaced (u = (1 − cos πt)/2 for uniform t: closer together
  /// towards the bow and stern ends).
  StationSpacing spacing = StationSpacing::uniform;
  /// When > 0, counts are raised until no quadrilateral exceeds this length/width ratio.
  double max_aspect_ratio = 0.0;
  /// Return only the y >= 0 half (Symmetry::port_starboard); only valid for symmetric poses
  /// (no roll, no yaw, no sway) and surfaces symmetric in y.
  bool half = false;
};

/// What panelisation reports beside the mesh.
struct PanelisationInfo {
  bool deck_immersed = false;     ///< the cutting surface lies above the deck somewhere
  double max_aspect_ratio = 0.0;  ///< largest length/width ratio among the panels
  int triangles = 0;              ///< number of triangular panels
  /// Fraction of the hull's u range over which the keel line is wet but left unmeshed: where it is
  /// wet in several pieces, each is meshed on its own stations except those beside the longest that
  /// span at most 1 % of u each (e.g. a stern keel wet for a metre aft of a dry stretch) or stay
  /// thinner than half a girth panel.
  double dropped_keel_fraction = 0.0;
};

/// Meshes the part of `hull`, placed at `pose` (earth = pose(hull frame)), that lies below the
/// cutting surface η. The mesh is in the earth frame, normals out of the body; its top edge lies
/// on η (to 1e-12 m) and is returned as `PanelMesh::waterline`. Where η is above the deck the mesh
/// stops at the deck edge and `info->deck_immersed` is set. Where the keel line is wet in several
/// pieces (a forefoot wet in a crest ahead of a dry stretch), each piece gets its own stations,
/// panels_length strips over them together by their extents in u, at least two a piece, each piece
/// closed at the keel where it crosses η; pieces beside the longest that span at most 1 % of u, or
/// whose wetted girth stays below half a girth panel on both sides, are left unmeshed
/// (PanelisationInfo::dropped_keel_fraction). The two sides share these decisions, so that the halves
/// meet along the keel line. Throws seakeep::Error when the hull is entirely dry.
PanelMesh panelise_below(const HullSurface& hull, const SurfaceElevation& eta, const Pose& pose,
                         const PanelisationOptions& options, PanelisationInfo* info = nullptr);

/// The mean wetted surface: the hull at rest below z = 0.
PanelMesh panelise_wetted(const HullSurface& hull, const PanelisationOptions& options);

/// The whole hull up to the deck edge (for Froude–Krylov and hydrostatics over the exact
/// instantaneous wetted part, and for visualisation), in the hull frame. Every station has a node
/// at the calm waterline z = 0 and the panels do not cross it, so that the mesh clipped at z = 0 has
/// the waterline vertices of panelise_wetted with the same panels_length and spacing.
PanelMesh panelise_to_deck(const HullSurface& hull, const PanelisationOptions& options);

}  // namespace seakeep::geometry
