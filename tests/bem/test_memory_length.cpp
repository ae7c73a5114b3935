// SPDX-License-Identifier: Apache-2.0
// The level-3 memory length T_mem (bem::BodyNonlinearOptions::memory_length, issue 6 "Cost"): the
// memory sums drop the past surfaces older than T_mem. On a Wigley hull (Singh & Sen 2007 eq. 22)
// in a prescribed heave-pitch oscillation at the encounter frequency of the fig06 case, re-meshed
// below z = 0 at every step: at forward speed (Fn 0.2) the first harmonics of the heave and pitch
// integrals of φ with T_mem approach the direct computation's as T_mem grows and stay within the
// stated (measured) tolerance; at T_mem ≥ the run length the results are the direct computation's to
// 1e-12; bad values are refused naming the value. Also: the table's memory evaluation (the exact
// speed-up of the same issue) gives evaluate()'s numbers bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <seakeep/bem/body_nonlinear_solver.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/transient_table.hpp>

using namespace seakeep;

namespace {

const green::TransientKernelTable& table() {
  static const green::TransientKernelTable t;
  return t;
}

struct Run {
  Eigen::VectorXd heave, pitch;  ///< Σ φ n_z a and Σ φ (z n_x − x n_z) a per step (φ = P σ + memory)
  std::size_t evaluations = 0;
};

/// Prescribed heave ζ = 0.3 sin ωt [m] and pitch θ = 0.02 sin(ωt + 1) [rad] (bow down positive,
/// about the midship waterline), ω = 1.045 rad/s: the encounter frequency of λ/L 1.2 at Fn 0.2.
Run run(double speed, double memory_length, int steps, double dt) {
  const geometry::WigleyHull hull;
  bem::BodyNonlinearOptions o;
  o.dt = dt;
  o.steps = steps;
  o.speed = speed;
  o.kernel_table = &table();
  o.memory_length = memory_length;
  bem::BodyNonlinearSolver solver(o);
  constexpr double omega = 1.045;
  Run out;
  out.heave.resize(steps + 1);
  out.pitch.resize(steps + 1);
  for (int m = 0; m <= steps; ++m) {
    const double t = m * dt;
    const double zeta = 0.3 * std::sin(omega * t), zeta_t = 0.3 * omega * std::cos(omega * t);
    const double theta = 0.02 * std::sin(omega * t + 1.0), theta_t = 0.02 * omega * std::cos(omega * t + 1.0);
    Pose pose;
    pose.rotation = Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix();
    pose.translation = Vec3(0.0, 0.0, zeta);
    solver.set_surface(geometry::panelise_below(hull, geometry::calm_water(), pose, {8, 2}));
    const bem::BemPanels& p = solver.panels();
    Eigen::VectorXd vn(p.size());
    for (Index i = 0; i < p.size(); ++i) {
      const Vec3 x = p.collocation.row(i).transpose() - pose.translation;
      const Vec3 v = Vec3(0.0, 0.0, zeta_t) + Vec3(0.0, theta_t, 0.0).cross(x);
      vn[i] = v.dot(p.normals.row(i).transpose());
    }
    const bem::StepPotential s = solver.step(vn);
    const Eigen::VectorXd phi = s.impulsive + s.memory;
    double h = 0.0, q = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
      const double a = p.areas[i], x = p.collocation(i, 0), z = p.collocation(i, 2);
      h += phi[i] * p.normals(i, 2) * a;
      q += phi[i] * (z * p.normals(i, 0) - x * p.normals(i, 2)) * a;
    }
    out.heave[m] = h;
    out.pitch[m] = q;
  }
  out.evaluations = solver.kernel_evaluations();
  return out;
}

/// First-harmonic amplitude at ω over the second half of the record (least squares on 1, cos, sin).
double first_harmonic(const Eigen::VectorXd& y, double dt) {
  const Index n = y.size(), start = n / 2;
  Eigen::MatrixXd a(n - start, 3);
  for (Index k = start; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    a.row(k - start) << 1.0, std::cos(1.045 * t), std::sin(1.045 * t);
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y.tail(n - start));
  return std::hypot(c[1], c[2]);
}

}  // namespace

TEST_CASE("Level-3 memory length: converges to the direct sums at Fn 0.2, within its tolerance, exact at the whole record",
          "[bem][level3][heavy]") {
  const double dt = 0.4, speed = 6.264;  // Fn 0.2 for L = 100 m
  const int steps = 60;                  // 24 s, four periods
  const Run direct = run(speed, std::numeric_limits<double>::infinity(), steps, dt);
  const double h0 = first_harmonic(direct.heave, dt), p0 = first_harmonic(direct.pitch, dt);
  const auto change = [&](const Run& r) {
    return std::max(std::fabs(first_harmonic(r.heave, dt) / h0 - 1.0), std::fabs(first_harmonic(r.pitch, dt) / p0 - 1.0));
  };

  // T_mem at or beyond the record: the direct computation to 1e-12 (the same kernels).
  for (double t_mem : {steps * dt, 1e3}) {
    const Run same = run(speed, t_mem, steps, dt);
    CHECK(same.evaluations == direct.evaluations);
    CHECK((same.heave - direct.heave).cwiseAbs().maxCoeff() <= 1e-12 * direct.heave.cwiseAbs().maxCoeff());
    CHECK((same.pitch - direct.pitch).cwiseAbs().maxCoeff() <= 1e-12 * direct.pitch.cwiseAbs().maxCoeff());
  }
  // Truncated: fewer kernels, and the error of the larger of the two harmonic changes shrinks as
  // T_mem grows (a truncation that did nothing, or the wrong past surfaces, would fail this).
  const Run one = run(speed, dt, steps, dt), t8 = run(speed, 8.0, steps, dt), t16 = run(speed, 16.0, steps, dt);
  const double e1 = change(one), e8 = change(t8), e16 = change(t16);
  INFO("largest change of the heave and pitch first harmonics: T_mem dt " << e1 << ", 8 s " << e8 << ", 16 s " << e16);
  CHECK(t16.evaluations < direct.evaluations);
  CHECK(t8.evaluations < t16.evaluations);
  CHECK(e1 > e8);
  CHECK(e8 > e16);
  // Measured (2026-12-13): 0.257, 0.182, 0.045 (heave in each case). The memory of this prescribed
  // motion at Fn 0.2 is long: the kernel at the shifted source falls off only like 1/lag
  // (benchmarks/README.md), so T_mem = 16 s is not yet within 0.5 %; the bound states what it gives.
  CHECK(e16 <= 0.06);
}

TEST_CASE("Level-3 memory length: a value below one step or NaN is refused, naming it", "[bem][level3]") {
  bem::BodyNonlinearOptions o;
  o.dt = 0.2;
  o.steps = 10;
  const std::pair<double, const char*> cases[] = {
      {0.1, "T_mem = 0.1 s"}, {0.0, "T_mem = 0 s"}, {-3.0, "T_mem = -3 s"},
      {std::numeric_limits<double>::quiet_NaN(), "T_mem = nan s"}};
  for (const auto& [bad, named] : cases) {
    o.memory_length = bad;
    try {
      bem::BodyNonlinearSolver s(o);
      FAIL("memory_length " << bad << " was accepted");
    } catch (const Error& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find("memory length") != std::string::npos);
      CHECK(what.find(named) != std::string::npos);
    }
  }
  o.memory_length = 0.2;
  CHECK_NOTHROW(bem::BodyNonlinearSolver(o));
}

TEST_CASE("The table's memory evaluation gives evaluate()'s Gf_t, dGft/dR, dGft/dZ bit for bit", "[bem][level3][green]") {
  // The level-3 memory sums call TransientKernelTable::evaluate_memory (no Gf; AVX2 near patches
  // where the CPU has them): an exact speed-up, so the same numbers, in the near table (β < 10),
  // the far table with and without the oscillatory part, at the waterline (Z → 0) and deep.
  const green::TransientKernelTable& t = table();
  int compared = 0, differ = 0;
  for (double R : {0.0, 0.3, 2.0, 11.0, 47.0, 150.0, 420.0}) {
    for (double Z : {-0.01, -0.4, -1.5, -6.0, -12.5}) {
      for (double lag : {0.2, 1.0, 3.7, 9.0, 20.0, 41.3, 60.0, 200.0}) {
        const green::TransientGreen a = t.evaluate(R, Z, lag), b = t.evaluate_memory(R, Z, lag);
        ++compared;
        if (a.Gf_t != b.Gf_t || a.dGft_dR != b.dGft_dR || a.dGft_dZ != b.dGft_dZ) ++differ;
      }
    }
  }
  INFO((t.uses_avx2() ? "AVX2" : "SSE2") << " near patches; " << differ << " of " << compared << " differ");
  CHECK(differ == 0);
  CHECK(t.evaluate_memory(3.0, -1.0, 0.0).Gf_t == 0.0);  // zero lag: no memory
}
