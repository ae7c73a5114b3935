// SPDX-License-Identifier: Apache-2.0
// The Rankine influence-matrix assembly (bem::assemble_rankine) through the block Green-function
// interface (green/panel_green_function.hpp, one virtual call per block of N field points × 16
// source panels) against the per-pair loop with the inline kernels that it replaced, on the Wigley
// hull, the LU factorisation included in both. Run:
//   build/benchmarks/bem/bench_assembly --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/rankine.hpp>

using namespace seakeep;

namespace {

bem::BemPanels wigley_panels(int length_panels, int girth_panels) {
  return bem::prepare_panels(geometry::panelise_wetted(geometry::WigleyHull(), {length_panels, girth_panels}));
}

/// The former assembler: per pair, the kernels inlined (tests/bem/test_green_block.cpp checks that
/// the block path gives the same matrices bit for bit).
double per_pair_assembly(const bem::BemPanels& panels) {
  const Index n = panels.size(), nl = panels.lid_size(), ns = n + nl;
  Eigen::MatrixXd potential(n, ns), normal(ns, ns), gradient_x(n, ns);
  const Eigen::VectorXd lid_scale = (1.0 / panels.lid_areas.array().sqrt()).matrix();
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
#pragma omp parallel for schedule(dynamic, 8)
  for (Index j = 0; j < ns; ++j) {
    const geometry::PanelMesh& sm = j >= n ? panels.lid_mesh : panels.mesh;
    const Index js = j >= n ? j - n : j;
    Vec3 corners[4];
    const int k = sm.corner_count(js);
    for (int c = 0; c < k; ++c) corners[c] = sm.corner(js, c);
    for (Index i = 0; i < ns; ++i) {
      const Vec3 p = i >= n ? Vec3(panels.lid_collocation.row(i - n).transpose()) : Vec3(panels.collocation.row(i).transpose());
      const green::RankineInfluence direct = i == j ? green::rankine_panel_self(corners, k) : green::rankine_panel(corners, k, p);
      const green::RankineInfluence image = green::rankine_panel_image(corners, k, p);
      const double phi = -inv_4pi * (direct.potential - image.potential);
      if (i >= n) {
        normal(i, j) = lid_scale[i - n] * phi;
      } else {
        const Vec3 ni = panels.normals.row(i).transpose();
        potential(i, j) = phi;
        normal(i, j) = (i == j ? 0.5 : 0.0) - inv_4pi * (direct.gradient - image.gradient).dot(ni);
        gradient_x(i, j) = (i == j ? 0.5 * ni.x() : 0.0) - inv_4pi * (direct.gradient.x() - image.gradient.x());
      }
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(normal);
  return lu.rcond() + potential(0, 0) + gradient_x(0, 0);
}

void BM_assembly_block_interface(benchmark::State& state) {
  const bem::BemPanels panels = wigley_panels(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const bem::RankineSystem sys = bem::assemble_rankine(panels);
    benchmark::DoNotOptimize(sys.rcond);
  }
  state.counters["panels"] = static_cast<double>(panels.size());
}

void BM_assembly_per_pair(benchmark::State& state) {
  const bem::BemPanels panels = wigley_panels(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(per_pair_assembly(panels));
  state.counters["panels"] = static_cast<double>(panels.size());
}

}  // namespace

BENCHMARK(BM_assembly_block_interface)->Args({30, 12})->Args({44, 23})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_assembly_per_pair)->Args({30, 12})->Args({44, 23})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
