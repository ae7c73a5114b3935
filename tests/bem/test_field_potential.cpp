// SPDX-License-Identifier: Apache-2.0
// φ at field points from the level-1 solver (TransientSolver::set_field_points): at the collocation
// points it is step()'s φ; off the hull it satisfies the linearised free-surface condition
// φ_tt + g φ_z = 0 on z = 0 (Singh & Sen 2007 eq. 4, earth frame), which couples the Rankine part
// (whose ∂/∂z is instantaneous there) and the memory part (which alone is non-zero on z = 0).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

using namespace seakeep;

namespace {

/// A smooth heave-like forcing: v_n = n_z sin(ω t) (1 − e^{−t/τ}), the ramp τ = 2 periods' worth of start.
Eigen::VectorXd heave_forcing(const bem::BemPanels& p, double t, double omega) {
  const double ramp = 1.0 - std::exp(-t * omega / (2.0 * pi));
  return p.normals.col(2) * (std::sin(omega * t) * ramp);
}

struct FreeSurfaceCheck {
  double residual = 0.0;  ///< max |φ_tt + g φ_z| (earth frame) over the checked steps
  double scale = 0.0;     ///< max |g φ_z| over the same steps
  double rate = 0.0;      ///< max |φ_tt|: the memory part's alone (the Rankine part vanishes on z = 0)
};

/// Runs `steps` steps with field points at (x0 + dx·{0, +1, −1}, y0, −{0, δ, 2δ}) fixed in the mesh frame
/// and checks (∂_t − U ∂_x)² φ + g φ_z = 0 at (x0, y0, 0): φ_z one-sided to second order, the time
/// derivatives by central differences of the steps.
FreeSurfaceCheck free_surface_condition(const geometry::PanelMesh& mesh, double dt, int steps, double omega,
                                        double speed, const Vec3& at, double delta) {
  bem::HistoryOptions o;
  o.dt = dt;
  o.steps = steps;
  o.speed = speed;
  bem::TransientSolver solver(mesh, o);
  const double dx = delta;
  Points points(5, 3);
  points << at.x(), at.y(), 0.0,  //
      at.x(), at.y(), -delta,     //
      at.x(), at.y(), -2.0 * delta,  //
      at.x() + dx, at.y(), 0.0,   //
      at.x() - dx, at.y(), 0.0;
  solver.set_field_points(points);
  std::vector<Eigen::VectorXd> phi;
  std::vector<double> rankine_dz;
  Eigen::VectorXd vn;
  for (int m = 0; m <= steps - 1; ++m) {
    vn = speed != 0.0 ? Eigen::VectorXd(heave_forcing(solver.panels(), m * dt, omega) + speed * solver.panels().normals.col(0))
                      : heave_forcing(solver.panels(), m * dt, omega);
    const bem::StepPotential sp = solver.step(vn);
    phi.push_back(sp.field);
  }
  FreeSurfaceCheck out;
  const double g = default_gravity;
  for (int m = steps / 2; m + 1 < static_cast<int>(phi.size()); ++m) {
    const auto& a = phi[static_cast<std::size_t>(m - 1)];
    const auto& b = phi[static_cast<std::size_t>(m)];
    const auto& c = phi[static_cast<std::size_t>(m + 1)];
    const double phi_z = (3.0 * b[0] - 4.0 * b[1] + b[2]) / (2.0 * delta);
    // The earth-frame ∂_tt at the point, which moves with the mesh: ∂_t = d/dt − U ∂_x, so
    // ∂_tt = d²/dt² − 2U ∂_x d/dt + U² ∂_xx.
    const double d2 = (c[0] - 2.0 * b[0] + a[0]) / (dt * dt);
    const double dxdt = ((c[3] - c[4]) - (a[3] - a[4])) / (2.0 * dx * 2.0 * dt);
    const double dxx = (b[3] - 2.0 * b[0] + b[4]) / (dx * dx);
    const double phi_tt = d2 - 2.0 * speed * dxdt + speed * speed * dxx;
    out.residual = std::max(out.residual, std::abs(phi_tt + g * phi_z));
    out.scale = std::max(out.scale, std::abs(g * phi_z));
    out.rate = std::max(out.rate, std::abs(phi_tt));
  }
  return out;
}

}  // namespace

TEST_CASE("Field potential: at the collocation points it is step()'s φ, at speed with the line integral and adaptive near pairs",
          "[bem][field]") {
  const geometry::WigleyHull hull;
  const auto mesh = geometry::panelise_wetted(hull, {16, 4});
  bem::HistoryOptions o;
  o.dt = 0.4;
  o.steps = 12;
  o.speed = 0.2 * std::sqrt(default_gravity * hull.particulars().length);
  o.near_adaptive = true;
  bem::TransientSolver solver(mesh, o);
  solver.set_field_points(solver.panels().collocation);
  double worst = 0.0, scale = 0.0;
  for (int m = 0; m < o.steps; ++m) {
    const Eigen::VectorXd vn = heave_forcing(solver.panels(), m * o.dt, 0.8) + o.speed * solver.panels().normals.col(0);
    const bem::StepPotential sp = solver.step(vn);
    REQUIRE(sp.field.size() == solver.panels().size());
    worst = std::max(worst, (sp.field - sp.impulsive - sp.memory).cwiseAbs().maxCoeff());
    scale = std::max(scale, (sp.impulsive + sp.memory).cwiseAbs().maxCoeff());
  }
  CHECK(scale > 0.0);
  CHECK(worst <= 1e-10 * scale);
}

TEST_CASE("Field potential: the free-surface condition φ_tt + g φ_z = 0 holds on z = 0 off the hull", "[bem][field]") {
  // Hemisphere of radius 1 heaving at ω √(a/g) = 1, point at 1.5 a from the axis: g φ_z there is the
  // sum of the Rankine part's (instantaneous) and the memory part's, φ_tt the memory part's alone.
  const geometry::Hemisphere hemisphere(1.0);
  const auto mesh = geometry::panelise_wetted(hemisphere, {16, 8});
  const double omega = std::sqrt(default_gravity);
  const FreeSurfaceCheck zero = free_surface_condition(mesh, 0.05, 160, omega, 0.0, Vec3(1.5, 0.3, 0.0), 0.01);
  INFO("residual " << zero.residual << " of g|φ_z| " << zero.scale << ", |φ_tt| " << zero.rate);
  // Measured 0.23 % (16 × 8 panels a half, Δt √(g/a) 0.16, δ = 0.01 a).
  CHECK(zero.rate > 0.5 * zero.scale);
  CHECK(zero.residual <= 0.01 * zero.scale);
}

TEST_CASE("Field potential: the free-surface condition at forward speed, at a point moving with the Wigley hull",
          "[bem][field][speed]") {
  // Fn 0.2 with the steady disturbance U n_x and the waterline line integral; the earth-frame ∂_tt
  // at a point fixed in the ship frame takes the −U ∂_x terms.
  const geometry::WigleyHull hull;
  const double L = hull.particulars().length;
  const auto mesh = geometry::panelise_wetted(hull, {16, 4});
  const double speed = 0.2 * std::sqrt(default_gravity * L);
  const double omega = std::sqrt(2.0 * pi * default_gravity / L);  // λ = L
  const FreeSurfaceCheck moving =
      free_surface_condition(mesh, 0.1 * 2.0 * pi / omega / 8.0, 160, omega, speed, Vec3(0.1 * L, 0.25 * L, 0.0), 1e-3 * L);
  INFO("residual " << moving.residual << " of g|φ_z| " << moving.scale << ", |φ_tt| " << moving.rate);
  CHECK(moving.rate > 0.5 * moving.scale);
  CHECK(moving.residual <= 0.01 * moving.scale);  // measured 0.07 %
}

TEST_CASE("Field potential: a point above z = 0 or not finite is a ParameterError", "[bem][field]") {
  const geometry::WigleyHull hull;
  const auto mesh = geometry::panelise_wetted(hull, {8, 2});
  bem::HistoryOptions o;
  o.dt = 0.4;
  o.steps = 4;
  bem::TransientSolver solver(mesh, o);
  Points above(1, 3);
  above << 0.0, 10.0, 0.5;
  CHECK_THROWS_AS(solver.set_field_points(above), ParameterError);
  Points nan(1, 3);
  nan << 0.0, std::nan(""), -1.0;
  CHECK_THROWS_AS(solver.set_field_points(nan), ParameterError);
}
