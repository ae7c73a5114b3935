// SPDX-License-Identifier: Apache-2.0
// The blocked memory (convolution) sum against the plain one: the TransientSolver at zero and at
// forward speed, with and without the interior lid, block sizes that divide the run and that do
// not; MemoryConvolution with several right-hand sides against a hand-written loop over the
// history's matrices; the re-compute (uncached) history; single-precision storage and its error.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/transient_table.hpp>

using namespace seakeep;

namespace {

/// The tabulated kernel (5× faster than the exact one; the comparisons do not depend on it).
const green::TransientKernelTable* table() {
  static const green::TransientKernelTable t;
  return &t;
}

/// max |a − b| / max |b|.
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  const double scale = b.cwiseAbs().maxCoeff();
  REQUIRE(scale > 0.0);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

struct Run {
  std::vector<Eigen::VectorXd> sigma, memory, lid_sigma, gradient_x;
};

/// A transient run with the normal velocity of a heave–pitch motion started impulsively and then
/// oscillating (every step's σ differs, so every lag is exercised).
Run run(const geometry::PanelMesh& mesh, bem::HistoryOptions opt) {
  bem::TransientSolver solver(mesh, opt);
  const auto& normals = solver.panels().normals;
  const auto& points = solver.panels().collocation;
  const Eigen::VectorXd heave = normals.col(2);
  const Eigen::VectorXd pitch = (points.col(2).array() * normals.col(0).array() -
                                 points.col(0).array() * normals.col(2).array()).matrix();
  Run out;
  for (int m = 0; m <= opt.steps; ++m) {
    const double t = m * opt.dt;
    Eigen::VectorXd vn = std::cos(1.3 * t) * heave + 0.3 * std::sin(0.7 * t) * pitch;
    if (opt.speed != 0.0) vn += opt.speed * normals.col(0);
    const bem::StepPotential p = solver.step(vn);
    out.sigma.push_back(p.sigma);
    out.memory.push_back(p.memory);
    out.lid_sigma.push_back(p.lid_sigma);
    out.gradient_x.push_back(p.gradient_x);
  }
  return out;
}

/// Worst relative difference over the run, each quantity against its largest value over the run.
double worst(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  REQUIRE(a.size() == b.size());
  if (a.empty() || a[0].size() == 0) return 0.0;
  double scale = 0.0, diff = 0.0;
  for (std::size_t m = 0; m < a.size(); ++m) {
    scale = std::max(scale, b[m].cwiseAbs().maxCoeff());
    diff = std::max(diff, (a[m] - b[m]).cwiseAbs().maxCoeff());
  }
  REQUIRE(scale > 0.0);
  return diff / scale;
}

double worst_of_run(const Run& a, const Run& b) {
  return std::max({worst(a.sigma, b.sigma), worst(a.memory, b.memory), worst(a.lid_sigma, b.lid_sigma),
                   worst(a.gradient_x, b.gradient_x)});
}

geometry::PanelMesh hemisphere() { return geometry::panelise_wetted(geometry::Hemisphere(1.0), {12, 6}); }

geometry::PanelMesh wigley() { return geometry::panelise_wetted(geometry::WigleyHull(), {12, 4}); }

}  // namespace

TEST_CASE("Blocked memory sum: the transient solver at zero speed equals the plain sum", "[bem][blocked][heavy]") {
  const bool lid = GENERATE(false, true);
  bem::HistoryOptions opt;
  opt.kernel_table = table();
  opt.dt = 0.2;
  opt.steps = 24;
  opt.lid.enabled = lid;
  opt.block_size = 1;
  const Run plain = run(hemisphere(), opt);
  for (int block : {4, 7, 32}) {  // 25 steps: unevenly for 4 and 7; one block longer than the run
    opt.block_size = block;
    const Run blocked = run(hemisphere(), opt);
    INFO("lid " << lid << ", block " << block << ": worst relative difference " << worst_of_run(blocked, plain));
    CHECK(worst_of_run(blocked, plain) <= 1e-12);
    // The memory part is not negligible next to σ: the comparison tests the sum.
    CHECK(blocked.memory.back().cwiseAbs().maxCoeff() > 1e-3 * plain.memory.back().cwiseAbs().maxCoeff() + 0.0);
    CHECK(plain.memory.back().cwiseAbs().maxCoeff() > 0.0);
  }
}

TEST_CASE("Blocked memory sum: the transient solver at forward speed equals the plain sum", "[bem][blocked][speed][heavy]") {
  const bool lid = GENERATE(false, true);
  bem::HistoryOptions opt;
  opt.kernel_table = table();
  opt.dt = 0.5;
  opt.steps = 24;
  opt.speed = 0.2 * std::sqrt(9.81 * 100.0);  // Fn 0.2 on the 100 m Wigley hull
  opt.lid.enabled = lid;
  opt.block_size = 1;
  const Run plain = run(wigley(), opt);
  REQUIRE(plain.gradient_x[5].size() > 0);
  for (int block : {5, 8}) {
    opt.block_size = block;
    const Run blocked = run(wigley(), opt);
    INFO("lid " << lid << ", block " << block << ": worst relative difference " << worst_of_run(blocked, plain));
    CHECK(worst_of_run(blocked, plain) <= 1e-12);
  }
}

TEST_CASE("Blocked memory sum: several right-hand sides against a hand-written loop", "[bem][blocked][heavy]") {
  const bool cache = GENERATE(true, false);
  const bem::BemPanels panels = bem::prepare_panels(wigley());
  bem::HistoryOptions opt;
  opt.kernel_table = table();
  opt.dt = 0.5;
  opt.steps = 20;
  opt.speed = 3.0;
  opt.block_size = 6;
  opt.cache = cache;
  bem::ConvolutionHistory history(panels, opt);
  bem::HistoryOptions cached = opt;
  cached.cache = true;
  bem::ConvolutionHistory reference_history(panels, cached);
  bem::MemoryConvolution memory(history, 3);
  const Index ns = panels.source_count();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::MatrixXd> sigma;
  std::vector<double> weight;
  double worst_rel = 0.0;
  for (int m = 0; m <= opt.steps; ++m) {
    const bem::MemorySums& s = memory.sums();
    REQUIRE(memory.size() == m);
    Eigen::MatrixXd n = Eigen::MatrixXd::Zero(panels.size(), 3), p = Eigen::MatrixXd::Zero(ns, 3),
                    x = Eigen::MatrixXd::Zero(panels.size(), 3);
    for (int j = 0; j < m; ++j) {
      n += weight[static_cast<std::size_t>(j)] * reference_history.normal(m - j) * sigma[static_cast<std::size_t>(j)];
      p += weight[static_cast<std::size_t>(j)] * reference_history.potential(m - j) * sigma[static_cast<std::size_t>(j)];
      x += weight[static_cast<std::size_t>(j)] * reference_history.gradient_x(m - j) * sigma[static_cast<std::size_t>(j)];
    }
    if (m == 0) {
      CHECK(s.normal.isZero(0.0));
      CHECK(s.potential.isZero(0.0));
    } else {
      worst_rel = std::max({worst_rel, relative(s.normal, n), relative(s.potential, p), relative(s.gradient_x, x)});
    }
    sigma.emplace_back(Eigen::MatrixXd::NullaryExpr(ns, 3, [&]() { return normal(rng); }));
    weight.push_back(m == 0 ? 0.25 : 0.5 + 0.1 * m);
    memory.push(sigma.back(), weight.back());
  }
  INFO("cache " << cache << ": worst relative difference " << worst_rel);
  CHECK(worst_rel <= 1e-12);
  CHECK(worst_rel > 0.0);  // a different summation order: equal to rounding, not bit for bit
  if (!cache) {
    // Re-compute keeps one lag: the blocked far part evaluates each lag once per block, the
    // shorter lags per step; still more than the cached history's one evaluation per lag.
    CHECK(history.bytes_required() * static_cast<std::size_t>(opt.steps) == reference_history.bytes_required());
    CHECK(history.kernel_evaluations() > static_cast<std::size_t>(opt.steps) * static_cast<std::size_t>(ns * ns));
  }
  CHECK_THROWS_AS(memory.push(sigma.back(), 1.0), Error);  // beyond the history length
}

TEST_CASE("Blocked memory sum: the re-compute history gives the cached results", "[bem][blocked][heavy]") {
  bem::HistoryOptions opt;
  opt.kernel_table = table();
  opt.dt = 0.2;
  opt.steps = 20;
  opt.lid.enabled = true;
  opt.block_size = 8;
  const Run cached = run(hemisphere(), opt);
  opt.cache = false;
  const Run recomputed = run(hemisphere(), opt);
  INFO("worst relative difference " << worst_of_run(recomputed, cached));
  CHECK(worst_of_run(recomputed, cached) <= 1e-12);
}

TEST_CASE("Single-precision coefficient storage: memory halved, error within its stated bound", "[bem][blocked][float][heavy]") {
  const bool moving = GENERATE(false, true);
  bem::HistoryOptions opt;
  opt.kernel_table = table();
  opt.dt = moving ? 0.5 : 0.2;
  opt.steps = 30;
  opt.speed = moving ? 0.2 * std::sqrt(9.81 * 100.0) : 0.0;
  opt.block_size = 8;
  const geometry::PanelMesh mesh = moving ? wigley() : hemisphere();
  const Run exact = run(mesh, opt);
  const bem::BemPanels panels = bem::prepare_panels(mesh);
  const std::size_t bytes_double = bem::ConvolutionHistory(panels, opt).bytes_required();
  opt.storage = bem::CoefficientStorage::single_precision;
  CHECK(bem::ConvolutionHistory(panels, opt).bytes_required() * 2 == bytes_double);
  const Run single = run(mesh, opt);
  const double err = worst_of_run(single, exact);
  INFO("moving " << moving << ": single-precision storage, worst relative difference over the run " << err);
  // Stated bound (convolution_history.hpp, CoefficientStorage): ≲ 1e-6 of the run's largest value.
  CHECK(err <= 1e-6);
  CHECK(err >= 1e-10);  // it is single precision: not the double result
  // The double accessors widen the stored floats.
  bem::ConvolutionHistory history(panels, opt);
  const Eigen::MatrixXf& stored = history.coefficients_single(bem::MemoryKind::normal, 3);
  CHECK((history.normal(3) - stored.cast<double>()).cwiseAbs().maxCoeff() == 0.0);
  CHECK_THROWS_AS(history.coefficients(bem::MemoryKind::normal, 3), Error);
}

TEST_CASE("Blocked memory sum: bad block size is refused", "[bem][blocked]") {
  const bem::BemPanels panels = bem::prepare_panels(hemisphere());
  bem::HistoryOptions opt;
  opt.kernel_table = table();
  opt.dt = 0.2;
  opt.steps = 10;
  opt.block_size = 0;
  CHECK_THROWS_AS(bem::ConvolutionHistory(panels, opt), Error);
}
