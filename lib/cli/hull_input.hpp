// SPDX-License-Identifier: Apache-2.0
#pragma once
// The HULL argument of the seakeep commands.
#include <optional>
#include <string>

#include <seakeep/geometry/hull_surface.hpp>
#include <seakeep/geometry/panel_mesh.hpp>

namespace seakeep::cli {

/// A hull given on the command line: a parametric surface (built-in or offsets table), or a mesh
/// file (which has no surface: it is clipped instead of re-panelised).
struct HullInput {
  geometry::HullPtr surface;  ///< set for built-in hulls and offsets tables
  geometry::PanelMesh mesh;   ///< set for mesh files (whole body, its own frame)
  std::optional<double> default_kg;  ///< KG above the keel from the hull's documented loading
  bool draft_applied = false;        ///< the requested draft is already in the surface (offsets tables)
  [[nodiscard]] bool is_mesh() const { return surface == nullptr; }
};

/// Parses HULL: `wigley`, `wigley-parabolic`, `s175`, `hemisphere:radius=R`,
/// `cylinder:radius=R,draft=T`, or a path to a .gdf/.stl/.dat mesh or a .csv offsets table.
/// `draft` (> 0) places an offsets table's baseline at z = −draft; other hulls ignore it.
/// Throws seakeep::ParameterError naming the bad token and the valid forms.
HullInput parse_hull(const std::string& spec, const std::string& data_dir, double draft = -1.0);

/// The extension of a HULL that names a file, lower case with its dot (".gdf", ".csv"; "" for a
/// built-in hull), as parse_hull() tells the file kinds apart.
std::string hull_file_extension(const std::string& spec);

}  // namespace seakeep::cli
