// SPDX-License-Identifier: Apache-2.0
#include <seakeep/geometry/clip.hpp>

#include <array>
#include <cmath>

#include <boost/math/tools/roots.hpp>

#include <seakeep/core/error.hpp>

namespace seakeep::geometry {

namespace {

double clearance(const SurfaceElevation& eta, const Vec3& p) { return p.z() - eta(p.x(), p.y()); }

/// The point where the straight edge a→b crosses η (fa, fb of opposite signs).
Vec3 edge_crossing(const SurfaceElevation& eta, const Vec3& a, const Vec3& b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  const auto f = [&](double t) { return clearance(eta, a + t * (b - a)); };
  std::uintmax_t iterations = 100;
  const double scale = std::max((b - a).norm(), 1e-300);
  const auto tol = [scale](double x, double y) { return std::abs(x - y) * scale <= 1e-13; };
  const auto r = boost::math::tools::toms748_solve(f, 0.0, 1.0, fa, fb, tol, iterations);
  const double t = std::abs(f(r.first)) <= std::abs(f(r.second)) ? r.first : r.second;
  return a + t * (b - a);
}

/// Symmetric 7-point rule of degree 5 on the reference triangle (Strang & Fix / Dunavant 1985):
/// barycentric points and weights summing to 1.
struct TrianglePoint {
  double l1, l2, l3, w;
};
constexpr double a1 = 0.059715871789770, b1 = 0.470142064105115;
constexpr double a2 = 0.797426985353087, b2 = 0.101286507323456;
constexpr std::array<TrianglePoint, 7> dunavant5{{
    {1.0 / 3, 1.0 / 3, 1.0 / 3, 0.225},
    {a1, b1, b1, 0.132394152788506}, {b1, a1, b1, 0.132394152788506}, {b1, b1, a1, 0.132394152788506},
    {a2, b2, b2, 0.125939180544827}, {b2, a2, b2, 0.125939180544827}, {b2, b2, a2, 0.125939180544827},
}};

/// A mesh from growable vertex and panel lists (properties not yet computed).
PanelMesh mesh_from_lists(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 4>>& panels) {
  PanelMesh out;
  out.vertices.resize(static_cast<Index>(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) out.vertices.row(static_cast<Index>(v)) = vertices[v].transpose();
  out.panels.resize(static_cast<Index>(panels.size()), 4);
  for (std::size_t q = 0; q < panels.size(); ++q) {
    for (int c = 0; c < 4; ++c) out.panels(static_cast<Index>(q), c) = panels[q][static_cast<std::size_t>(c)];
  }
  return out;
}

template <class F>
void for_each_triangle(const PanelMesh& mesh, Index p, F&& f) {
  f(mesh.corner(p, 0), mesh.corner(p, 1), mesh.corner(p, 2));
  if (!mesh.is_triangle(p)) f(mesh.corner(p, 0), mesh.corner(p, 2), mesh.corner(p, 3));
}

}  // namespace

PanelMesh clip_below(const PanelMesh& mesh_in, const SurfaceElevation& eta, const Pose& pose) {
  const PanelMesh mesh = transformed(full_mesh(mesh_in), pose);
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 4>> panels;
  std::vector<WaterlineSegment> waterline;
  std::vector<double> f(static_cast<std::size_t>(mesh.vertex_count()));
  double extent = 1.0;
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    f[static_cast<std::size_t>(v)] = clearance(eta, mesh.vertex(v));
    extent = std::max(extent, mesh.vertex(v).cwiseAbs().maxCoeff());
  }
  auto add_vertex = [&](const Vec3& p) {
    vertices.push_back(p);
    return static_cast<int>(vertices.size()) - 1;
  };
  vertices.reserve(static_cast<std::size_t>(4 * mesh.panel_count()));
  panels.reserve(static_cast<std::size_t>(mesh.panel_count()));
  std::vector<Vec3> poly;  // one panel's wet polygon, its corners on η, their vertex ids
  std::vector<bool> on_cut;
  std::vector<int> ids;
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    const int n = mesh.corner_count(p);
    // Sutherland–Hodgman against the single curved boundary η: keep the wet part of the polygon.
    poly.clear();
    on_cut.clear();
    for (int k = 0; k < n; ++k) {
      const int ia = mesh.panels(p, k);
      const int ib = mesh.panels(p, (k + 1) % n);
      const Vec3 a = mesh.vertex(ia);
      const Vec3 b = mesh.vertex(ib);
      const double fa = f[static_cast<std::size_t>(ia)];
      const double fb = f[static_cast<std::size_t>(ib)];
      if (fa <= 0.0) {
        poly.push_back(a);
        on_cut.push_back(fa == 0.0);
      }
      if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
        poly.push_back(edge_crossing(eta, a, b, fa, fb));
        on_cut.push_back(true);
      }
    }
    if (poly.size() < 3) continue;
    ids.clear();
    for (const Vec3& q : poly) ids.push_back(add_vertex(q));
    // Split into a fan of triangles and quadrilaterals (a pentagon becomes a quad and a triangle).
    const std::size_t m = ids.size();
    std::size_t first_panel = panels.size();
    if (m == 3) {
      panels.push_back({ids[0], ids[1], ids[2], -1});
    } else {
      std::size_t k = 1;
      while (k + 1 < m) {
        if (k + 2 < m) {
          panels.push_back({ids[0], ids[k], ids[k + 1], ids[k + 2]});
          k += 2;
        } else {
          panels.push_back({ids[0], ids[k], ids[k + 1], -1});
          k += 1;
        }
      }
    }
    // Cut edges (both ends on η) are waterline segments; find the sub-panel that owns each.
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t k1 = (k + 1) % m;
      if (!(on_cut[k] && on_cut[k1])) continue;
      int owner = static_cast<int>(first_panel);
      for (std::size_t q = first_panel; q < panels.size(); ++q) {
        for (int c = 0; c < 4; ++c) {
          const int c1 = panels[q][static_cast<std::size_t>(c)];
          const int c2 = panels[q][static_cast<std::size_t>((c + 1) % (panels[q][3] < 0 ? 3 : 4))];
          if (c1 == ids[k] && c2 == ids[k1]) owner = static_cast<int>(q);
          if (panels[q][3] < 0 && c == 2) break;
        }
      }
      waterline.push_back({ids[k], ids[k1], owner});
    }
  }
  PanelMesh out = mesh_from_lists(vertices, panels);
  out.waterline = std::move(waterline);
  out.source = mesh.source;
  if (out.panel_count() == 0) {
    throw Error(fmt::format("'{}': no part of the mesh lies below the cutting surface", mesh.source));
  }
  merge_coincident_vertices(out, 1e-10 * extent);
  return out;
}

PanelMesh subdivide(const PanelMesh& mesh_in, int factor) {
  SEAKEEP_VERIFY(factor >= 1 && factor <= 64, "subdivide: factor must be 1..64, got {}", factor);
  const PanelMesh mesh = full_mesh(mesh_in);
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 4>> panels;
  const int n = factor;
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    const int base = static_cast<int>(vertices.size());
    const Vec3 a = mesh.corner(p, 0);
    const Vec3 b = mesh.corner(p, 1);
    const Vec3 c = mesh.corner(p, 2);
    if (mesh.is_triangle(p)) {
      // Barycentric grid: node (i, j) = a + i/n (b − a) + j/n (c − a), i + j ≤ n.
      auto id = [&](int i, int j) { return base + j * (n + 1) - j * (j - 1) / 2 + i; };
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i + j <= n; ++i) vertices.push_back(a + (b - a) * i / n + (c - a) * j / n);
      }
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i + j < n; ++i) {
          panels.push_back({id(i, j), id(i + 1, j), id(i, j + 1), -1});
          if (i + j + 1 < n) panels.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), -1});
        }
      }
    } else {
      const Vec3 d = mesh.corner(p, 3);
      auto id = [&](int i, int j) { return base + j * (n + 1) + i; };
      for (int j = 0; j <= n; ++j) {
        const double t = static_cast<double>(j) / n;
        for (int i = 0; i <= n; ++i) {
          const double s = static_cast<double>(i) / n;
          // Bilinear in (s, t): s along a→b, t along a→d.
          vertices.push_back((1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d);
        }
      }
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) panels.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  }
  PanelMesh out = mesh_from_lists(vertices, panels);
  out.source = mesh.source;
  out.update_properties();
  return out;
}

std::vector<bool> wet_by_centroid(const PanelMesh& mesh, const SurfaceElevation& eta) {
  std::vector<bool> wet(static_cast<std::size_t>(mesh.panel_count()));
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    wet[static_cast<std::size_t>(p)] = clearance(eta, mesh.centroid(p)) < 0.0;
  }
  return wet;
}

PanelMesh map_to_mean_surface(const PanelMesh& mesh, const SurfaceElevation& eta) {
  PanelMesh out = mesh;
  for (Index v = 0; v < out.vertex_count(); ++v) {
    out.vertices(v, 2) -= eta(out.vertices(v, 0), out.vertices(v, 1));
  }
  out.update_properties();
  return out;
}

double volume_below(const PanelMesh& wetted_in, const SurfaceElevation& eta) {
  const PanelMesh wetted = full_mesh(wetted_in);
  double volume = 0.0;
  for (Index p = 0; p < wetted.panel_count(); ++p) {
    for_each_triangle(wetted, p, [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      const double nz_da = 0.5 * (b - a).cross(c - a).z();
      for (const auto& q : dunavant5) {
        const Vec3 x = q.l1 * a + q.l2 * b + q.l3 * c;
        volume += q.w * nz_da * (x.z() - eta(x.x(), x.y()));
      }
    });
  }
  return volume;
}

void hydrostatic_wrench_below(const PanelMesh& mesh, const SurfaceElevation& eta, double rho, double g,
                              const std::vector<bool>& wet, Vec3* force, Vec3* moment) {
  SEAKEEP_VERIFY(wet.empty() || wet.size() == static_cast<std::size_t>(mesh.panel_count()),
                 "hydrostatic_wrench_below: {} wet flags for {} panels", wet.size(), mesh.panel_count());
  SEAKEEP_VERIFY(mesh.symmetry == Symmetry::none, "hydrostatic_wrench_below: pass the whole mesh (full_mesh)");
  Vec3 f = Vec3::Zero();
  Vec3 m = Vec3::Zero();
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    if (!wet.empty() && !wet[static_cast<std::size_t>(p)]) continue;
    for_each_triangle(mesh, p, [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      const Vec3 n_da = 0.5 * (b - a).cross(c - a);
      for (const auto& q : dunavant5) {
        const Vec3 x = q.l1 * a + q.l2 * b + q.l3 * c;
        const double pressure = rho * g * (eta(x.x(), x.y()) - x.z());
        const Vec3 df = -q.w * pressure * n_da;
        f += df;
        m += x.cross(df);
      }
    });
  }
  *force = f;
  *moment = m;
}

WaterlineGeometry waterline_geometry(const PanelMesh& mesh) {
  WaterlineGeometry w;
  const auto n = static_cast<Index>(mesh.waterline.size());
  w.start.resize(n, 3);
  w.end.resize(n, 3);
  w.normals.resize(n, 3);
  w.lengths.resize(n);
  for (Index i = 0; i < n; ++i) {
    const WaterlineSegment& s = mesh.waterline[static_cast<std::size_t>(i)];
    const Vec3 a = mesh.vertex(s.vertex_a);
    const Vec3 b = mesh.vertex(s.vertex_b);
    w.start.row(i) = a.transpose();
    w.end.row(i) = b.transpose();
    w.lengths[i] = (b - a).norm();
    Vec3 normal = (b - a).cross(Vec3::UnitZ());
    // Orient with the adjoining panel's outward normal.
    if (s.panel >= 0 && normal.dot(mesh.normal(s.panel)) < 0.0) normal = -normal;
    normal.z() = 0.0;
    const double len = normal.norm();
    w.normals.row(i) = (len > 0 ? Vec3(normal / len) : Vec3::Zero()).transpose();
    w.panels.push_back(s.panel);
  }
  return w;
}

}  // namespace seakeep::geometry
