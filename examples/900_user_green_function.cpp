// SPDX-License-Identifier: Apache-2.0
// 900 — a user-supplied Green function through the block interface.
//
// Shows: how to plug your own impulsive Green function into the BEM assembler: implement
// green::PanelGreenFunction (one virtual call per block of field points × source panels, never per
// pair) and pass it to bem::assemble_rankine. Here the user kernel is the pure Rankine source
// G = 1/r of an unbounded fluid (no free-surface image), and the check is physical: the added mass
// of a sphere in infinite fluid is ½ ρ V in every direction (Lamb §92), against the panel method's
// A = −ρ ∬ φ n dS, φ = P A⁻¹ n. The built-in kernel 1/r − 1/r' (φ = 0 on z = 0, the impulsive
// free-surface condition) on the same sphere, one diameter below the surface, is printed beside it:
// the free surface changes heave and surge differently there.
// Run:    build/release/examples/example_900_user_green_function [--smoke]
// Prints: on two meshes, A11 and A33 over ½ ρ V of the user kernel (with their errors, which fall at
//         order ≈ 0.75 in the panel size: +3.6 % at 1152 panels) and of the built-in kernel, the observed
//         order, and "ok" (exit status 1 when the error does not fall, or is above 4 % on the finer mesh).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/green/panel_green_function.hpp>
#include <seakeep/green/rankine.hpp>

using namespace seakeep;

namespace {

/// The user's kernel: G = 1/r, the exact flat-panel integrals of green/rankine.hpp without the
/// image. One call fills a whole block; the loops and anything else (tables, multipoles, a GPU) are
/// the user's choice.
class InfiniteFluidGreenFunction final : public green::PanelGreenFunction {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "infinite-fluid 1/r"; }
  void influence(const green::InfluenceBlock& block, green::InfluenceValues& out) const override {
    for (Index c = 0; c < block.source_count; ++c) {
      const Index j = block.source_begin + c;
      const green::SourcePanel& s = block.source(j);
      for (Index r = 0; r < block.field_count; ++r) {
        const Index i = block.field_begin + r;
        const green::RankineInfluence g = green::InfluenceBlock::is_self(i, j)
                                              ? green::rankine_panel_self(s.corners.data(), s.corner_count)
                                              : green::rankine_panel(s.corners.data(), s.corner_count, block.field(i));
        out.potential(r, c) = g.potential;
        out.gradient_x(r, c) = g.gradient.x();
        out.gradient_y(r, c) = g.gradient.y();
        out.gradient_z(r, c) = g.gradient.z();
      }
    }
  }
};

/// A sphere of radius a about `centre`, n_lat × n_lon panels (triangles at the poles), corners
/// counter-clockwise seen from outside (normals out of the body).
geometry::PanelMesh sphere(double a, const Vec3& centre, int n_lat, int n_lon) {
  Points v((n_lat - 1) * n_lon + 2, 3);
  v.row(0) = (centre + Vec3(0.0, 0.0, a)).transpose();
  for (int i = 1; i < n_lat; ++i) {
    const double theta = pi * i / n_lat;
    for (int k = 0; k < n_lon; ++k) {
      const double phi = 2.0 * pi * k / n_lon;
      v.row(1 + (i - 1) * n_lon + k) =
          (centre + a * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta))).transpose();
    }
  }
  const int south = (n_lat - 1) * n_lon + 1;
  v.row(south) = (centre - Vec3(0.0, 0.0, a)).transpose();
  auto id = [&](int ring, int k) { return 1 + (ring - 1) * n_lon + (k % n_lon); };
  geometry::PanelIndices p(n_lat * n_lon, 4);
  int row = 0;
  for (int k = 0; k < n_lon; ++k) p.row(row++) << 0, id(1, k), id(1, k + 1), -1;
  for (int i = 1; i < n_lat - 1; ++i) {
    for (int k = 0; k < n_lon; ++k) p.row(row++) << id(i, k), id(i + 1, k), id(i + 1, k + 1), id(i, k + 1);
  }
  for (int k = 0; k < n_lon; ++k) p.row(row++) << id(n_lat - 1, k), south, id(n_lat - 1, k + 1), -1;
  return geometry::make_mesh(std::move(v), std::move(p), "sphere");
}

/// Added mass A_jj = −ρ ∬ φ_j n_j dS of translation j (0 surge, 2 heave), φ_j = P A⁻¹ n_j.
double added_mass(const bem::BemPanels& panels, const bem::RankineSystem& system, int j, double rho) {
  const Eigen::VectorXd nj = panels.normals.col(j);
  const Eigen::VectorXd phi = system.potential * system.solve(nj, Eigen::MatrixXd());
  return -rho * (phi.array() * nj.array() * panels.areas.array()).sum();
}

}  // namespace

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const double a = 1.0, rho = 1025.0;
  const double depth = 2.0 * a;  // centre one diameter below z = 0
  const double half_rho_v = 0.5 * rho * 4.0 / 3.0 * pi * a * a * a;
  const InfiniteFluidGreenFunction user;
  std::printf("sphere a = %.1f m, centre %.1f m below z = 0, rho %.0f kg/m3; added mass over rho V/2 (analytic 1 in "
              "unbounded fluid)\n  panels  kernel                  A11        A33      errors of the user kernel\n",
              a, depth, rho);
  double error[2] = {0.0, 0.0};
  for (int level = 0; level < 2; ++level) {
    const int n_lat = (smoke ? 8 : 12) * (level + 1);
    const geometry::PanelMesh mesh = sphere(a, Vec3(0.0, 0.0, -depth), n_lat, 2 * n_lat);
    const bem::BemPanels panels = bem::prepare_panels(mesh);
    const bem::RankineSystem infinite = bem::assemble_rankine(panels, user);  // the user's kernel
    const bem::RankineSystem builtin = bem::assemble_rankine(panels);          // the built-in 1/r − 1/r'
    const double a11 = added_mass(panels, infinite, 0, rho) / half_rho_v;
    const double a33 = added_mass(panels, infinite, 2, rho) / half_rho_v;
    error[level] = std::max(std::abs(a11 - 1.0), std::abs(a33 - 1.0));
    std::printf("  %6ld  %-22s %9.5f  %9.5f    %+.2f %%, %+.2f %%\n", static_cast<long>(panels.size()),
                std::string(user.name()).c_str(), a11, a33, 100.0 * (a11 - 1.0), 100.0 * (a33 - 1.0));
    std::printf("  %6ld  %-22s %9.5f  %9.5f    (phi = 0 on z = 0: not the unbounded fluid)\n",
                static_cast<long>(panels.size()), std::string(green::builtin_green_function().name()).c_str(),
                added_mass(panels, builtin, 0, rho) / half_rho_v, added_mass(panels, builtin, 2, rho) / half_rho_v);
  }
  // Flat constant-strength panels with centroid collocation converge slowly here, at order ≈ 0.75
  // in the panel size (measured largest errors 6.0 %, 3.6 %, 2.8 % at 288, 1152, 2304 panels).
  const double tolerance = smoke ? 0.07 : 0.04;
  const bool ok = error[1] < error[0] && error[1] < tolerance;
  std::printf("observed order %.2f in the panel size; %s\n", std::log2(error[0] / error[1]),
              ok ? "ok" : "FAILED: the unbounded-fluid added mass does not converge to rho V/2");
  return ok ? 0 : 1;
}
