// SPDX-License-Identifier: Apache-2.0
// Level-4 mapping (Singh & Sen 2007 §2(c), Fig. 4; METHOD.md §6; issue 6): the Wigley hull meshed
// below an incident wave surface η_I and mapped by z → z − η_I(x, y) gives a surface bounded by
// z = 0 whose panels keep positive area and their orientation; for η_I = const the mapped mesh is
// the level-3 mesh of the hull shifted down by that constant.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "head_wave.hpp"

using namespace seakeep;
using namespace seakeep::geometry;
using seakeep::geometry_test::head_wave;

TEST_CASE("Level-4 mapped surface: bounded by z = 0, every panel keeps positive area and orientation",
          "[panelise][level4]") {
  const WigleyHull hull;
  const PanelisationOptions options{16, 4};
  // λ/L 2.0 and 1.2 at kA 0.08 (the paper's steepest regular waves; H/T 0.815 at λ/L 2), at four
  // phases and three poses (rest, heaved with pitch, the bow lifted).
  double worst_cos = 1.0, worst_ratio = 1e300, best_ratio = 0.0, highest = -1e300;
  int meshes = 0;
  for (double ratio_l : {1.2, 2.0}) {
    const double length = ratio_l * 100.0;
    const double amplitude = 0.08 * length / (2.0 * pi);
    for (double phase : {0.0, 0.5 * pi, pi, 1.5 * pi}) {
      const SurfaceElevation eta = head_wave(length, amplitude, phase);
      for (const auto& [heave, pitch] : {std::pair{0.0, 0.0}, std::pair{0.8, 0.03}, std::pair{-0.5, -0.04}}) {
        const Pose pose = Pose::from_displacements((Vec6() << 0, 0, heave, 0, pitch, 0).finished(), Vec3::Zero());
        const PanelMesh wet = panelise_below(hull, eta, pose, options);
        const PanelMesh mapped = map_to_mean_surface(wet, eta);
        REQUIRE(mapped.panel_count() == wet.panel_count());
        ++meshes;
        highest = std::max(highest, mapped.vertices.col(2).maxCoeff());
        for (Index p = 0; p < wet.panel_count(); ++p) {
          worst_cos = std::min(worst_cos, wet.normal(p).dot(mapped.normal(p)));
          worst_ratio = std::min(worst_ratio, mapped.areas[p] / wet.areas[p]);
          best_ratio = std::max(best_ratio, mapped.areas[p] / wet.areas[p]);
        }
        // The waterline of the wetted mesh lies on η_I, so the mapped one lies on z = 0.
        REQUIRE_FALSE(mapped.waterline.empty());
        for (const WaterlineSegment& s : mapped.waterline) {
          CHECK(std::abs(mapped.vertices(s.vertex_a, 2)) < 1e-9);
          CHECK(std::abs(mapped.vertices(s.vertex_b, 2)) < 1e-9);
        }
      }
    }
  }
  INFO(meshes << " meshes: highest mapped vertex z = " << highest << " m; smallest cos(normal turn) " << worst_cos
              << " (" << std::acos(worst_cos) * 180.0 / pi << "°); mapped/original area " << worst_ratio << " to "
              << best_ratio);
  CHECK(highest <= 1e-9);
  // z → z − η_I(x, y) is a shear with Jacobian determinant 1: a small panel of normal n maps to one of
  // normal ∝ (n_x + η_x n_z, n_y + η_y n_z, n_z), turned by at most atan|∇η_I| = atan(kA) = 4.57°
  // (measured 4.49°), its area scaled by |(n_x + η_x n_z, n_y + η_y n_z, n_z)| ∈ [0.997, 1.003]
  // (measured 0.9956–1.0069: flat panels mapped at their corners on a curved η_I). Nothing inverts.
  CHECK(worst_ratio > 0.99);
  CHECK(best_ratio < 1.01);
  CHECK(std::acos(worst_cos) <= 1.02 * std::atan(0.08));
}

TEST_CASE("Level-4 mapping for a constant η_I is the level-3 mesh of the hull shifted by it", "[panelise][level4]") {
  const WigleyHull hull;
  const PanelisationOptions options{12, 4};
  const double c = 0.7;
  const Pose pose = Pose::from_displacements((Vec6() << 0, 0, 0.3, 0, 0.02, 0).finished(), Vec3(0.0, 0.0, -1.0));
  Pose shifted = pose;
  shifted.translation.z() -= c;
  const SurfaceElevation eta = [c](double, double) { return c; };
  const PanelMesh wet = panelise_below(hull, eta, pose, options);
  const PanelMesh mapped_c = map_to_mean_surface(wet, eta);
  const PanelMesh level3 = panelise_below(hull, calm_water(), shifted, options);
  REQUIRE(mapped_c.panel_count() == level3.panel_count());
  REQUIRE(mapped_c.vertex_count() == level3.vertex_count());
  CHECK(wet.vertices.col(2).maxCoeff() == Approx(c).margin(1e-9));  // before the map: the waterline at η = c
  const double dv = (mapped_c.vertices - level3.vertices).cwiseAbs().maxCoeff();
  const double dn = (mapped_c.normals - level3.normals).cwiseAbs().maxCoeff();
  INFO("largest vertex difference " << dv << " m, normal difference " << dn);
  CHECK(dv < 1e-10);
  CHECK(dn < 1e-12);
  CHECK((mapped_c.panels - level3.panels).cwiseAbs().maxCoeff() == 0);
}
