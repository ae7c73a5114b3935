// SPDX-License-Identifier: Apache-2.0
// The level-3 solver (Singh & Sen 2007 §2(c), eqs. 12, 14, 17–19): on an unchanged mesh its
// recomputed memory sum over the stored past surfaces equals the level-1 lag-cached convolution to
// rounding, at zero and forward speed (waterline integral included); on a mesh that moves, the past
// sources sit at their past positions; and φ is carried between re-meshed steps by a local linear fit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <seakeep/bem/body_nonlinear_solver.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "level1_near_rule.hpp"

using namespace seakeep;

namespace {

/// A body condition that varies in space and time: a heave–pitch motion plus a travelling term.
Eigen::VectorXd body_condition(const bem::BemPanels& p, int step, double dt) {
  const double t = step * dt;
  Eigen::VectorXd v(p.size());
  for (Index i = 0; i < p.size(); ++i) {
    const double x = p.collocation(i, 0);
    v[i] = std::sin(0.9 * t) * p.normals(i, 2) + 0.02 * std::cos(0.7 * t) * x * p.normals(i, 2) +
           0.3 * std::sin(0.05 * x - 1.1 * t) * p.normals(i, 1);
  }
  return v;
}

/// The Wigley hull re-panelised (10 x 3 per side) below z = 0 at a heave [m], pitch and roll [rad].
bem::BemPanels posed_wigley(double heave, double pitch, double roll = 0.0) {
  Vec6 xi = Vec6::Zero();
  xi[2] = heave;
  xi[3] = roll;
  xi[4] = pitch;
  return bem::prepare_panels(
      geometry::panelise_below(geometry::WigleyHull(), geometry::calm_water(), Pose::from_displacements(xi), {10, 3}));
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

}  // namespace

TEST_CASE("Level 3 on an unchanged mesh equals the level-1 cached convolution to rounding", "[bem][level3][heavy]") {
  const geometry::WigleyHull hull;
  const geometry::PanelMesh mesh = geometry::panelise_wetted(hull, {8, 3});
  const double dt = 0.4;
  const int steps = 30;
  for (double speed : {0.0, 6.26}) {  // Fn 0 and 0.2 for L = 100 m
    bem::HistoryOptions h;
    h.dt = dt;
    h.steps = steps;
    h.speed = speed;
    test::use_centroid_rule(h);  // the sum is the subject here; the near-pair rule is tested below
    bem::TransientSolver level1(mesh, h);
    bem::BodyNonlinearOptions o;
    o.dt = dt;
    o.steps = steps;
    o.speed = speed;
    o.near_adaptive = false;
    bem::BodyNonlinearSolver level3(o);
    double worst_memory = 0.0, worst_sigma = 0.0, worst_x = 0.0;
    for (int m = 0; m <= steps; ++m) {
      level3.set_surface(mesh);
      const Eigen::VectorXd v = body_condition(level1.panels(), m, dt);
      const bem::StepPotential a = level1.step(v);
      const bem::StepPotential b = level3.step(v);
      REQUIRE(relative(b.impulsive, a.impulsive) < 1e-13);
      if (m > 0) worst_memory = std::max(worst_memory, relative(b.memory, a.memory));
      worst_sigma = std::max(worst_sigma, relative(b.sigma, a.sigma));
      if (speed != 0.0) worst_x = std::max(worst_x, relative(b.gradient_x, a.gradient_x));
    }
    INFO("U = " << speed << " m/s: memory φ " << worst_memory << ", σ " << worst_sigma << ", ∂φ/∂x " << worst_x);
    CHECK(worst_memory < 1e-10);
    CHECK(worst_sigma < 1e-10);
    CHECK(worst_x < 1e-10);
    // Every past step's sources were recomputed against every current point (near pairs: more).
    const std::size_t per_step = static_cast<std::size_t>(level3.panels().size()) *
                                 static_cast<std::size_t>(level3.history().front().points.rows());
    CHECK(level3.kernel_evaluations() >= per_step * static_cast<std::size_t>(steps * (steps + 1) / 2));
    if (speed != 0.0) CHECK(level3.history().front().points.rows() > level3.panels().size());  // waterline sources
  }
}

TEST_CASE("Level 3 keeps past sources at their past positions: a translated mesh sees its own history shifted",
          "[bem][level3][heavy]") {
  // The memory sum depends on the earth-frame offset p*(t) − q*(τ) + U (t − τ) e_x only: a mesh fixed
  // in the ship frame advancing at U, and the same mesh at rest in a frame that does not advance but
  // moved by U t at every step, have their sources at the same earth positions, hence the same memory.
  const geometry::WigleyHull hull;
  const geometry::PanelMesh mesh = geometry::panelise_wetted(hull, {8, 3});
  const double dt = 0.4, speed = 3.0;
  const int steps = 20;
  bem::BodyNonlinearOptions moving;
  moving.dt = dt;
  moving.steps = steps;
  moving.speed = speed;
  moving.waterline_integral = false;
  bem::BodyNonlinearOptions still = moving;
  still.speed = 0.0;
  bem::BodyNonlinearSolver a(moving), b(still), c(still);
  double worst = 0.0, wrong = 0.0;
  for (int m = 0; m <= steps; ++m) {
    a.set_surface(mesh);
    Vec6 xi = Vec6::Zero();
    xi[0] = speed * m * dt;  // the same earth positions, expressed in a frame that does not advance
    b.set_surface(geometry::transformed(mesh, Pose::from_displacements(xi)));
    const Eigen::VectorXd v = body_condition(a.panels(), m, dt);
    const bem::StepPotential pa = a.step(v);
    const bem::StepPotential pb = b.step(v);
    c.set_surface(mesh);  // the sources left where they were shed in the ship frame: a different flow
    const bem::StepPotential pc = c.step(v);
    if (m > 0) worst = std::max(worst, relative(pb.memory, pa.memory));
    if (m > 0) wrong = std::max(wrong, relative(pc.memory, pa.memory));
  }
  INFO("memory φ, ship frame at U vs the same positions at rest: " << worst << "; vs the sources not advanced: " << wrong);
  // Rounding of the translated coordinates (up to 60 m) through 20 solves; measured 1.1e-9.
  CHECK(worst < 1e-7);
  CHECK(wrong > 1e-2);
}

TEST_CASE("φ carried between re-meshed steps: unchanged values on the same mesh, second-order on a moved one",
          "[bem][level3]") {
  const geometry::WigleyHull hull;
  // A smooth body-fixed field on the hull (body frame = hull frame here).
  const auto field = [](const Vec3& x) { return 1.0 + 0.03 * x.x() + 0.002 * x.x() * x.x() - 0.2 * x.z() + 0.01 * x.y() * x.y(); };
  const auto sample = [&](const bem::BemPanels& p) {
    Eigen::VectorXd f(p.size());
    for (Index i = 0; i < p.size(); ++i) f[i] = field(p.collocation.row(i).transpose());
    return f;
  };
  const bem::BemPanels from = bem::prepare_panels(geometry::panelise_wetted(hull, {16, 4}));
  const Eigen::VectorXd values = sample(from);
  const Eigen::MatrixXd same = bem::carry_to_points(from.collocation, from.normals, values, from.collocation, from.normals);
  CHECK((same.col(0) - values).cwiseAbs().maxCoeff() == 0.0);
  // The wetted part after heave 0.3 m up and 0.5° bow down, in the body (hull) frame: the panels
  // move along the hull and the top row shrinks.
  Vec6 xi = Vec6::Zero();
  xi[2] = 0.3;
  xi[4] = 0.5 * pi / 180.0;
  const Pose pose = Pose::from_displacements(xi);
  const geometry::PanelMesh moved = geometry::panelise_below(hull, geometry::calm_water(), pose, {16, 4});
  Pose inverse;
  inverse.rotation = pose.rotation.transpose();
  inverse.translation = -(pose.rotation.transpose() * pose.translation);
  const bem::BemPanels to = bem::prepare_panels(moved);
  Points body_points(to.size(), 3), body_normals(to.size(), 3);
  for (Index i = 0; i < to.size(); ++i) {
    body_points.row(i) = inverse.apply(to.collocation.row(i).transpose()).transpose();
    body_normals.row(i) = (inverse.rotation * to.normals.row(i).transpose()).transpose();
  }
  const Eigen::MatrixXd carried = bem::carry_to_points(from.collocation, from.normals, values, body_points, body_normals);
  double worst = 0.0, range = values.maxCoeff() - values.minCoeff();
  for (Index i = 0; i < to.size(); ++i) worst = std::max(worst, std::abs(carried(i, 0) - field(body_points.row(i).transpose())));
  INFO("carried field: worst error " << worst / range << " of its range on " << to.size() << " panels");
  CHECK(worst < 0.02 * range);
}

TEST_CASE("φ carried to a mesh with other stations: the spread rule keeps the fit's gradient determined",
          "[bem][level3]") {
  // 16 stations of 5 panels each (girth spacing ≈ 2 m, station spacing 6.25 m, as the S175's 16 × 5)
  // carried to 15 stations after the hull sank 0.8 m and trimmed 2° bow down: a re-panelised mesh
  // whose station count changed, as when an end station collapses. The six nearest earlier points of
  // most targets then lie along one station, so a fit through them alone leaves the gradient across
  // the stations undetermined. The field is linear in the body frame, with a deterministic ripple of
  // 1e-3 on the earlier values (the step-to-step noise of a computed φ); the fit's error beyond the
  // hull's flare and curvature is what the spread rule removes.
  const geometry::WigleyHull hull;
  const auto field = [](const Vec3& x) { return 0.02 * x.x() - 0.3 * x.z() + 0.05 * x.y(); };
  const bem::BemPanels from = bem::prepare_panels(geometry::panelise_wetted(hull, {16, 5}));
  Eigen::VectorXd values(from.size());
  for (Index i = 0; i < from.size(); ++i) {
    values[i] = field(from.collocation.row(i).transpose()) + 1e-3 * std::sin(12.9898 * static_cast<double>(i) + 1.0);
  }
  const double range = values.maxCoeff() - values.minCoeff();
  Vec6 xi = Vec6::Zero();
  xi[2] = -0.8;
  xi[4] = 2.0 * pi / 180.0;
  const Pose pose = Pose::from_displacements(xi);
  const bem::BemPanels to = bem::prepare_panels(geometry::panelise_below(hull, geometry::calm_water(), pose, {15, 5}));
  Points body_points(to.size(), 3), body_normals(to.size(), 3);
  for (Index i = 0; i < to.size(); ++i) {
    body_points.row(i) = (pose.rotation.transpose() * (to.collocation.row(i).transpose() - pose.translation)).transpose();
    body_normals.row(i) = (pose.rotation.transpose() * to.normals.row(i).transpose()).transpose();
  }
  const auto worst = [&](double min_spread) {
    const Eigen::MatrixXd c = bem::carry_to_points(from.collocation, from.normals, values, body_points, body_normals,
                                                   6, min_spread);
    double e = 0.0;
    for (Index i = 0; i < to.size(); ++i) e = std::max(e, std::abs(c(i, 0) - field(body_points.row(i).transpose())));
    return e / range;
  };
  const double with_rule = worst(0.1);
  const double six_nearest = worst(0.0);
  // Measured: 0.031 with the rule, 1.05 (the field's whole range) with the six nearest only.
  INFO("worst carry error on " << to.size() << " targets, of the field's range: " << with_rule
                               << " with the spread rule, " << six_nearest << " with the six nearest only");
  CHECK(with_rule < 0.05);
  CHECK(six_nearest > 10.0 * with_rule);
  // The default is the rule.
  const Eigen::MatrixXd d = bem::carry_to_points(from.collocation, from.normals, values, body_points, body_normals);
  CHECK((d - bem::carry_to_points(from.collocation, from.normals, values, body_points, body_normals, 6, 0.1))
            .cwiseAbs()
            .maxCoeff() == 0.0);
}

TEST_CASE("Level 3 takes near pairs by level 1's default rule", "[bem][level3]") {
  // On an unchanged mesh the two must agree with their default options (test::level1_near_rule
  // reads level 1's): if level 1's near-pair rule changes, level 3's default must follow.
  const bem::BodyNonlinearOptions defaults{};
  const test::NearRule r = test::level1_near_rule();
  CHECK(defaults.near_adaptive == r.adaptive);
  if (r.adaptive) {
    CHECK(defaults.near_resolution == r.resolution);
    CHECK(defaults.near_adaptive_threshold == r.threshold);
  }
  // And the adaptive rule changes the waterline pairs (it is not a no-op on this mesh).
  const geometry::WigleyHull hull;
  const geometry::PanelMesh mesh = geometry::panelise_wetted(hull, {8, 3});
  bem::BodyNonlinearOptions centroid;
  centroid.dt = 0.4;
  centroid.steps = 2;
  bem::BodyNonlinearOptions adaptive = centroid;
  adaptive.near_adaptive = true;
  adaptive.near_adaptive_threshold = 0.0;
  bem::BodyNonlinearSolver a(centroid), b(adaptive);
  Eigen::VectorXd ma, mb;
  for (int m = 0; m <= 2; ++m) {
    a.set_surface(mesh);
    b.set_surface(mesh);
    const Eigen::VectorXd v = body_condition(a.panels(), m, 0.4);
    ma = a.step(v).memory;
    mb = b.step(v).memory;
  }
  INFO("adaptive near pairs against the centroid rule: " << relative(mb, ma));
  CHECK(relative(mb, ma) > 1e-3);
  CHECK(b.kernel_evaluations() > a.kernel_evaluations());
}

TEST_CASE("Level 3 refuses a past-surface history over its budget as a resource limit, counted per array",
          "[bem][level3]") {
  // 48 panels at zero speed: per step 48 × (4 + 15) doubles = 7296 bytes (the points and strengths,
  // then each panel's density, corners, near-pair distance and radius: PastSurface).
  const geometry::WigleyHull hull;
  const geometry::PanelMesh mesh = geometry::panelise_wetted(hull, {8, 3});
  REQUIRE(mesh.panel_count() == 48);
  bem::BodyNonlinearOptions o;
  o.dt = 0.4;
  o.steps = 10;
  o.memory_budget_bytes = 3 * 7296;  // three surfaces fit, the fourth does not
  bem::BodyNonlinearSolver solver(o);
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(48, 0.1);
  for (int m = 0; m < 3; ++m) {
    solver.set_surface(mesh);
    CHECK_NOTHROW(solver.step(v));
  }
  solver.set_surface(mesh);
  CHECK_THROWS_AS(solver.step(v), ResourceError);  // exit status 9, as the estimate before the run
  // One byte less and the third surface is already over: the count is exact, 15 doubles a panel.
  o.memory_budget_bytes = 3 * 7296 - 1;
  bem::BodyNonlinearSolver tight(o);
  for (int m = 0; m < 2; ++m) {
    tight.set_surface(mesh);
    CHECK_NOTHROW(tight.step(v));
  }
  tight.set_surface(mesh);
  CHECK_THROWS_WITH(tight.step(v), Catch::Contains("over the budget of") && Catch::Contains("at step 2"));
}

TEST_CASE("rankine_potential_at: the Rankine system's P sigma at the collocation points; the mirror pairs change it only by rounding",
          "[bem][level3]") {
  // The carried Rankine part of φ (eq. 12 with G0): at the mesh's own collocation points it is the
  // influence matrix's P σ; at the points of another symmetric surface the mirrored evaluation (one
  // point of each pair) agrees with every point evaluated; at asymmetric points it is that evaluation.
  const bem::BemPanels panels = posed_wigley(0.3, 0.015);
  const bem::RankineSystem sys = bem::assemble_rankine(panels);
  Eigen::VectorXd sigma(panels.size());
  for (Index j = 0; j < panels.size(); ++j) sigma[j] = std::sin(0.7 * static_cast<double>(j)) + 0.1 * panels.collocation(j, 0);
  const Eigen::VectorXd own = bem::rankine_potential_at(panels.mesh, sigma, panels.collocation);
  const Eigen::VectorXd expected = sys.potential * sigma;
  CHECK((own - expected).cwiseAbs().maxCoeff() <= 1e-12 * expected.cwiseAbs().maxCoeff());
  const bem::BemPanels other = posed_wigley(-0.2, -0.01);
  const Eigen::VectorXd all = bem::rankine_potential_at(panels.mesh, sigma, other.collocation, false);
  const Eigen::VectorXd paired = bem::rankine_potential_at(panels.mesh, sigma, other.collocation, true);
  INFO("mirrored against every point: " << (all - paired).cwiseAbs().maxCoeff() / all.cwiseAbs().maxCoeff());
  CHECK((all - paired).cwiseAbs().maxCoeff() <= 1e-13 * all.cwiseAbs().maxCoeff());
  CHECK(all != paired);  // the image sums are formed in another order: not the same evaluation
  Points rolled = other.collocation;
  rolled.col(1).array() += 0.05 * rolled.col(2).array();  // no longer symmetric
  CHECK(bem::rankine_potential_at(panels.mesh, sigma, rolled, true) == bem::rankine_potential_at(panels.mesh, sigma, rolled, false));
}

TEST_CASE("assemble_rankine with the mirror symmetry: the same matrices to rounding, the same LU; asymmetric panels unchanged",
          "[bem][level3]") {
  // The image's column is the panel's own at the image rows, A(i′, j′) = A(i, j); the potential, the
  // normal-derivative and the x-gradient matrices all agree with every column asked for.
  const bem::BemPanels sym = posed_wigley(0.3, 0.015);
  const green::PanelGreenFunction& g0 = green::builtin_green_function();
  const bem::RankineSystem all = bem::assemble_rankine(sym, g0, false);
  const bem::RankineSystem paired = bem::assemble_rankine(sym, g0, true);
  const auto rel = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
  };
  INFO("potential " << rel(paired.potential, all.potential) << ", normal derivative "
                    << rel(paired.normal_derivative, all.normal_derivative) << ", x-gradient "
                    << rel(paired.gradient_x, all.gradient_x));
  CHECK(rel(paired.potential, all.potential) <= 1e-13);
  CHECK(rel(paired.normal_derivative, all.normal_derivative) <= 1e-13);
  CHECK(rel(paired.gradient_x, all.gradient_x) <= 1e-13);
  CHECK(rel(paired.gradient_y, all.gradient_y) <= 1e-13);  // the image's ∂/∂y with its sign changed
  CHECK(rel(paired.gradient_z, all.gradient_z) <= 1e-13);
  // n · (D_x, D_y, D_z) is the normal-derivative matrix A, the self jump ½ included.
  Eigen::MatrixXd normal = all.gradient_x;
  for (Index i = 0; i < sym.size(); ++i) {
    normal.row(i) = sym.normals(i, 0) * all.gradient_x.row(i) + sym.normals(i, 1) * all.gradient_y.row(i) +
                    sym.normals(i, 2) * all.gradient_z.row(i);
  }
  CHECK(rel(normal, all.normal_derivative) <= 1e-13);
  CHECK(paired.potential != all.potential);  // the image columns were filled, not asked for
  const Eigen::VectorXd v = sym.normals.col(2);
  CHECK(rel(paired.solve(v, Eigen::MatrixXd()), all.solve(v, Eigen::MatrixXd())) <= 1e-12);
  const bem::BemPanels heeled = posed_wigley(0.3, 0.015, 0.05);  // not symmetric, every column asked for
  CHECK(bem::assemble_rankine(heeled, g0, true).normal_derivative == bem::assemble_rankine(heeled, g0, false).normal_derivative);
}

TEST_CASE("potential_at: step()'s φ at the collocation points of moving re-panelised meshes at speed, both near-pair "
          "rules, with and without the reference far history; continuous across the surface",
          "[bem][level3]") {
  static const green::TransientKernelTable table;
  const double dt = 0.4, speed = 6.26;  // Fn 0.2 for L = 100 m: the waterline sources too
  const int steps = 12;
  const bem::BemPanels rest = posed_wigley(0.0, 0.0);
  for (const bool adaptive : {false, true}) {
    for (const bool tabulated : {false, true}) {
      for (const double t_ref : {std::numeric_limits<double>::infinity(), 1.2}) {
        bem::BodyNonlinearOptions o;
        o.dt = dt;
        o.steps = steps;
        o.speed = speed;
        o.near_adaptive = adaptive;
        o.kernel_table = tabulated ? &table : nullptr;  // the table: step() takes the mirror pairs
        o.reference_lag = t_ref;                        // beyond 3 steps: carried from the mean surface
        bem::BodyNonlinearSolver solver(o);
        solver.set_reference_surface(rest.mesh);
        double worst = 0.0, scale = 0.0;
        for (int m = 0; m <= steps; ++m) {
          solver.set_surface(posed_wigley(0.3 * std::sin(0.8 * m * dt), 0.01 * std::cos(0.6 * m * dt)).mesh);
          const Eigen::VectorXd v = body_condition(solver.panels(), m, dt);
          const bem::StepPotential sp = solver.step(v);
          const Eigen::VectorXd phi = sp.impulsive + sp.memory;
          const Eigen::VectorXd at = solver.potential_at(solver.panels().collocation, solver.panels().normals);
          worst = std::max(worst, (at - phi).cwiseAbs().maxCoeff());
          scale = std::max(scale, phi.cwiseAbs().maxCoeff());
        }
        INFO("adaptive " << adaptive << ", table " << tabulated << ", T_ref " << t_ref << " s: largest |potential_at − φ| "
                         << worst << " of " << scale);
        CHECK(worst <= 1e-11 * scale);
      }
    }
  }

  // Continuity: the sources' φ is continuous across the panels, so points just inside and just outside
  // a panel centre agree, memory sums included.
  bem::BodyNonlinearOptions o;
  o.dt = dt;
  o.steps = steps;
  o.speed = speed;
  o.kernel_table = &table;
  bem::BodyNonlinearSolver solver(o);
  for (int m = 0; m <= 6; ++m) {
    solver.set_surface(posed_wigley(0.3 * std::sin(0.8 * m * dt), 0.01 * std::cos(0.6 * m * dt)).mesh);
    solver.step(body_condition(solver.panels(), m, dt));
  }
  const bem::BemPanels& p = solver.panels();
  Index i = 0;  // the panel where |φ| is largest
  solver.potential_at(p.collocation, p.normals).cwiseAbs().maxCoeff(&i);
  Points pair(2, 3), pair_normals(2, 3);
  const double eps = 1e-6;
  pair.row(0) = p.collocation.row(i) + eps * p.normals.row(i);
  pair.row(1) = p.collocation.row(i) - eps * p.normals.row(i);
  pair_normals.row(0) = p.normals.row(i);
  pair_normals.row(1) = p.normals.row(i);
  const Eigen::VectorXd across = solver.potential_at(pair, pair_normals);
  const double centre = solver.potential_at(p.collocation.row(i), p.normals.row(i))[0];
  INFO("φ at ±1e-6 m of panel " << i << ": " << across[0] << ", " << across[1] << " (centre " << centre << ")");
  CHECK(std::abs(across[0] - across[1]) <= 1e-4 * std::abs(centre));
  CHECK(std::abs(centre) > 1.0);
}
