// SPDX-License-Identifier: Apache-2.0
// Re-panelisation of parametric hulls: topology, normals, waterline, symmetry, invariance under
// rigid motions, and the analytic validation bodies.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/geometry/offsets_hull.hpp>

using namespace seakeep;
using namespace seakeep::geometry;

namespace {

/// Number of panels using each undirected edge, and a check that shared edges run in opposite
/// directions (consistent orientation).
struct EdgeCount {
  std::map<std::pair<int, int>, int> uses;
  bool consistent = true;
};

EdgeCount count_edges(const PanelMesh& mesh) {
  EdgeCount e;
  std::map<std::pair<int, int>, int> directed;
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    const int n = mesh.corner_count(p);
    for (int k = 0; k < n; ++k) {
      const int a = mesh.panels(p, k);
      const int b = mesh.panels(p, (k + 1) % n);
      if (++directed[{a, b}] > 1) e.consistent = false;
      ++e.uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return e;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST_CASE("Wetted Wigley mesh is closed by its waterline on z = 0 with outward normals", "[panelise]") {
  const WigleyHull hull;
  PanelisationInfo info;
  const PanelMesh mesh = panelise_below(hull, calm_water(), Pose{}, {30, 8}, &info);
  CHECK(mesh.panel_count() == 2 * 30 * 8);
  CHECK_FALSE(info.deck_immersed);
  const EdgeCount edges = count_edges(mesh);
  CHECK(edges.consistent);
  int boundary = 0;
  for (const auto& [edge, uses] : edges.uses) {
    CHECK(uses <= 2);
    if (uses == 1) {
      ++boundary;
      CHECK(std::abs(mesh.vertices(edge.first, 2)) < 1e-12);  // boundary edges lie on the waterline
      CHECK(std::abs(mesh.vertices(edge.second, 2)) < 1e-12);
    }
  }
  CHECK(boundary == 60);
  CHECK(mesh.waterline.size() == 60u);
  // Outward normals: the y component has the sign of y on each side, and the volume is positive.
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    if (std::abs(mesh.centroids(p, 1)) > 1e-6) CHECK(mesh.normals(p, 1) * mesh.centroids(p, 1) > 0.0);
  }
  CHECK(compute_hydrostatics(mesh).volume > 0.0);
  CHECK(mesh.areas.minCoeff() > 0.0);
}

TEST_CASE("Half mesh with port/starboard symmetry equals the whole mesh", "[panelise]") {
  const WigleyHull hull;
  PanelisationOptions opts{24, 8};
  const Hydrostatics whole = compute_hydrostatics(panelise_wetted(hull, opts));
  opts.half = true;
  const PanelMesh half = panelise_wetted(hull, opts);
  CHECK(half.symmetry == Symmetry::port_starboard);
  CHECK(half.vertices.col(1).minCoeff() >= 0.0);
  const Hydrostatics h = compute_hydrostatics(half);
  CHECK(rel(h.volume, whole.volume) < 1e-12);
  CHECK(rel(h.waterplane_ixx, whole.waterplane_ixx) < 1e-12);
  CHECK(std::abs(whole.centre_of_buoyancy.y()) < 1e-10);
  // A half mesh needs a symmetric pose.
  Vec6 xi = Vec6::Zero();
  xi[3] = 0.1;
  CHECK_THROWS_AS(panelise_below(hull, calm_water(), Pose::from_displacements(xi), opts), ParameterError);
}

TEST_CASE("Hydrostatics are invariant under yaw and horizontal translation", "[panelise]") {
  const WigleyHull hull;
  const PanelisationOptions opts{30, 10};
  const Hydrostatics h0 = compute_hydrostatics(panelise_wetted(hull, opts));
  Vec6 xi = Vec6::Zero();
  xi[0] = 10.0;
  xi[1] = -3.0;
  xi[5] = 0.5;  // yaw
  const Pose pose = Pose::from_displacements(xi);
  const Hydrostatics h = compute_hydrostatics(panelise_below(hull, calm_water(), pose, opts));
  CHECK(rel(h.volume, h0.volume) < 1e-11);
  CHECK(rel(h.waterplane_area, h0.waterplane_area) < 1e-11);
  CHECK((h.centre_of_buoyancy - pose.apply(h0.centre_of_buoyancy)).norm() < 1e-9);
}

TEST_CASE("A heeled hull shifts its centre of buoyancy to the low side", "[panelise]") {
  const WigleyHull hull;
  Vec6 xi = Vec6::Zero();
  xi[3] = 0.1;  // roll φ about +x: with y to port, positive roll lowers the starboard side (y < 0)
  const Pose pose = Pose::from_displacements(xi);
  const PanelMesh mesh = panelise_below(hull, calm_water(), pose, {40, 12});
  const Hydrostatics h = compute_hydrostatics(mesh);
  const Hydrostatics upright = compute_hydrostatics(panelise_wetted(hull, {40, 12}));
  // In the hull frame, B moves towards the immersed side by about BM_T φ (small heel).
  const Vec3 b_hull = pose.rotation.transpose() * (h.centre_of_buoyancy - pose.translation);
  CHECK(b_hull.y() < 0.0);
  CHECK(-b_hull.y() == Approx(upright.bm_t * 0.1).epsilon(0.05));
  for (const auto& s : mesh.waterline) {
    CHECK(std::abs(mesh.vertices(s.vertex_a, 2)) < 1e-11);
  }
}

TEST_CASE("Floating hemisphere: volume, waterplane, VCB and waterline converge to the analytic values", "[panelise][bodies]") {
  const double a = 5.0;
  const Hemisphere body(a);
  double previous_error = 0.0;
  for (int n : {8, 16, 32}) {
    const PanelMesh mesh = panelise_wetted(body, {n, n / 2});
    const Hydrostatics h = compute_hydrostatics(mesh);
    const double error = rel(h.volume, 2.0 / 3.0 * pi * a * a * a);
    if (previous_error > 0.0) CHECK(std::log2(previous_error / error) >= 1.8);
    previous_error = error;
    if (n == 32) {
      CHECK(error < 5e-3);  // measured 4.0e-3 with 32 × 16 panels per half
      CHECK(rel(h.waterplane_area, pi * a * a) < 2e-3);
      CHECK(rel(h.centre_of_buoyancy.z(), -3.0 * a / 8.0) < 2e-3);
      CHECK(rel(h.bm_t, pi * std::pow(a, 4) / 4.0 / (2.0 / 3.0 * pi * a * a * a)) < 3e-3);
      const WaterlineGeometry w = waterline_geometry(mesh);
      CHECK(rel(w.lengths.sum(), 2.0 * pi * a) < 1e-3);
      for (Index i = 0; i < w.normals.rows(); ++i) {
        const Vec3 mid = 0.5 * (w.start.row(i) + w.end.row(i)).transpose();
        CHECK(std::abs(w.normals(i, 2)) == 0.0);
        CHECK(std::abs(w.normals.row(i).norm() - 1.0) < 1e-12);
        CHECK(w.normals.row(i).dot(mid.transpose()) > 0.99 * mid.norm());  // outward, radial
      }
    }
  }
}

TEST_CASE("Truncated cylinder: exact prismatic hydrostatics, triangles only at the bottom centre", "[panelise][bodies]") {
  const double r = 4.0;
  const double t = 3.0;
  const TruncatedCylinder body(r, t);
  PanelisationInfo info;
  const PanelMesh mesh = panelise_below(body, calm_water(), Pose{}, {32, 12}, &info);
  const Hydrostatics h = compute_hydrostatics(mesh);
  // The inscribed 32-gon (per half) loses area as n sin(2π/n)/(2π) exactly.
  const int sides = 64;
  const double polygon = 0.5 * sides * r * r * std::sin(2.0 * pi / sides);
  CHECK(rel(h.waterplane_area, polygon) < 1e-9);
  CHECK(rel(h.volume, polygon * t) < 1e-9);
  CHECK(std::abs(h.centre_of_buoyancy.z() + 0.5 * t) < 1e-9);
  CHECK(info.triangles == sides);
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    if (mesh.is_triangle(p)) CHECK(std::abs(mesh.centroids(p, 2) + t) < 1e-12);
  }
}

TEST_CASE("Aspect-ratio bound refines the mesh until it holds", "[panelise]") {
  const WigleyHull hull;
  PanelisationInfo loose;
  panelise_below(hull, calm_water(), Pose{}, {10, 10}, &loose);
  REQUIRE(loose.max_aspect_ratio > 3.0);
  PanelisationOptions opts{10, 10};
  opts.max_aspect_ratio = 3.0;
  PanelisationInfo info;
  const PanelMesh mesh = panelise_below(hull, calm_water(), Pose{}, opts, &info);
  CHECK(info.max_aspect_ratio <= 3.0);
  CHECK(mesh.panel_count() > 200);
}

TEST_CASE("A hull lifted out of the water is an error that says so", "[panelise]") {
  const WigleyHull hull;
  Vec6 xi = Vec6::Zero();
  xi[2] = 7.0;
  try {
    panelise_below(hull, calm_water(), Pose::from_displacements(xi), {10, 4});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("entirely above the cutting surface"));
  }
}

TEST_CASE("A keel line wet in pieces: a short end piece is left unmeshed and reported",
          "[panelise]") {
  // The Wigley in calm water except for a 2 m trough below the keel starting `end` metres from the
  // x = -L/2 end: the keel line is wet over [-L/2, -L/2 + end], dry over the trough, wet beyond.
  const WigleyHull hull;
  const double half_length = 0.5 * hull.particulars().length;
  const double draft = hull.particulars().draft;
  const auto surface = [&](double end) {
    const double x0 = -half_length + end, x1 = x0 + 2.0;
    return SurfaceElevation([=](double x, double) { return x > x0 && x < x1 ? -draft - 0.5 : 0.0; });
  };
  PanelisationInfo calm;
  panelise_below(hull, calm_water(), Pose{}, {16, 4}, &calm);
  CHECK(calm.dropped_keel_fraction == 0.0);

  // 0.4 m of a 100 m keel (two of the 400 keel samples): meshed from the trough's far side.
  PanelisationInfo info;
  const PanelMesh mesh = panelise_below(hull, surface(0.4), Pose{}, {16, 4}, &info);
  const double x_min = mesh.vertices.col(0).minCoeff();
  INFO("mesh starts at x = " << x_min << " m; dropped fraction " << info.dropped_keel_fraction);
  CHECK(std::abs(x_min - (-half_length + 2.4)) < 1e-6);
  CHECK(info.dropped_keel_fraction > 0.004);
  CHECK(info.dropped_keel_fraction <= 0.01);
  CHECK(mesh.vertices.col(0).maxCoeff() == Approx(half_length).margin(1e-9));

  // A forefoot wet over 10 m but only 2 cm above its keel, beyond a dry stretch: its girth stays below half
  // a girth panel, so it is left unmeshed too (its slivers along the keel would meet their mirror images).
  const SurfaceElevation barely([=](double x, double) {
    return x < half_length - 12.0 ? 0.0 : (x < half_length - 10.0 ? -draft - 0.5 : -draft + 0.02);
  });
  PanelisationInfo thin;
  const PanelMesh without = panelise_below(hull, barely, Pose{}, {16, 4}, &thin);
  INFO("thin forefoot: mesh ends at x = " << without.vertices.col(0).maxCoeff() << " m; dropped " << thin.dropped_keel_fraction);
  CHECK(without.vertices.col(0).maxCoeff() <= half_length - 12.0 + 1e-6);
  CHECK(thin.dropped_keel_fraction > 0.09);
  CHECK(thin.dropped_keel_fraction < 0.11);
}

TEST_CASE("A keel line wet in pieces: each longer piece is meshed, and the volume below the surface is the hull's",
          "[panelise]") {
  // The Wigley below a smooth trough deeper than its keel, centred 12 m from the bow: the keel line is dry
  // over about 6 m, the forefoot wet beyond it (the shape of fig16's level-4 stop, the forefoot wet in a
  // crest ahead of a dry stretch), the rest wet behind it.
  const WigleyHull hull;
  const double half_length = 0.5 * hull.particulars().length;
  const double draft = hull.particulars().draft;
  const double centre = half_length - 12.0, width = 6.0, depth = draft + 2.0;
  const auto trough = [=](double x) {
    const double d = std::abs(x - centre);
    return d < width ? -0.5 * depth * (1.0 + std::cos(pi * d / width)) : 0.0;
  };
  const SurfaceElevation surface([=](double x, double) { return trough(x); });
  PanelisationOptions options;
  options.panels_length = 40;
  options.panels_girth = 10;
  PanelisationInfo info;
  const PanelMesh mesh = panelise_below(hull, surface, Pose{}, options, &info);
  CHECK(info.dropped_keel_fraction == 0.0);
  // The dry stretch of the keel: where the trough is below −T.
  const double dry = width * std::acos(2.0 * draft / depth - 1.0) / pi;  // half its length
  // No vertex inside it, vertices on both sides, the forefoot's up to the bow.
  int fore = 0, aft = 0;
  for (Index v = 0; v < mesh.vertices.rows(); ++v) {
    const double x = mesh.vertices(v, 0);
    CHECK_FALSE(std::abs(x - centre) < dry - 1e-6);
    (x > centre ? fore : aft) += 1;
  }
  CHECK(fore > 0);
  CHECK(aft > 0);
  CHECK(mesh.vertices.col(0).maxCoeff() == Approx(half_length).margin(1e-9));
  // The top edge lies on the surface.
  REQUIRE(!mesh.waterline.empty());
  for (const WaterlineSegment& w : mesh.waterline) {
    for (const int v : {w.vertex_a, w.vertex_b}) {
      CHECK(std::abs(mesh.vertices(v, 2) - trough(mesh.vertices(v, 0))) < 1e-9);
    }
  }
  // The volume below the surface, closed by a lid across the mesh's own waterline: Σ z n_z A over the
  // panels (exact for planar panels at their area centroids) plus, for each port waterline segment,
  // the lid strip to its starboard image, |Δx| (y_a + y_b) (z_a + z_b) / 2; against
  // ∫ dx ∫_{−T}^{η} 2 y(x, z) dz of eq. (22) (the midpoint rule on 4000 × 400 points). The pieces' ends
  // collapse to the keel, where the section's girth vanishes, so the error converges at second order in the
  // panel size (measured: −5.1, −1.5, −0.33, −0.071 % on 20 × 5 … 160 × 40 panels a side).
  const auto volume_of = [](const PanelMesh& m) {
    double v = 0.0;
    for (Index p = 0; p < m.panel_count(); ++p) v += m.centroids(p, 2) * m.normals(p, 2) * m.areas[p];
    for (const WaterlineSegment& w : m.waterline) {
      const Vec3 a = m.vertices.row(w.vertex_a).transpose(), b = m.vertices.row(w.vertex_b).transpose();
      if (a.y() + b.y() <= 0.0) continue;  // the starboard half's segments: their strips are the port ones'
      v += std::abs(b.x() - a.x()) * (a.y() + b.y()) * 0.5 * (a.z() + b.z());
    }
    return v;
  };
  double exact = 0.0, calm_exact = 0.0;
  constexpr int nx = 4000, nz = 400;
  const double dx = 2.0 * half_length / nx;
  for (int i = 0; i < nx; ++i) {
    const double x = -half_length + (i + 0.5) * dx;
    for (int k = 0; k < nz; ++k) calm_exact += 2.0 * hull.half_breadth(x, -draft + (k + 0.5) * draft / nz) * draft / nz * dx;
    const double top = trough(x);
    if (top <= -draft) continue;
    const double dz = (top + draft) / nz;
    for (int k = 0; k < nz; ++k) exact += 2.0 * hull.half_breadth(x, -draft + (k + 0.5) * dz) * dz * dx;
  }
  CHECK(exact < calm_exact - 100.0);  // the trough takes a visible part of the hull (157 m³ of 3505)
  PanelisationOptions finer = options;
  finer.panels_length *= 2;
  finer.panels_girth *= 2;
  const double coarse_error = std::abs(volume_of(mesh) - exact) / exact;
  const double fine_error = std::abs(volume_of(panelise_below(hull, surface, Pose{}, finer)) - exact) / exact;
  INFO("volume error " << coarse_error << " on 40 x 10, " << fine_error << " on 80 x 20 panels a side");
  CHECK(coarse_error < 0.02);
  CHECK(fine_error < 0.005);
  CHECK(fine_error < coarse_error / 3.0);
  // Two pieces a side, each closed at the keel where the keel line crosses the surface: the panels
  // fall into two connected sets (by shared vertices) per side, joined on the centre plane: two in all.
  std::vector<int> parent(static_cast<std::size_t>(mesh.vertices.rows()));
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  const std::function<int(int)> find = [&](int v) {
    return parent[static_cast<std::size_t>(v)] == v ? v : parent[static_cast<std::size_t>(v)] = find(parent[static_cast<std::size_t>(v)]);
  };
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    for (int c = 1; c < 4; ++c) {
      if (mesh.panels(p, c) >= 0) parent[static_cast<std::size_t>(find(mesh.panels(p, 0)))] = find(mesh.panels(p, c));
    }
  }
  std::set<int> components;
  for (Index p = 0; p < mesh.panel_count(); ++p) components.insert(find(mesh.panels(p, 0)));
  CHECK(components.size() == 2);

  // On 16 × 4 panels the forefoot piece gets the minimum of two strips: its middle station has one girth
  // panel (beside the collapsed station at the keel root), and the stem as many: no panel lies in the
  // centre plane (a triangle from the middle station's keel node to two stem nodes would, and its
  // collocation point would meet its mirror image's).
  const PanelMesh coarse = panelise_below(hull, surface, Pose{}, {16, 4});
  int fore_panels = 0;
  for (Index p = 0; p < coarse.panel_count(); ++p) {
    double off_plane = 0.0;
    for (int c = 0; c < 4; ++c) {
      if (coarse.panels(p, c) >= 0) off_plane = std::max(off_plane, std::abs(coarse.vertices(coarse.panels(p, c), 1)));
    }
    INFO("panel " << p << " at x = " << coarse.centroids(p, 0));
    CHECK(off_plane > 1e-3);
    if (coarse.centroids(p, 0) > centre) ++fore_panels;
  }
  CHECK(fore_panels > 0);

  // Heeled 8° (the two sides' wetted girths differ): the sides decide the pieces together, so the halves
  // meet along the whole keel line. The only edges of one panel are the waterline segments.
  Vec6 heel = Vec6::Zero();
  heel[3] = 8.0 * pi / 180.0;
  const PanelMesh heeled = panelise_below(hull, surface, Pose::from_displacements(heel), {16, 4});
  std::map<std::pair<int, int>, int> edges;
  for (Index p = 0; p < heeled.panel_count(); ++p) {
    const int corners = heeled.panels(p, 3) >= 0 ? 4 : 3;
    for (int c = 0; c < corners; ++c) {
      const int a = heeled.panels(p, c), b = heeled.panels(p, (c + 1) % corners);
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::set<std::pair<int, int>> open, waterline;
  for (const auto& [edge, uses] : edges) {
    if (uses == 1) open.insert(edge);
  }
  for (const WaterlineSegment& w : heeled.waterline) waterline.insert({std::min(w.vertex_a, w.vertex_b), std::max(w.vertex_a, w.vertex_b)});
  CHECK(open == waterline);
  double fore_x = -half_length;
  for (Index v = 0; v < heeled.vertices.rows(); ++v) fore_x = std::max(fore_x, heeled.vertices(v, 0));
  CHECK(fore_x > centre + width);  // the forefoot piece is there
}

TEST_CASE("Deck immersion is reported and the mesh stops at the deck edge", "[panelise]") {
  const WigleyHull hull;
  Vec6 xi = Vec6::Zero();
  xi[2] = -7.0;  // deeper than the 5.944 m freeboard
  PanelisationInfo info;
  const PanelMesh mesh = panelise_below(hull, calm_water(), Pose::from_displacements(xi), {10, 4}, &info);
  CHECK(info.deck_immersed);
  CHECK(mesh.vertices.col(2).maxCoeff() == Approx(12.194 - 6.25 - 7.0).margin(1e-9));
  CHECK(mesh.waterline.empty());
}

TEST_CASE("The to-deck mesh clipped at z = 0 has the mean wetted mesh's waterline and waterplane", "[panelise][levels]") {
  // Levels 2–4 take Froude–Krylov and hydrostatics from the to-deck mesh, level 1 its restoring from
  // the mean wetted mesh: with a node at the calm waterline on every station the two discretise the
  // waterplane alike, so that the levels differ by the physics (before, the to-deck mesh's chords
  // across the waterline made the S175's 16 × 5 waterplane 0.5 % and its I_L 2.3 % smaller).
  struct Case {
    std::shared_ptr<const HullSurface> hull;
    int length, girth;
  };
  const std::vector<Case> cases{{std::make_shared<WigleyHull>(), 16, 4},
                                {make_s175_hull(SEAKEEP_DATA_DIR), 16, 5},
                                {make_s175_hull(SEAKEEP_DATA_DIR), 24, 8}};
  for (const Case& c : cases) {
    const PanelMesh mean = panelise_wetted(*c.hull, {c.length, c.girth});
    const PanelMesh deck = panelise_to_deck(*c.hull, {c.length, 2 * c.girth});
    INFO(c.hull->name() << ", " << c.length << " x " << c.girth);
    const EdgeCount edges = count_edges(deck);
    CHECK(edges.consistent);
    // Every waterline vertex of the mean mesh is a vertex of the to-deck mesh.
    int on_waterline = 0;
    for (Index v = 0; v < mean.vertices.rows(); ++v) {
      if (std::abs(mean.vertices(v, 2)) > 1e-12) continue;
      ++on_waterline;
      const Vec3 p = mean.vertices.row(v).transpose();
      double nearest = 1e300;
      for (Index w = 0; w < deck.vertices.rows(); ++w) {
        nearest = std::min(nearest, (deck.vertices.row(w).transpose() - p).norm());
      }
      CHECK(nearest < 1e-9);
    }
    CHECK(on_waterline >= 2 * c.length);
    const Hydrostatics h0 = compute_hydrostatics(mean);
    const Hydrostatics h1 = compute_hydrostatics(clip_below(deck, calm_water(), Pose{}));
    CHECK(rel(h1.waterplane_area, h0.waterplane_area) < 1e-9);
    CHECK(rel(h1.waterplane_iyy, h0.waterplane_iyy) < 1e-9);
    CHECK(rel(h1.waterplane_ixx, h0.waterplane_ixx) < 1e-9);
    CHECK(std::abs(h1.centre_of_flotation.x() - h0.centre_of_flotation.x()) < 1e-9 * 100.0);
    // Below z = 0 the to-deck mesh has more girth panels: the volume differs by the girth resolution.
    CHECK(rel(h1.volume, h0.volume) < 0.02);  // measured 1.1 % (Wigley 16 x 4), 0.7 % (S175 16 x 5)
  }
}

TEST_CASE("mirror_map pairs each centroid of a symmetric wetted mesh with its image in y = 0", "[panelise]") {
  // The re-panelised Wigley hull heaved and pitched (a symmetric pose): every panel centroid has its
  // image; rolled, none does; a point on the centre plane is its own image; a duplicated point, or one
  // moved by more than the tolerance, leaves the set without a mirror map.
  const WigleyHull hull;
  Vec6 xi = Vec6::Zero();
  xi[2] = 0.4;
  xi[4] = 0.02;
  const PanelMesh wet = panelise_below(hull, calm_water(), Pose::from_displacements(xi), {12, 4});
  const Index n = wet.panel_count();
  Points centroids(n, 3);
  for (Index p = 0; p < n; ++p) centroids.row(p) = wet.centroid(p).transpose();
  const std::vector<Index> m = mirror_map(centroids, 1e-8);
  REQUIRE(m.size() == static_cast<std::size_t>(n));
  int self = 0;
  for (Index k = 0; k < n; ++k) {
    const Index j = m[static_cast<std::size_t>(k)];
    CHECK(m[static_cast<std::size_t>(j)] == k);
    CHECK(std::abs(centroids(j, 0) - centroids(k, 0)) <= 1e-8);
    CHECK(std::abs(centroids(j, 1) + centroids(k, 1)) <= 1e-8);
    if (j == k) ++self;
  }
  CHECK(self == 0);
  xi[3] = 0.05;  // rolled
  const PanelMesh rolled = panelise_below(hull, calm_water(), Pose::from_displacements(xi), {12, 4});
  Points rc(rolled.panel_count(), 3);
  for (Index p = 0; p < rolled.panel_count(); ++p) rc.row(p) = rolled.centroid(p).transpose();
  CHECK(mirror_map(rc, 1e-8).empty());
  Points extra(n + 1, 3);
  extra.topRows(n) = centroids;
  extra.row(n) << 3.0, 0.0, -1.0;  // on the centre plane
  const std::vector<Index> me = mirror_map(extra, 1e-8);
  REQUIRE(me.size() == static_cast<std::size_t>(n + 1));
  CHECK(me[static_cast<std::size_t>(n)] == n);
  extra.row(n) = centroids.row(0);  // a duplicate: two images for point 0's mirror
  CHECK(mirror_map(extra, 1e-8).empty());
  Points moved = centroids;
  moved(0, 1) += 1e-6;
  CHECK(mirror_map(moved, 1e-8).empty());
  CHECK(mirror_map(moved, 1e-5).size() == static_cast<std::size_t>(n));
}
