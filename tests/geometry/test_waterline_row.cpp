// SPDX-License-Identifier: Apache-2.0
// The waterline row of a re-panelised hull (levels 3 and 4, METHOD.md §6): where neighbouring
// stations get different girth counts the strip between them needs triangles; a triangle with two
// corners on the waterline has its collocation point only a third of its height below the surface,
// where the memory part of the transient Green function for source and field points both near z = 0
// is not resolved by the time step (docs/validation.md, "fig06 at level 4"). panelise_below keeps
// the transition triangles off the top (waterline) row and off the keel row: the waterline panels
// are quadrilaterals whose collocation point lies at least a stated fraction of their own height
// below the surface. Checked on the mesh mapped to z = 0 (the level-4 surface; for calm water the
// mapping is the identity), over heaved and pitched poses in calm water and under steep head waves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "head_wave.hpp"

using namespace seakeep;
using namespace seakeep::geometry;
using seakeep::geometry_test::head_wave;

namespace {

/// Whether the Wigley keel line (z = −T on the centre plane) lies below η over the whole length at
/// `pose`: then no station collapses and every strip between stations has a waterline edge.
bool keel_wet(const WigleyHull& hull, const SurfaceElevation& eta, const Pose& pose) {
  const double half_length = 0.5 * hull.particulars().length;
  const double draft = hull.particulars().draft;
  for (int i = 0; i <= 200; ++i) {
    const Vec3 e = pose.apply(Vec3(-half_length + 2.0 * half_length * i / 200.0, 0.0, -draft));
    if (e.z() >= eta(e.x(), e.y()) - 0.05) return false;
  }
  return true;
}

struct RowStats {
  int meshes = 0;
  int triangles = 0;
  int waterline_panels = 0;
  int triangles_on_waterline = 0;  // triangles with two corners on the waterline
  int flat_on_centre_plane = 0;    // panels with every corner on y = 0
  double worst_fraction = 1e300;   // smallest collocation depth / own height over waterline panels
  double shallowest = 1e300;       // smallest collocation depth of a waterline panel [m]
};

void check_mesh(const PanelMesh& wet, const SurfaceElevation& eta, RowStats* s) {
  const PanelMesh mapped = map_to_mean_surface(wet, eta);
  ++s->meshes;
  const double on = 1e-9;
  for (Index p = 0; p < mapped.panel_count(); ++p) {
    const int n = mapped.corner_count(p);
    int at_surface = 0;
    int centre = 0;
    for (int c = 0; c < n; ++c) {
      const Index v = mapped.panels(p, c);
      if (std::abs(mapped.vertices(v, 2)) < on) ++at_surface;
      if (std::abs(mapped.vertices(v, 1)) < on) ++centre;
    }
    if (centre == n) ++s->flat_on_centre_plane;
    if (mapped.is_triangle(p)) {
      ++s->triangles;
      if (at_surface >= 2) ++s->triangles_on_waterline;
    }
  }
  std::set<Index> top;
  for (const WaterlineSegment& w : mapped.waterline) top.insert(w.panel);
  for (Index p : top) {
    double lowest = 0.0;
    for (int c = 0; c < mapped.corner_count(p); ++c) lowest = std::min(lowest, mapped.vertices(mapped.panels(p, c), 2));
    const double depth = -mapped.centroids(p, 2);
    ++s->waterline_panels;
    s->worst_fraction = std::min(s->worst_fraction, depth / -lowest);
    s->shallowest = std::min(s->shallowest, depth);
  }
}

}  // namespace

TEST_CASE("Re-panelised Wigley: no transition triangle in the waterline row, waterline collocation points at least 0.35 of the panel height deep",
          "[panelise][level3][level4][heavy]") {
  const WigleyHull hull;
  // The fig06 runs' mesh (16 × 4 per side) and the 400-panel benchmark's (25 × 8).
  for (const PanelisationOptions options : {PanelisationOptions{16, 4}, PanelisationOptions{25, 8}}) {
    RowStats calm;
    RowStats waves;
    // Calm water (level 3): heave −1.5 … 2 m, pitch −3° … 4°.
    for (double heave : {-1.5, -0.5, 0.0, 0.8, 2.0}) {
      for (double pitch_deg : {-3.0, -1.0, 0.0, 2.0, 4.0}) {
        const Pose pose = Pose::from_displacements((Vec6() << 0, 0, heave, 0, pitch_deg * pi / 180.0, 0).finished());
        REQUIRE(keel_wet(hull, calm_water(), pose));
        check_mesh(panelise_below(hull, calm_water(), pose, options), calm_water(), &calm);
      }
    }
    // Under head waves of kA 0.08 (H/T 0.49 at λ/L 1.2, 0.815 at λ/L 2.0; level 4), eight phases,
    // poses with the keel wet along the whole length.
    for (double ratio_l : {1.2, 2.0}) {
      const double length = ratio_l * 100.0;
      const double amplitude = 0.08 * length / (2.0 * pi);
      for (int ph = 0; ph < 8; ++ph) {
        const SurfaceElevation eta = head_wave(length, amplitude, ph * pi / 4.0);
        for (const auto& [heave, pitch] : {std::pair{0.0, 0.0}, std::pair{0.8, 0.03}, std::pair{-0.5, -0.04},
                                           std::pair{1.2, -0.02}, std::pair{-1.0, 0.05}}) {
          const Pose pose = Pose::from_displacements((Vec6() << 0, 0, heave, 0, pitch, 0).finished());
          if (!keel_wet(hull, eta, pose)) continue;
          check_mesh(panelise_below(hull, eta, pose, options), eta, &waves);
        }
      }
    }
    for (const RowStats* s : {&calm, &waves}) {
      INFO(options.panels_length << " x " << options.panels_girth << (s == &calm ? ", calm water" : ", head waves") << ": "
                                 << s->meshes << " meshes, " << s->triangles << " triangles, " << s->triangles_on_waterline
                                 << " with two corners on the waterline, " << s->flat_on_centre_plane
                                 << " panels flat on the centre plane; waterline panels " << s->waterline_panels
                                 << ": smallest collocation depth / height " << s->worst_fraction << ", shallowest "
                                 << s->shallowest << " m");
      CHECK(s->triangles_on_waterline == 0);
      CHECK(s->flat_on_centre_plane == 0);
      CHECK(s->worst_fraction >= 0.35);
    }
    // The wave cases change the girth counts between stations: the transition triangles exist.
    INFO(options.panels_length << " x " << options.panels_girth << ": " << waves.meshes << " wave meshes, "
                               << waves.triangles << " triangles");
    CHECK(waves.meshes >= 40);
    CHECK(waves.triangles > 0);
  }
}

TEST_CASE("Re-panelised Wigley with the bow out of the water: the strip at the keel crossing is one triangle reaching the keel",
          "[panelise][level3][level4]") {
  // Where the keel crosses the surface the end station collapses to one point P on the surface and
  // the strip next to it is a fan from P; its top triangle has two corners on the waterline. With one
  // girth panel at the neighbour station the fan is a single triangle (P, keel, waterline) whose
  // third corner is the neighbour's keel point, so its collocation point lies a third of that
  // station's whole wetted depth down, not a third of its top girth interval.
  const WigleyHull hull;
  for (const PanelisationOptions options : {PanelisationOptions{16, 4}, PanelisationOptions{25, 8}}) {
    int meshes = 0;
    int end_triangles = 0;
    int bad = 0;
    for (double pitch_deg : {-8.0, -10.0, -12.0}) {
      for (double heave : {1.0, 2.5}) {
        for (double ratio_l : {0.0, 1.2}) {
          const double length = ratio_l * 100.0;
          const double amplitude = ratio_l > 0.0 ? 0.08 * length / (2.0 * pi) : 0.0;
          const SurfaceElevation eta = ratio_l > 0.0 ? head_wave(length, amplitude, 0.0) : calm_water();
          const Pose pose = Pose::from_displacements((Vec6() << 0, 0, heave, 0, pitch_deg * pi / 180.0, 0).finished());
          if (keel_wet(hull, eta, pose)) continue;  // the bow keel must be dry
          const PanelMesh mapped = map_to_mean_surface(panelise_below(hull, eta, pose, options), eta);
          ++meshes;
          for (Index p = 0; p < mapped.panel_count(); ++p) {
            if (!mapped.is_triangle(p)) continue;
            int at_surface = 0;
            bool keel_corner = false;
            for (int c = 0; c < 3; ++c) {
              const Index v = mapped.panels(p, c);
              if (std::abs(mapped.vertices(v, 2)) < 1e-9) {
                ++at_surface;
              } else if (std::abs(mapped.vertices(v, 1)) < 1e-9) {
                keel_corner = true;
              }
            }
            if (at_surface < 2) continue;
            ++end_triangles;
            if (!keel_corner) ++bad;
          }
        }
      }
    }
    INFO(options.panels_length << " x " << options.panels_girth << ": " << meshes << " meshes with the bow keel dry, "
                               << end_triangles << " triangles with two corners on the waterline, " << bad
                               << " of them not reaching the keel");
    CHECK(meshes >= 6);
    CHECK(end_triangles >= 2 * meshes);  // one per side at the bow's keel crossing at least
    CHECK(bad == 0);
  }
}
