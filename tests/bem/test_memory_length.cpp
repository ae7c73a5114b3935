// SPDX-License-Identifier: Apache-2.0
// The level-3 memory length T_mem (bem::BodyNonlinearOptions::memory_length, issue 6 "Cost"): the
// memory sums drop the past surfaces older than T_mem. On a Wigley hull (Singh & Sen 2007 eq. 22)
// in a prescribed heave-pitch oscillation at the encounter frequency of the fig06 case, re-meshed
// below z = 0 at every step: at forward speed (Fn 0.2) the first harmonics of the heave and pitch
// integrals of φ with T_mem approach the direct computation's as T_mem grows and stay within the
// stated (measured) tolerance; at T_mem ≥ the run length the results are the direct computation's to
// 1e-12; bad values are refused naming the value. The far-history coarsening (far_history_lag,
// far_history_stride; the same issue) keeps every past surface's quadrature weight, takes the middle
// step of each block, is the direct computation bit for bit when off, and on the same prescribed
// motion changes the harmonics far less than the truncation it replaces. Also: the table's memory
// evaluation (the exact speed-up of the same issue) gives evaluate()'s numbers bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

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
  Eigen::VectorXd sway;          ///< Σ φ n_y a per step (the part of φ odd in y)
  /// Σ ∂φ/∂y a and Σ ∂φ/∂z a per step (StepPotential::gradient; the first vanishes on symmetric flow)
  Eigen::VectorXd gradient_y, gradient_z;
  /// The largest |n·∇φ − v_n| of the run over the largest |v_n| (the body condition, which the
  /// gradient must meet to rounding: A's body rows are n·(D_x, D_y, D_z) and the memory sum's ∂/∂n
  /// is n · its gradient)
  double normal_residual = 0.0;
  std::size_t evaluations = 0;
};

/// Prescribed heave ζ = 0.3 sin ωt [m] and pitch θ = 0.02 sin(ωt + 1) [rad] (bow down positive,
/// about the midship waterline), ω = 1.045 rad/s: the encounter frequency of λ/L 1.2 at Fn 0.2.
/// far_lag, stride: the far-history coarsening (+∞: off); reference_lag: the far history on the
/// mean wetted surface (+∞: off); scale: a factor on the pose's amplitudes, not on the velocities of
/// the body condition (0: the hull held at rest with the oscillation's velocities on it); steady: the
/// body condition also carries the stream U n_x (the steady flow past the hull at speed); mirror:
/// BodyNonlinearOptions::mirror_symmetry; roll: a roll amplitude [rad] (in phase with the heave),
/// which makes the wetted surfaces asymmetric; sway: a sway velocity amplitude [m/s] in the body
/// condition only (asymmetric sources on symmetric surfaces).
Run run(double speed, double memory_length, int steps, double dt,
        double far_lag = std::numeric_limits<double>::infinity(), int stride = 3,
        double reference_lag = std::numeric_limits<double>::infinity(), double scale = 1.0, bool steady = false,
        bool mirror = true, double roll = 0.0, double sway = 0.0) {
  const geometry::WigleyHull hull;
  bem::BodyNonlinearOptions o;
  o.dt = dt;
  o.steps = steps;
  o.speed = speed;
  o.kernel_table = &table();
  o.memory_length = memory_length;
  o.far_history_lag = far_lag;
  o.far_history_stride = stride;
  o.reference_lag = reference_lag;
  o.mirror_symmetry = mirror;
  bem::BodyNonlinearSolver solver(o);
  solver.set_reference_surface(geometry::panelise_below(hull, geometry::calm_water(), Pose{}, {8, 2}));
  constexpr double omega = 1.045;
  Run out;
  out.heave.resize(steps + 1);
  out.pitch.resize(steps + 1);
  out.sway.resize(steps + 1);
  out.gradient_y.resize(steps + 1);
  out.gradient_z.resize(steps + 1);
  for (int m = 0; m <= steps; ++m) {
    const double t = m * dt;
    // The pose scaled, the body condition not: at scale 0 the oscillation's velocities on the hull at rest.
    const double zeta = scale * 0.3 * std::sin(omega * t), zeta_t = 0.3 * omega * std::cos(omega * t);
    const double theta = scale * 0.02 * std::sin(omega * t + 1.0), theta_t = 0.02 * omega * std::cos(omega * t + 1.0);
    Pose pose;
    pose.rotation = Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix() *
                    Eigen::AngleAxisd(roll * std::sin(omega * t), Vec3::UnitX()).toRotationMatrix();
    pose.translation = Vec3(0.0, 0.0, zeta);
    solver.set_surface(geometry::panelise_below(hull, geometry::calm_water(), pose, {8, 2}));
    const bem::BemPanels& p = solver.panels();
    Eigen::VectorXd vn(p.size());
    for (Index i = 0; i < p.size(); ++i) {
      const Vec3 x = p.collocation.row(i).transpose() - pose.translation;
      const Vec3 v = Vec3(0.0, sway * std::cos(omega * t), zeta_t) + Vec3(0.0, theta_t, 0.0).cross(x);
      vn[i] = v.dot(p.normals.row(i).transpose()) + (steady ? speed * p.normals(i, 0) : 0.0);
    }
    const bem::StepPotential s = solver.step(vn);
    const Eigen::VectorXd phi = s.impulsive + s.memory;
    double h = 0.0, q = 0.0, y = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
      const double a = p.areas[i], x = p.collocation(i, 0), z = p.collocation(i, 2);
      h += phi[i] * p.normals(i, 2) * a;
      y += phi[i] * p.normals(i, 1) * a;
      q += phi[i] * (z * p.normals(i, 0) - x * p.normals(i, 2)) * a;
    }
    out.heave[m] = h;
    out.pitch[m] = q;
    out.sway[m] = y;
    out.gradient_y[m] = (s.gradient.col(1).array() * p.areas.array()).sum();
    out.gradient_z[m] = (s.gradient.col(2).array() * p.areas.array()).sum();
    const Eigen::VectorXd normal = (s.gradient.array() * p.normals.array()).rowwise().sum().matrix();
    out.normal_residual = std::max(out.normal_residual, (normal - vn).cwiseAbs().maxCoeff() / vn.cwiseAbs().maxCoeff());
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

/// The prescribed motion at Fn 0.2 (L = 100 m: U = 6.264 m/s), Δt 0.4 s, 60 steps (24 s, four
/// periods), with the direct sums, and the larger change of the two first harmonics of another run.
struct Fn02Reference {
  static constexpr double dt = 0.4, speed = 6.264;
  static constexpr int steps = 60;
  Run direct = run(speed, std::numeric_limits<double>::infinity(), steps, dt);
  double h0 = first_harmonic(direct.heave, dt), p0 = first_harmonic(direct.pitch, dt);
  /// The same motion with a memory length and a far-history coarsening.
  [[nodiscard]] Run with(double memory_length, double far_lag = std::numeric_limits<double>::infinity(), int stride = 3) const {
    return run(speed, memory_length, steps, dt, far_lag, stride);
  }
  [[nodiscard]] double change(const Run& r) const {
    return std::max(std::fabs(first_harmonic(r.heave, dt) / h0 - 1.0), std::fabs(first_harmonic(r.pitch, dt) / p0 - 1.0));
  }
};

/// Options of a short level-3 run (Δt 0.2 s, 10 steps) for the refusal checks.
bem::BodyNonlinearOptions short_run() {
  bem::BodyNonlinearOptions o;
  o.dt = 0.2;
  o.steps = 10;
  return o;
}

}  // namespace

TEST_CASE("Level-3 memory length: converges to the direct sums at Fn 0.2, within its tolerance, exact at the whole record",
          "[bem][level3][heavy]") {
  const Fn02Reference ref;
  const Run& direct = ref.direct;

  // T_mem at or beyond the record: the direct computation to 1e-12 (the same kernels).
  for (double t_mem : {ref.steps * ref.dt, 1e3}) {
    const Run same = ref.with(t_mem);
    CHECK(same.evaluations == direct.evaluations);
    CHECK((same.heave - direct.heave).cwiseAbs().maxCoeff() <= 1e-12 * direct.heave.cwiseAbs().maxCoeff());
    CHECK((same.pitch - direct.pitch).cwiseAbs().maxCoeff() <= 1e-12 * direct.pitch.cwiseAbs().maxCoeff());
  }
  // Truncated: fewer kernels, and the error of the larger of the two harmonic changes shrinks as
  // T_mem grows (a truncation that did nothing, or the wrong past surfaces, would fail this).
  const Run one = ref.with(ref.dt), t8 = ref.with(8.0), t16 = ref.with(16.0);
  const double e1 = ref.change(one), e8 = ref.change(t8), e16 = ref.change(t16);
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

TEST_CASE("Far-history coarsening: the memory terms keep every step's weight and take each block's middle step",
          "[bem][level3]") {
  bem::BodyNonlinearOptions o;
  o.dt = 0.2;
  o.steps = 400;
  const double inf = std::numeric_limits<double>::infinity();
  const auto weight = [](int m) { return m == 0 ? 0.5 : 1.0; };  // trapezoidal, in units of Δt
  for (const double t_mem : {inf, 30.0}) {
    for (const double t_far : {inf, 0.6, 5.0, 10.0}) {
      for (const int stride : {1, 3, 5, 9}) {
        for (const int M : {0, 1, 2, 7, 26, 50, 51, 52, 53, 54, 55, 120, 400}) {
          o.memory_length = t_mem;
          o.far_history_lag = t_far;
          o.far_history_stride = stride;
          const auto terms = bem::memory_terms(o, M);
          INFO("T_mem " << t_mem << ", T_far " << t_far << ", stride " << stride << ", M " << M);
          const int first = t_mem >= M * o.dt ? 0 : M - static_cast<int>(std::lround(t_mem / o.dt));
          const int direct = t_far >= M * o.dt || stride == 1 ? M - first : static_cast<int>(std::lround(t_far / o.dt));
          const int blocks = std::max(0, M - first - direct) / stride;
          double direct_weight = 0.0, weight_sum = 0.0;
          for (int m = first; m < M; ++m) direct_weight += weight(m);
          int previous = first - 1;
          bool ascending = true, young_direct = true, blocks_even = true;
          for (std::size_t t = 0; t < terms.size(); ++t) {
            const auto [m, factor] = terms[t];
            ascending = ascending && m > previous && m >= first && m < M;
            // Blocks: middle steps a stride apart from the oldest block's middle on.
            if (static_cast<int>(t) < blocks) blocks_even = blocks_even && m == first + static_cast<int>(t) * stride + stride / 2;
            // Step by step past the three junction steps: weight 1.
            if (static_cast<int>(t) >= blocks + 3) young_direct = young_direct && factor == 1.0;
            weight_sum += factor * weight(m);
            previous = m;
          }
          CHECK(ascending);
          CHECK(blocks_even);
          CHECK(young_direct);
          CHECK(weight_sum == Approx(direct_weight).margin(1e-12));  // the whole history's weight kept
          CHECK(static_cast<int>(terms.size()) == (M - first) - blocks * (stride - 1));  // one term a block
          if (t_far >= M * o.dt || stride == 1) {
            CHECK(static_cast<int>(terms.size()) == M - first);
            bool ones = true;
            for (const auto& term : terms) ones = ones && term.second == 1.0;
            CHECK(ones);
          }
        }
      }
    }
  }
  // T_far 1 s (5 steps), stride 3, M = 22: 17 far steps m = 0…16, blocks m = 0–2, 3–5, 6–8, 9–11,
  // 12–14 by m = 1, 4, 7, 10, 13 (the first with the half weight of m = 0 folded in: 2.5), then
  // m = 15…21 step by step, the three at the junction (m = 15, 16, 17) weighted 1 − 2c, 1 + 3c, 1 − c
  // with c = (3² − 1)/24 = 1/3 (the Euler–Maclaurin correction of the junction).
  o.memory_length = inf;
  o.far_history_lag = 1.0;
  o.far_history_stride = 3;
  const auto terms = bem::memory_terms(o, 22);
  const double c = 1.0 / 3.0;
  const std::vector<std::pair<int, double>> expected{{1, 2.5},          {4, 3.0},          {7, 3.0},    {10, 3.0},
                                                     {13, 3.0},         {15, 1.0 - 2 * c}, {16, 1 + 3 * c}, {17, 1 - c},
                                                     {18, 1.0},         {19, 1.0},         {20, 1.0},   {21, 1.0}};
  REQUIRE(terms.size() == expected.size());
  for (std::size_t t = 0; t < terms.size(); ++t) {
    CHECK(terms[t].first == expected[t].first);
    CHECK(terms[t].second == Approx(expected[t].second).margin(1e-15));
  }
}

TEST_CASE("Far-history coarsening at Fn 0.2: off is the direct computation bit for bit; on, far closer than the truncation",
          "[bem][level3][heavy]") {
  const Fn02Reference ref;
  const Run& direct = ref.direct;
  const double inf = std::numeric_limits<double>::infinity();
  // Off (T_far beyond the record, or stride 1): the same kernels and the same numbers.
  for (const auto& [t_far, stride] : {std::pair<double, int>{ref.steps * ref.dt, 3}, {1e3, 5}, {2.0, 1}}) {
    const Run same = ref.with(inf, t_far, stride);
    CHECK(same.evaluations == direct.evaluations);
    CHECK(same.heave == direct.heave);
    CHECK(same.pitch == direct.pitch);
  }
  // Coarsened beyond 8 s: fewer kernels, and an error far below that of dropping the same history
  // (T_mem 8 s), growing with the stride (the midpoint rule's error ∝ stride²).
  const Run truncated = ref.with(8.0);
  const Run s3 = ref.with(inf, 8.0, 3), s5 = ref.with(inf, 8.0, 5);
  const double e_truncated = ref.change(truncated), e3 = ref.change(s3), e5 = ref.change(s5);
  INFO("largest change of the heave and pitch first harmonics: T_mem 8 s " << e_truncated << "; T_far 8 s, stride 3 "
                                                                        << e3 << ", stride 5 " << e5);
  CHECK(s3.evaluations < direct.evaluations);
  CHECK(s5.evaluations < s3.evaluations);
  CHECK(e3 < e5);
  // Measured (2026-12-21): T_mem 8 s 0.182; stride 3 0.00085, stride 5 0.0029 (without the junction's
  // Euler–Maclaurin correction 0.0098 and 0.022). The bound for an approximation is 0.5 %.
  CHECK(e3 < 0.05 * e_truncated);
  CHECK(e3 <= 0.005);
}

TEST_CASE("Far-history coarsening: a lag below three steps or NaN and an even, zero or too large stride are refused, naming them",
          "[bem][level3]") {
  bem::BodyNonlinearOptions o = short_run();
  for (const auto& [lag, named] : {std::pair<double, const char*>{-1.0, "T_far = -1 s"}, {0.0, "T_far = 0 s"},
                                   {0.5, "T_far = 0.5 s"}, {std::numeric_limits<double>::quiet_NaN(), "T_far = nan s"}}) {
    o.far_history_lag = lag;
    CHECK_THROWS_WITH(bem::BodyNonlinearSolver(o), Catch::Contains(named) && Catch::Contains("at least three steps, 3 dt = 0.6 s"));
  }
  o.far_history_lag = 4.0;
  for (const int stride : {0, 2, 4, -3, 101}) {
    o.far_history_stride = stride;
    CHECK_THROWS_WITH(bem::BodyNonlinearSolver(o), Catch::Contains(fmt::format("stride {} must be an odd number", stride)));
  }
  o.far_history_stride = 99;
  CHECK_NOTHROW(bem::BodyNonlinearSolver(o));
  o.far_history_lag = 0.6;
  o.far_history_stride = 1;
  CHECK_NOTHROW(bem::BodyNonlinearSolver(o));
}

TEST_CASE("Level-3 memory length: a value below one step or NaN is refused, naming it", "[bem][level3]") {
  bem::BodyNonlinearOptions o = short_run();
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

TEST_CASE("Reference far history: on the hull at rest it gives the direct sums to rounding; beyond the record, bit for bit",
          "[bem][level3]") {
  // The hull held at rest (scale 0) at Fn 0.2 with the steady stream and the oscillation's velocities
  // in its body condition: every wetted surface is the reference surface, so moving the sources
  // there changes nothing and only the order of the sums differs.
  const double inf = std::numeric_limits<double>::infinity();
  constexpr int steps = 30;
  constexpr double dt = 0.4, speed = 6.264;
  const Run direct = run(speed, inf, steps, dt, inf, 3, inf, 0.0, true);
  const Run ref = run(speed, inf, steps, dt, inf, 3, 2.0, 0.0, true);
  const double scale_h = direct.heave.cwiseAbs().maxCoeff(), scale_p = direct.pitch.cwiseAbs().maxCoeff();
  INFO("largest differences: heave " << (direct.heave - ref.heave).cwiseAbs().maxCoeff() / scale_h << ", pitch "
                                     << (direct.pitch - ref.pitch).cwiseAbs().maxCoeff() / scale_p);
  CHECK((direct.heave - ref.heave).cwiseAbs().maxCoeff() <= 1e-9 * scale_h);
  CHECK((direct.pitch - ref.pitch).cwiseAbs().maxCoeff() <= 1e-9 * scale_p);
  CHECK(ref.evaluations < direct.evaluations / 2);
  // T_ref at or beyond the record: no reference terms, the direct sums bit for bit.
  const Run off = run(speed, inf, steps, dt, inf, 3, steps * dt, 1.0, true);
  const Run moving = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true);
  CHECK(off.heave == moving.heave);
  CHECK(off.pitch == moving.pitch);
  CHECK(off.evaluations == moving.evaluations);
}

TEST_CASE("Reference far history at Fn 0.2: its error is first order in the motion and falls as T_ref grows",
          "[bem][level3]") {
  // The prescribed heave-pitch motion of run() (8 x 2 per side, Δt 0.4 s, 24 s) with the steady
  // stream in the body condition, whose old history moved with the hull is what the reference
  // surface misses (the sources' offsets along it and normal to it are kept to first order, the
  // current points' offsets for φ only).
  constexpr double dt = 0.4, speed = 6.264;
  constexpr int steps = 60;
  const double inf = std::numeric_limits<double>::infinity();
  const auto change = [&](double scale, double t_ref, bool steady) {
    const Run direct = run(speed, inf, steps, dt, inf, 3, inf, scale, steady);
    const Run ref = run(speed, inf, steps, dt, inf, 3, t_ref, scale, steady);
    CHECK(ref.evaluations < direct.evaluations);
    return std::max(std::fabs(first_harmonic(ref.heave, dt) / first_harmonic(direct.heave, dt) - 1.0),
                    std::fabs(first_harmonic(ref.pitch, dt) / first_harmonic(direct.pitch, dt) - 1.0));
  };
  const double e4 = change(1.0, 4.0, true), e8 = change(1.0, 8.0, true), e12 = change(1.0, 12.0, true);
  const double e4_small = change(0.1, 4.0, true), e4_unsteady = change(1.0, 4.0, false);
  INFO("largest change of the heave and pitch first harmonics: T_ref 4, 8, 12 s: " << e4 << ", " << e8 << ", " << e12
       << "; T_ref 4 s at a tenth of the motion " << e4_small << ", without the steady stream " << e4_unsteady);
  // Measured (2026-12-22): 0.0192, 0.0109, 0.0036; 0.0024; 0.0011.
  CHECK(e12 < e8);
  CHECK(e8 < e4);
  CHECK(e12 <= 0.005);
  CHECK(e4_small <= 0.15 * e4);  // first order: a tenth of the motion, a tenth of the error
  CHECK(e4_unsteady <= 0.005);
}

TEST_CASE("Reference far history: a lag below one step or NaN, or no reference surface, is refused, naming it",
          "[bem][level3]") {
  for (double lag : {0.1, std::nan("")}) {
    bem::BodyNonlinearOptions o = short_run();
    o.reference_lag = lag;
    CHECK_THROWS_WITH(bem::BodyNonlinearSolver(o), Catch::Contains("reference far-history lag T_ref") &&
                                                       Catch::Contains("at least one step"));
  }
  bem::BodyNonlinearOptions o = short_run();
  o.reference_lag = 0.4;
  bem::BodyNonlinearSolver solver(o);
  solver.set_surface(geometry::panelise_wetted(geometry::WigleyHull(), {6, 2}));
  CHECK_THROWS_WITH(solver.step(Eigen::VectorXd::Ones(solver.panels().size())),
                    Catch::Contains("without a reference surface"));
}

TEST_CASE("carry_weights: the weights of carry_to_points' fits, summing to 1, reproducing linear fields", "[bem][level3]") {
  const geometry::WigleyHull hull;
  const bem::BemPanels from = bem::prepare_panels(geometry::panelise_wetted(hull, {12, 4}));
  Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.02, Vec3::UnitY()).toRotationMatrix();
  pose.translation = Vec3(0.0, 0.0, 0.3);
  const bem::BemPanels to = bem::prepare_panels(geometry::panelise_below(hull, geometry::calm_water(), pose, {11, 4}));
  Eigen::MatrixXd values = Eigen::MatrixXd::Random(from.size(), 3);
  values.col(2) = from.collocation * Vec3(0.3, -0.2, 0.7) + Eigen::VectorXd::Constant(from.size(), 2.0);  // linear
  const Eigen::MatrixXd carried = bem::carry_to_points(from.collocation, from.normals, values, to.collocation, to.normals);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> w =
      bem::carry_weights(from.collocation, from.normals, to.collocation, to.normals);
  const Eigen::MatrixXd applied = w * values;
  CHECK((applied - carried).cwiseAbs().maxCoeff() <= 1e-12 * values.cwiseAbs().maxCoeff());
  const Eigen::VectorXd sums = w * Eigen::VectorXd::Ones(from.size());
  CHECK((sums.array() - 1.0).abs().maxCoeff() <= 1e-12);
  // A linear field is reproduced in each target's tangent plane: the error is its slope along the
  // normal times the target's offset from the source surface (the hull heaved 0.3 m, pitched 0.02 rad).
  const Eigen::VectorXd exact = to.collocation * Vec3(0.3, -0.2, 0.7) + Eigen::VectorXd::Constant(to.size(), 2.0);
  CHECK((applied.col(2) - exact).cwiseAbs().maxCoeff() <= 0.8 * (0.3 + 0.02 * 50.0));
}

TEST_CASE("Mirror symmetry: a symmetric run takes half the kernels for the same sums to rounding; an asymmetric one the direct sums",
          "[bem][level3]") {
  // The prescribed heave-pitch motion at Fn 0.2 with the steady stream (8 x 2 per side, Δt 0.4 s,
  // 12 s): the wetted surfaces stay symmetric in y = 0, so each current point's image takes its
  // memory sums from the point's own kernels (BodyNonlinearOptions::mirror_symmetry).
  constexpr double dt = 0.4, speed = 6.264;
  constexpr int steps = 30;
  const double inf = std::numeric_limits<double>::infinity();
  const Run direct = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true, false);
  const Run mirrored = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true, true);
  const double scale_h = direct.heave.cwiseAbs().maxCoeff(), scale_p = direct.pitch.cwiseAbs().maxCoeff();
  const double dh = (direct.heave - mirrored.heave).cwiseAbs().maxCoeff() / scale_h;
  const double dp = (direct.pitch - mirrored.pitch).cwiseAbs().maxCoeff() / scale_p;
  INFO("relative differences: heave " << dh << ", pitch " << dp << "; kernels " << mirrored.evaluations << " of "
                                      << direct.evaluations);
  CHECK(dh <= 1e-12);
  CHECK(dp <= 1e-12);
  // Half the current points are evaluated (no collocation point lies on y = 0).
  CHECK(2 * mirrored.evaluations == direct.evaluations);
  // A sway velocity in the body condition only: the sources are odd in y on the symmetric surfaces,
  // so the images' sums must take each source's image strength; the sway sum Σ φ n_y a sees it.
  const Run swayed = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true, false, 0.0, 0.5);
  const Run swayed_mirror = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true, true, 0.0, 0.5);
  const double scale_s = swayed.sway.cwiseAbs().maxCoeff();
  INFO("sway sum: relative difference " << (swayed.sway - swayed_mirror.sway).cwiseAbs().maxCoeff() / scale_s);
  CHECK(scale_s > 0.1 * scale_h);
  CHECK(2 * swayed_mirror.evaluations == swayed.evaluations);
  CHECK((swayed.sway - swayed_mirror.sway).cwiseAbs().maxCoeff() <= 1e-12 * scale_s);
  CHECK((swayed.heave - swayed_mirror.heave).cwiseAbs().maxCoeff() <= 1e-12 * scale_h);
  // The whole gradient (the −V·∇φ of eq. 20 at levels 3–4): the images' ∂/∂y with its sign changed.
  const double scale_gy = swayed.gradient_y.cwiseAbs().maxCoeff(), scale_gz = swayed.gradient_z.cwiseAbs().maxCoeff();
  INFO("gradient sums: relative differences y " << (swayed.gradient_y - swayed_mirror.gradient_y).cwiseAbs().maxCoeff() / scale_gy
                                                << ", z " << (swayed.gradient_z - swayed_mirror.gradient_z).cwiseAbs().maxCoeff() / scale_gz
                                                << "; n·∇φ − v_n " << swayed.normal_residual << ", "
                                                << swayed_mirror.normal_residual);
  CHECK(scale_gy > 0.0);
  CHECK((swayed.gradient_y - swayed_mirror.gradient_y).cwiseAbs().maxCoeff() <= 1e-12 * scale_gy);
  CHECK((swayed.gradient_z - swayed_mirror.gradient_z).cwiseAbs().maxCoeff() <= 1e-12 * scale_gz);
  CHECK(direct.gradient_y.cwiseAbs().maxCoeff() <= 1e-12 * scale_gy);  // no sway: ∂φ/∂y odd in y
  for (const Run* r : {&direct, &mirrored, &swayed, &swayed_mirror}) CHECK(r->normal_residual <= 1e-11);
  // The same with the reference far history beyond 4 s: its coefficient rows are kept for one point
  // of each pair on the symmetric reference surface, the images' sums against the image strengths.
  const Run ref_swayed = run(speed, inf, steps, dt, inf, 3, 4.0, 1.0, true, false, 0.0, 0.5);
  const Run ref_swayed_mirror = run(speed, inf, steps, dt, inf, 3, 4.0, 1.0, true, true, 0.0, 0.5);
  INFO("reference history, sway sum: relative difference "
       << (ref_swayed.sway - ref_swayed_mirror.sway).cwiseAbs().maxCoeff() / scale_s);
  CHECK(ref_swayed_mirror.evaluations < ref_swayed.evaluations);
  CHECK((ref_swayed.sway - ref_swayed_mirror.sway).cwiseAbs().maxCoeff() <= 1e-12 * scale_s);
  CHECK((ref_swayed.heave - ref_swayed_mirror.heave).cwiseAbs().maxCoeff() <= 1e-12 * scale_h);
  CHECK((ref_swayed.gradient_y - ref_swayed_mirror.gradient_y).cwiseAbs().maxCoeff() <= 1e-12 * scale_gy);
  CHECK(ref_swayed.normal_residual <= 1e-11);
  CHECK(ref_swayed_mirror.normal_residual <= 1e-11);
  // Rolled: after the first step no surface is symmetric and every pair is evaluated (only the first
  // step's Rankine system, upright, is assembled from mirrored columns).
  const Run rolled = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true, true, 0.02);
  const Run rolled_direct = run(speed, inf, steps, dt, inf, 3, inf, 1.0, true, false, 0.02);
  CHECK(rolled.evaluations == rolled_direct.evaluations);
  CHECK((rolled.heave - rolled_direct.heave).cwiseAbs().maxCoeff() <= 1e-12 * scale_h);
  CHECK((rolled.pitch - rolled_direct.pitch).cwiseAbs().maxCoeff() <= 1e-12 * scale_p);
  CHECK((rolled.heave - direct.heave).cwiseAbs().maxCoeff() > 1e-6 * scale_h);  // the roll did change the surfaces
}
