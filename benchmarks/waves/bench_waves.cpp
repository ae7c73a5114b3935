// SPDX-License-Identifier: Apache-2.0
// The irregular sea's component sums per field point (Singh & Sen 2007 Figs. 16-18's sea: ITTC
// H_s 5 m, T1 8 s, 200 components, head seas): IrregularSea::elevation and ::evaluate (libmvec's
// cos, sin and exp four at a time where the CPU has AVX2, lib/waves/linear_field.cpp) against the
// same η sum with the C library's scalar cos, measured in the same run. Level 2 asks for η at every
// vertex and waterline crossing of the Froude–Krylov mesh and for the pressure at every wet panel.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include <seakeep/core/constants.hpp>
#include <seakeep/waves/irregular_sea.hpp>
#include <seakeep/waves/spectrum.hpp>

namespace {

using seakeep::Vec3;
using seakeep::waves::IrregularSea;

const IrregularSea& sea() {
  static const IrregularSea s = [] {
    seakeep::waves::IrregularSeaOptions o;
    o.components = 200;
    o.seed = 2007;
    o.wave.heading = seakeep::pi;
    return IrregularSea(seakeep::waves::IttcSpectrum(5.0, 8.0), o);
  }();
  return s;
}

/// Field points along a 100 m hull, 0-6 m deep, and their times.
std::vector<Vec3> points() {
  std::vector<Vec3> p;
  for (int i = 0; i < 256; ++i) p.emplace_back(-50.0 + 0.39 * i, 0.5 * std::sin(0.3 * i), -6.0 + 0.02 * i);
  return p;
}

void BM_elevation_scalar_baseline(benchmark::State& state) {
  const auto& s = sea();
  const auto p = points();
  const double ch = std::cos(s.heading()), sh = std::sin(s.heading());
  double t = 100.0;
  for (auto _ : state) {
    for (const Vec3& x : p) {
      const double xi = x.x() * ch + x.y() * sh;
      double eta = 0.0;
      for (const auto& c : s.components()) eta += c.amplitude * std::cos(c.wavenumber * xi - c.angular_frequency * t + c.phase);
      benchmark::DoNotOptimize(eta);
    }
    t += 0.1;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(p.size()));
}
BENCHMARK(BM_elevation_scalar_baseline);

void BM_elevation(benchmark::State& state) {
  const auto& s = sea();
  const auto p = points();
  double t = 100.0;
  for (auto _ : state) {
    for (const Vec3& x : p) benchmark::DoNotOptimize(s.elevation(x.x(), x.y(), t));
    t += 0.1;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(p.size()));
}
BENCHMARK(BM_elevation);

void BM_evaluate(benchmark::State& state) {
  const auto& s = sea();
  const auto p = points();
  double t = 100.0;
  for (auto _ : state) {
    for (const Vec3& x : p) benchmark::DoNotOptimize(s.evaluate(x, t).dynamic_pressure);
    t += 0.1;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(p.size()));
}
BENCHMARK(BM_evaluate);

}  // namespace

BENCHMARK_MAIN();
