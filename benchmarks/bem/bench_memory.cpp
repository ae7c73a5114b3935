// SPDX-License-Identifier: Apache-2.0
// The memory (convolution) sum of the level-1 transient solver (issue 4, Performance):
//  (a) the history convolution's effective FLOP rate (MemoryConvolution over a whole record,
//      blocked and plain) against Eigen's matrix–matrix product of the same precision and the
//      same shape (one coefficient matrix against one block of strengths), in the same run;
//  (b) per-step cost and memory of TransientSolver against panel count N and history length M,
//      with the cache (plain and blocked sums) and without it (re-computing every coefficient);
//  (c) informational whole run: Wigley hull, ~400 wetted panels, Fn 0.2, 1000 steps.
// Times are wall-clock (manual timing), so the rates count both OpenMP threads.
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/transient_table.hpp>

using namespace seakeep;
using Clock = std::chrono::steady_clock;

namespace {

const green::TransientKernelTable& table() {
  static const green::TransientKernelTable t;
  return t;
}

/// The Wigley hull of Singh & Sen (2007) eq. (22) with about `panels` wetted panels (2·l·g, l:g = 4:1 … 2:1).
geometry::PanelMesh wigley(int panels) {
  const geometry::WigleyHull hull;
  geometry::PanelisationOptions opt;
  switch (panels) {
    case 200: opt = {20, 5}; break;
    case 400: opt = {20, 10}; break;
    case 800: opt = {40, 10}; break;
    case 1600: opt = {40, 20}; break;
    default: opt = {panels / 20, 10}; break;
  }
  return geometry::panelise_wetted(hull, opt);
}

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// ---------------------------------------------------------------------------------------------
// (a) FLOP rate of the history convolution against Eigen's GEMM.

/// A filled history (all lags computed with the tabulated kernel), kept across benchmarks of
/// the same panels, steps and precision so that only the sums are timed.
struct FilledHistory {
  bem::BemPanels panels;
  std::unique_ptr<bem::ConvolutionHistory> history;
};

FilledHistory& filled(int n, int steps, bool single) {
  static std::map<std::tuple<int, int, bool>, std::unique_ptr<FilledHistory>> cache;
  auto& slot = cache[{n, steps, single}];
  if (!slot) {
    cache.clear();  // one at a time: they take hundreds of MB
    auto& fresh = cache[{n, steps, single}];
    fresh = std::make_unique<FilledHistory>();
    fresh->panels = bem::prepare_panels(wigley(n));
    bem::HistoryOptions opt;
    opt.dt = 0.25;
    opt.steps = steps;
    opt.kernel_table = &table();
    opt.storage = single ? bem::CoefficientStorage::single_precision : bem::CoefficientStorage::double_precision;
    fresh->history = std::make_unique<bem::ConvolutionHistory>(fresh->panels, opt);
    fresh->history->prefill(steps);
    return *fresh;
  }
  return *slot;
}

/// One whole record of memory sums (steps + 1 steps, one right-hand side): arg 0 panels, arg 1
/// steps, arg 2 block size (1: plain), arg 3 single precision.
void BM_history_convolution(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int steps = static_cast<int>(state.range(1));
  const int block = static_cast<int>(state.range(2));
  const bool single = state.range(3) != 0;
  FilledHistory& f = filled(n, steps, single);
  const Index ns = f.panels.source_count();
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::MatrixXd sigma = Eigen::MatrixXd::NullaryExpr(ns, steps + 1, [&]() { return normal(rng); });
  double flops = 0.0;
  for (int m = 1; m <= steps; ++m) flops += 2.0 * m * static_cast<double>(f.panels.size() + ns) * static_cast<double>(ns);
  for (auto _ : state) {
    bem::MemoryConvolution memory(*f.history, 1, block);
    const auto t0 = Clock::now();
    double check = 0.0;
    for (int m = 0; m <= steps; ++m) {
      check += memory.sums().normal(0, 0);
      memory.push(sigma.col(m), 0.25);
    }
    state.SetIterationTime(seconds(t0, Clock::now()));
    benchmark::DoNotOptimize(check);
  }
  state.counters["GFLOPs"] = benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["Gflop"] = flops * 1e-9;  // per iteration: divide by the CPU time for the CPU rate
  state.counters["panels"] = static_cast<double>(f.panels.size());
  state.counters["cache_MiB"] = static_cast<double>(f.history->bytes_required()) / 1048576.0;
}

/// Eigen's product of the same precision and shape as one far-part product: (N × N) · (N × B),
/// accumulated (C += A B); arg 0 panels (the real count of that mesh), arg 1 B, arg 2 single.
template <typename Scalar>
void gemm_run(benchmark::State& state, Index rows, Index depth, Index cols) {
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Mat a = Mat::Random(rows, depth), b = Mat::Random(depth, cols);
  Mat c = Mat::Zero(rows, cols);
  for (auto _ : state) {
    const auto t0 = Clock::now();
    c.noalias() += a * b;
    state.SetIterationTime(seconds(t0, Clock::now()));
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  state.counters["GFLOPs"] =
      benchmark::Counter(2.0 * static_cast<double>(rows * depth * cols) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["Gflop"] = 2.0 * static_cast<double>(rows * depth * cols) * 1e-9;
}

void BM_eigen_gemm(benchmark::State& state) {
  const Index n = bem::prepare_panels(wigley(static_cast<int>(state.range(0)))).size();
  const Index cols = state.range(1) == 0 ? n : state.range(1);  // 0: square
  if (state.range(2) != 0) {
    gemm_run<float>(state, n, n, cols);
  } else {
    gemm_run<double>(state, n, n, cols);
  }
}

BENCHMARK(BM_eigen_gemm)->ArgNames({"N", "B", "single"})
    ->Args({400, 8, 0})->Args({400, 16, 0})->Args({400, 32, 0})->Args({400, 64, 0})->Args({400, 0, 0})
    ->Args({400, 8, 1})->Args({400, 16, 1})->Args({400, 32, 1})->Args({400, 64, 1})->Args({400, 0, 1})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(0.3);
BENCHMARK(BM_history_convolution)->ArgNames({"N", "steps", "B", "single"})
    ->Args({400, 256, 1, 0})->Args({400, 256, 8, 0})->Args({400, 256, 16, 0})->Args({400, 256, 32, 0})->Args({400, 256, 64, 0})
    ->Args({400, 256, 1, 1})->Args({400, 256, 8, 1})->Args({400, 256, 16, 1})->Args({400, 256, 32, 1})->Args({400, 256, 64, 1})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// ---------------------------------------------------------------------------------------------
// (b) Per-step cost and memory of the solver against N and M.

/// Mean wall time of the steps M … M+B−1 (one block, so the blocked far part is counted once per
/// B steps as in a run) after M untimed steps: arg 0 panels, arg 1 M, arg 2 block size (1: plain).
void BM_solver_step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int history = static_cast<int>(state.range(1));
  const int block = static_cast<int>(state.range(2));
  constexpr int timed = 32;
  const geometry::PanelMesh mesh = wigley(n);
  bem::HistoryOptions opt;
  opt.dt = 0.25;
  opt.steps = history + timed - 1;
  opt.kernel_table = &table();
  opt.block_size = block;
  opt.memory_budget_bytes = std::size_t{12} << 30;
  for (auto _ : state) {
    bem::TransientSolver solver(mesh, opt);
    solver.prefill_history(opt.steps);  // time the sums, not the coefficients
    const Eigen::VectorXd vn = solver.panels().normals.col(2);
    for (int m = 0; m < history; ++m) (void)solver.step(std::cos(0.1 * m) * vn);
    const auto t0 = Clock::now();
    for (int m = history; m < history + timed; ++m) benchmark::DoNotOptimize(solver.step(std::cos(0.1 * m) * vn).sigma.data());
    state.SetIterationTime(seconds(t0, Clock::now()) / timed);
    state.counters["panels"] = static_cast<double>(solver.panels().size());
    state.counters["cache_MiB"] = static_cast<double>(solver.history().bytes_required()) / 1048576.0;
  }
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

/// The memory sum of one step of the re-compute solver (no cache: every one of the M lags is
/// evaluated again, then used once): arg 0 panels, arg 1 M.
void BM_recompute_step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int history = static_cast<int>(state.range(1));
  const bem::BemPanels panels = bem::prepare_panels(wigley(n));
  bem::HistoryOptions opt;
  opt.dt = 0.25;
  opt.steps = history;
  opt.kernel_table = &table();
  opt.block_size = 1;
  opt.cache = false;
  bem::ConvolutionHistory h(panels, opt);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Ones(panels.source_count());
  for (auto _ : state) {
    bem::MemoryConvolution memory(h, 1);
    for (int m = 0; m < history; ++m) memory.push(sigma, 0.25);
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(memory.sums().normal.data());
    state.SetIterationTime(seconds(t0, Clock::now()));
  }
  state.counters["panels"] = static_cast<double>(panels.size());
  state.counters["cache_MiB"] = static_cast<double>(h.bytes_required()) / 1048576.0;
}

BENCHMARK(BM_solver_step)->ArgNames({"N", "M", "B"})
    ->Args({200, 64, 1})->Args({200, 64, 32})->Args({400, 64, 1})->Args({400, 64, 32})
    ->Args({800, 64, 1})->Args({800, 64, 32})->Args({1600, 64, 1})->Args({1600, 64, 32})
    ->Args({400, 32, 1})->Args({400, 32, 32})->Args({400, 128, 1})->Args({400, 128, 32})
    ->Args({400, 256, 1})->Args({400, 256, 32})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_recompute_step)->ArgNames({"N", "M"})
    ->Args({200, 64})->Args({400, 64})->Args({800, 64})->Args({400, 32})->Args({400, 128})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// ---------------------------------------------------------------------------------------------
// (c) Whole run, informational: Wigley, ~400 wetted panels, Fn 0.2, 1000 steps, forced heave.

void BM_whole_run(benchmark::State& state) {
  const int block = static_cast<int>(state.range(0));
  const bool single = state.range(1) != 0;
  const geometry::PanelMesh mesh = wigley(400);
  bem::HistoryOptions opt;
  opt.dt = 0.05;
  opt.steps = 1000;
  opt.speed = 0.2 * std::sqrt(9.81 * 100.0);
  opt.kernel_table = &table();
  opt.block_size = block;
  opt.storage = single ? bem::CoefficientStorage::single_precision : bem::CoefficientStorage::double_precision;
  opt.memory_budget_bytes = std::size_t{6} << 30;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    bem::TransientSolver solver(mesh, opt);
    const Eigen::VectorXd heave = solver.panels().normals.col(2);
    const Eigen::VectorXd steady = opt.speed * solver.panels().normals.col(0);
    double check = 0.0;
    for (int m = 0; m <= opt.steps; ++m) check += solver.step(steady + std::sin(0.8 * m * opt.dt) * heave).memory[0];
    state.SetIterationTime(seconds(t0, Clock::now()));
    benchmark::DoNotOptimize(check);
    state.counters["panels"] = static_cast<double>(solver.panels().size());
    state.counters["cache_MiB"] = static_cast<double>(solver.history().bytes_required()) / 1048576.0;
  }
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

BENCHMARK(BM_whole_run)->ArgNames({"B", "single"})->Args({32, 0})->Args({32, 1})->Args({1, 0})
    ->UseManualTime()->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
