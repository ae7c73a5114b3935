// SPDX-License-Identifier: Apache-2.0
#include <seakeep/geometry/panel_mesh.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>
#include <utility>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>

namespace seakeep::geometry {

void PanelMesh::update_properties() {
  const Index n = panels.rows();
  centroids.resize(n, 3);
  normals.resize(n, 3);
  areas.resize(n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 a = corner(i, 0);
    const Vec3 b = corner(i, 1);
    const Vec3 c = corner(i, 2);
    Vec3 cross;
    Vec3 centroid;
    if (is_triangle(i)) {
      cross = (b - a).cross(c - a);
      centroid = (a + b + c) / 3.0;
    } else {
      const Vec3 d = corner(i, 3);
      // Hess & Smith (1964): the panel is the projection of the quadrilateral on the plane
      // normal to the cross product of its diagonals.
      cross = (c - a).cross(d - b);
      const Vec3 unit = cross.normalized();
      const double a1 = 0.5 * std::abs((b - a).cross(c - a).dot(unit));
      const double a2 = 0.5 * std::abs((c - a).cross(d - a).dot(unit));
      centroid = (a1 + a2) > 0.0 ? Vec3((a1 * (a + b + c) + a2 * (a + c + d)) / (3.0 * (a1 + a2)))
                                 : Vec3((a + b + c + d) / 4.0);
    }
    const double norm = cross.norm();
    areas[i] = 0.5 * norm;
    normals.row(i) = (norm > 0.0 ? Vec3(cross / norm) : Vec3(Vec3::Zero())).transpose();
    centroids.row(i) = centroid.transpose();
  }
}

PanelMesh make_mesh(Points vertices, PanelIndices panels, std::string source) {
  PanelMesh mesh;
  mesh.vertices = std::move(vertices);
  mesh.panels = std::move(panels);
  mesh.source = std::move(source);
  mesh.update_properties();
  return mesh;
}

PanelMesh concatenate(const PanelMesh& a, const PanelMesh& b) {
  PanelMesh out;
  out.vertices.resize(a.vertex_count() + b.vertex_count(), 3);
  out.vertices << a.vertices, b.vertices;
  out.panels.resize(a.panel_count() + b.panel_count(), 4);
  out.panels.topRows(a.panel_count()) = a.panels;
  const int offset = static_cast<int>(a.vertex_count());
  for (Index i = 0; i < b.panel_count(); ++i) {
    for (int k = 0; k < 4; ++k) {
      const int v = b.panels(i, k);
      out.panels(a.panel_count() + i, k) = v < 0 ? -1 : v + offset;
    }
  }
  out.waterline = a.waterline;
  for (const auto& s : b.waterline) {
    out.waterline.push_back({s.vertex_a + offset, s.vertex_b + offset,
                             s.panel + static_cast<int>(a.panel_count())});
  }
  out.source = a.source;
  out.symmetry = Symmetry::none;
  out.update_properties();
  return out;
}

PanelMesh full_mesh(const PanelMesh& mesh) {
  if (mesh.symmetry == Symmetry::none) return mesh;
  PanelMesh mirror = mesh;
  mirror.vertices.col(1) *= -1.0;
  for (Index i = 0; i < mirror.panel_count(); ++i) {
    // Mirroring reverses orientation: reverse the corner order to keep normals outward.
    if (mirror.is_triangle(i)) {
      std::swap(mirror.panels(i, 1), mirror.panels(i, 2));
    } else {
      std::swap(mirror.panels(i, 1), mirror.panels(i, 3));
    }
  }
  for (auto& s : mirror.waterline) std::swap(s.vertex_a, s.vertex_b);
  mirror.symmetry = Symmetry::none;
  PanelMesh half = mesh;
  half.symmetry = Symmetry::none;
  PanelMesh out = concatenate(half, mirror);
  // Merge the centre-plane vertices the two halves share.
  double extent = 0.0;
  for (int c = 0; c < 3; ++c) {
    if (out.vertex_count() > 0) {
      extent = std::max(extent, out.vertices.col(c).maxCoeff() - out.vertices.col(c).minCoeff());
    }
  }
  merge_coincident_vertices(out, 1e-9 * std::max(extent, 1.0));
  return out;
}

PanelMesh transformed(const PanelMesh& mesh, const Pose& pose) {
  PanelMesh out = mesh;
  for (Index v = 0; v < out.vertex_count(); ++v) {
    out.vertices.row(v) = pose.apply(mesh.vertex(v)).transpose();
  }
  out.update_properties();
  return out;
}

void merge_coincident_vertices(PanelMesh& mesh, double tolerance) {
  const Index nv = mesh.vertex_count();
  // Sort vertices along x, then compare neighbours within the tolerance window. The keys sit
  // beside their indices (no indirect loads in the comparisons); the comparisons are those of
  // sorting the indices by x, so the order, ties included, is the same.
  std::vector<std::pair<double, Index>> keyed(static_cast<std::size_t>(nv));
  for (Index v = 0; v < nv; ++v) keyed[static_cast<std::size_t>(v)] = {mesh.vertices(v, 0), v};
  std::sort(keyed.begin(), keyed.end(),
            [](const std::pair<double, Index>& a, const std::pair<double, Index>& b) { return a.first < b.first; });
  std::vector<Index> order(static_cast<std::size_t>(nv));
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  std::vector<int> target(static_cast<std::size_t>(nv), -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Index vi = order[i];
    if (target[static_cast<std::size_t>(vi)] >= 0) continue;
    target[static_cast<std::size_t>(vi)] = static_cast<int>(vi);
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const Index vj = order[j];
      if (mesh.vertices(vj, 0) - mesh.vertices(vi, 0) > tolerance) break;
      if (target[static_cast<std::size_t>(vj)] < 0 &&
          (mesh.vertices.row(vj) - mesh.vertices.row(vi)).norm() <= tolerance) {
        target[static_cast<std::size_t>(vj)] = static_cast<int>(vi);
      }
    }
  }
  // Compact the surviving vertices.
  std::vector<int> new_index(static_cast<std::size_t>(nv), -1);
  int count = 0;
  for (Index v = 0; v < nv; ++v) {
    if (target[static_cast<std::size_t>(v)] == static_cast<int>(v)) new_index[static_cast<std::size_t>(v)] = count++;
  }
  Points vertices(count, 3);
  for (Index v = 0; v < nv; ++v) {
    const int n = new_index[static_cast<std::size_t>(v)];
    if (n >= 0) vertices.row(n) = mesh.vertices.row(v);
  }
  auto remap = [&](int v) {
    return new_index[static_cast<std::size_t>(target[static_cast<std::size_t>(v)])];
  };
  PanelIndices panels(mesh.panel_count(), 4);
  std::vector<int> new_panel(static_cast<std::size_t>(mesh.panel_count()), -1);
  Index kept = 0;
  for (Index i = 0; i < mesh.panel_count(); ++i) {
    int corners[4];
    int n = 0;
    for (int k = 0; k < mesh.corner_count(i); ++k) {
      const int v = remap(mesh.panels(i, k));
      if (n > 0 && corners[n - 1] == v) continue;
      corners[n++] = v;
    }
    if (n > 1 && corners[n - 1] == corners[0]) --n;
    if (n < 3) continue;
    panels.row(kept) << corners[0], corners[1], corners[2], n == 4 ? corners[3] : -1;
    new_panel[static_cast<std::size_t>(i)] = static_cast<int>(kept);
    ++kept;
  }
  mesh.vertices = std::move(vertices);
  mesh.panels = panels.topRows(kept);
  std::vector<WaterlineSegment> waterline;
  for (const auto& s : mesh.waterline) {
    const int a = remap(s.vertex_a);
    const int b = remap(s.vertex_b);
    const int p = s.panel >= 0 ? new_panel[static_cast<std::size_t>(s.panel)] : -1;
    if (a != b && p >= 0) waterline.push_back({a, b, p});
  }
  mesh.waterline = std::move(waterline);
  mesh.update_properties();
}

std::vector<Index> mirror_map(const Points& points, double tolerance) {
  const Index n = points.rows();
  std::vector<std::pair<double, Index>> by_x(static_cast<std::size_t>(n));
  for (Index k = 0; k < n; ++k) by_x[static_cast<std::size_t>(k)] = {points(k, 0), k};
  std::sort(by_x.begin(), by_x.end());
  std::vector<Index> map(static_cast<std::size_t>(n), -1);
  for (Index k = 0; k < n; ++k) {
    const Vec3 image(points(k, 0), -points(k, 1), points(k, 2));
    auto it = std::lower_bound(by_x.begin(), by_x.end(), std::make_pair(image.x() - tolerance, Index{-1}));
    Index found = -1;
    int count = 0;
    for (; it != by_x.end() && it->first <= image.x() + tolerance; ++it) {
      if ((points.row(it->second).transpose() - image).norm() <= tolerance) {
        found = it->second;
        ++count;
      }
    }
    if (count != 1) return {};
    map[static_cast<std::size_t>(k)] = found;
  }
  for (Index k = 0; k < n; ++k) {
    if (map[static_cast<std::size_t>(map[static_cast<std::size_t>(k)])] != k) return {};
  }
  return map;
}

double total_area(const PanelMesh& mesh) {
  const double a = mesh.areas.sum();
  return mesh.symmetry == Symmetry::port_starboard ? 2.0 * a : a;
}

void save_mesh(StateWriter& out, const PanelMesh& mesh) {
  out.section("geometry.panel_mesh");
  out.put(mesh.vertices);
  out.put(Eigen::MatrixXd(mesh.panels.cast<double>()));  // indices < 2^31: exact in a double
  out.put(mesh.centroids);
  out.put(mesh.normals);
  out.put(mesh.areas);
  out.put(static_cast<std::int64_t>(mesh.symmetry));
  Eigen::MatrixXd segments(3, static_cast<Index>(mesh.waterline.size()));
  for (std::size_t s = 0; s < mesh.waterline.size(); ++s) {
    const WaterlineSegment& w = mesh.waterline[s];
    segments.col(static_cast<Index>(s)) << w.vertex_a, w.vertex_b, w.panel;
  }
  out.put(segments);
  out.put(std::string_view(mesh.source));
}

PanelMesh restore_mesh(StateReader& in, std::string_view what) {
  in.section("geometry.panel_mesh");
  PanelMesh mesh;
  const auto refuse = [&](const std::string& why) {
    throw CheckpointError(fmt::format("{}: {}: {}", in.what(), what, why));
  };
  const Eigen::MatrixXd vertices = in.get_matrix();
  if (vertices.cols() != 3) refuse(fmt::format("vertices with {} columns, expected 3", vertices.cols()));
  const Index nv = vertices.rows();
  const Eigen::MatrixXd panels = in.get_matrix();
  if (panels.cols() != 4) refuse(fmt::format("panels with {} columns, expected 4", panels.cols()));
  const Index np = panels.rows();
  for (Index p = 0; p < np; ++p) {
    for (int c = 0; c < 4; ++c) {
      const double v = panels(p, c);
      const bool triangle_end = c == 3 && v == -1.0;
      if (!triangle_end && !(v >= 0.0 && v < static_cast<double>(nv) && v == std::floor(v))) {
        refuse(fmt::format("panel {} corner {} is vertex {}, not one of the {} vertices", p, c, v, nv));
      }
    }
  }
  mesh.vertices = vertices;
  mesh.panels = panels.cast<int>();
  mesh.centroids = in.get_matrix("the panel centroids", np, 3);
  mesh.normals = in.get_matrix("the panel normals", np, 3);
  mesh.areas = in.get_matrix("the panel areas", np, 1);
  const std::int64_t symmetry = in.get_int();
  if (symmetry != static_cast<std::int64_t>(Symmetry::none) && symmetry != static_cast<std::int64_t>(Symmetry::port_starboard)) {
    refuse(fmt::format("symmetry {} is neither 0 (none) nor 1 (port-starboard)", symmetry));
  }
  mesh.symmetry = static_cast<Symmetry>(symmetry);
  const Eigen::MatrixXd segments = in.get_matrix();
  if (segments.rows() != 3 && segments.cols() > 0) refuse(fmt::format("waterline with {} rows, expected 3", segments.rows()));
  mesh.waterline.resize(static_cast<std::size_t>(segments.cols()));
  for (Index s = 0; s < segments.cols(); ++s) {
    const double a = segments(0, s), b = segments(1, s), p = segments(2, s);
    if (!(a >= 0.0 && a < static_cast<double>(nv) && b >= 0.0 && b < static_cast<double>(nv) && p >= -1.0 &&
          p < static_cast<double>(np))) {
      refuse(fmt::format("waterline segment {} ({}, {}, panel {}) outside the {} vertices and {} panels", s, a, b, p, nv, np));
    }
    mesh.waterline[static_cast<std::size_t>(s)] = {static_cast<int>(a), static_cast<int>(b), static_cast<int>(p)};
  }
  mesh.source = in.get_string();
  return mesh;
}

}  // namespace seakeep::geometry
