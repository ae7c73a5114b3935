// SPDX-License-Identifier: Apache-2.0
// Accuracy of the tabulated transient kernel (TransientKernelTable) against the multiprecision
// reference table, the live reference and the accurate evaluator, on dense grids that include
// μ ∈ {0, 1e-4, 1e-3}, β up to 60 and every patch boundary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <seakeep/green/transient.hpp>
#include <seakeep/green/transient_table.hpp>

#include "transient_reference.hpp"

namespace {

using seakeep::green::TransientKernel;
using seakeep::green::TransientKernelTable;

using seakeep::green::reference::scaled_error;
using seakeep::green::reference::worst_scaled_error;

// One table for the whole test file (≈ 0.5–1 s to build); the library itself keeps no static state.
const TransientKernelTable& table() {
  static const TransientKernelTable t;
  return t;
}

using Row = seakeep::green::reference::ReferenceRow;
using seakeep::green::reference::read_reference_rows;

}  // namespace

TEST_CASE("transient table: build cost, size and build error", "[green][transient][table]") {
  const auto t0 = std::chrono::steady_clock::now();
  const TransientKernelTable fresh;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO("build " << seconds << " s, " << fresh.near_patches() << " near + " << fresh.far_patches()
                << " far patches, " << static_cast<double>(fresh.memory_bytes()) / 1e6 << " MB, build error " << fresh.build_error());
  CHECK(fresh.memory_bytes() < 50u * 1000u * 1000u);
  CHECK(fresh.build_error() < 1e-6);
  CHECK(seconds < 10.0);  // ≈ 0.5–1 s in Release; generous for Debug and sanitizer builds
  // Two tables are independent objects with identical contents.
  const TransientKernel a = fresh.kernel(0.01, 17.3), b = table().kernel(0.01, 17.3);
  CHECK(a.F == b.F);
  CHECK(a.F_Z == b.F_Z);
}

TEST_CASE("transient table meets 1e-6*max(1,|value|) on the multiprecision reference table", "[green][transient][table]") {
  const std::vector<Row> rows = read_reference_rows();
  REQUIRE(rows.size() > 3000);
  double worst = 0.0;
  Row worst_row{};
  for (const Row& r : rows) {
    const double e = worst_scaled_error(table().kernel(r.mu, r.beta), r.ref);
    if (e > worst) {
      worst = e;
      worst_row = r;
    }
  }
  INFO("worst scaled error " << worst << " at mu = " << worst_row.mu << ", beta = " << worst_row.beta);
  CHECK(worst <= 1e-6);
  CHECK(worst <= 6e-7);  // regression guard on the measured worst case (benchmarks/README.md)
}

TEST_CASE("transient table agrees with the accurate evaluator on a dense grid with the patch boundaries", "[green][transient][table]") {
  // The accurate evaluator is itself within 1.8e-7 of the reference (test_transient.cpp), so the
  // table–evaluator difference bounds the table error to within that.
  std::vector<double> mus = {0.0, 1e-4, 1e-3, 0.002, 0.005, 0.0091, 0.02, 0.047, 0.1, 0.23, 0.5, 0.77, 0.9, 0.99, 0.999, 1.0};
  for (int k = 1; k < 16; ++k) mus.push_back(k / 16.0);                        // coarse μ patch edges
  for (int k = 1; k < 8; ++k) mus.push_back(k / 256.0);                        // finest μ edges near 0
  std::vector<double> betas;
  for (int i = 1; i <= 6000; ++i) betas.push_back(0.01 * i);                   // β = 0.01 … 60
  for (int k = 1; k <= 50; ++k) betas.push_back(std::sqrt(4.0 * 0.5 * k));     // near strip edges λ = k/2
  for (int k = 1; k <= 16; ++k) betas.push_back(2.0 / std::sqrt(k * 0.04 / 16.0));  // far strip edges in w
  for (double b : {9.2499, 9.25, 9.2501, 9.9999, 10.0, 10.0001}) betas.push_back(b);  // evaluator and table switches
  double worst = 0.0, worst_mu = 0.0, worst_beta = 0.0;
  for (double mu : mus) {
    for (double beta : betas) {
      if (beta > 60.0) continue;
      const double e = worst_scaled_error(table().kernel(mu, beta), seakeep::green::transient_kernel(mu, beta));
      if (e > worst) {
        worst = e;
        worst_mu = mu;
        worst_beta = beta;
      }
    }
  }
  INFO("worst scaled difference " << worst << " at mu = " << worst_mu << ", beta = " << worst_beta);
  CHECK(worst <= 1e-6);
}

TEST_CASE("transient table at random points against the live multiprecision reference", "[green][transient][table]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> umu(0.0, 1.0), ubeta(0.0, 30.0);
  double worst = 0.0;
  for (int i = 0; i < 120; ++i) {
    const double mu = i % 3 == 0 ? 0.01 * umu(rng) : umu(rng);  // a third in the waterline region
    const double beta = ubeta(rng);
    worst = std::max(worst, worst_scaled_error(table().kernel(mu, beta),
                                               seakeep::green::reference::series_multiprecision(mu, beta)));
  }
  INFO("worst scaled error " << worst);
  CHECK(worst <= 1e-6);
}

TEST_CASE("transient table beyond beta = 60: finite, and close to the accurate evaluator", "[green][transient][table]") {
  for (double beta : {80.0, 150.0, 300.0}) {
    for (double mu : {0.0, 1e-4, 0.01, 0.5}) {
      const TransientKernel a = table().kernel(mu, beta), r = seakeep::green::transient_kernel(mu, beta);
      INFO("mu = " << mu << ", beta = " << beta);
      // The tabulated amplitudes are accurate to ≈ 1e-12; F_R, F_Z grow like λ^{3/2} at μ = 0.
      CHECK(worst_scaled_error(a, r) <= 1e-6 * std::max(1.0, std::pow(beta / 60.0, 3)));
    }
  }
  for (double beta : {1e3, 1e5, 1e7}) {
    for (double mu : {0.0, 1e-6, 0.5, 1.0}) {
      const TransientKernel k = table().kernel(mu, beta);
      CHECK(std::isfinite(k.H));
      CHECK(std::isfinite(k.F));
      CHECK(std::isfinite(k.F_R));
      CHECK(std::isfinite(k.F_Z));
    }
  }
  CHECK(table().kernel(1.0, 1e3).F == Approx(-4e-9 - 48e-15).epsilon(1e-9));
}

TEST_CASE("transient table: dimensional wrapper matches the exact transient_green", "[green][transient][table]") {
  using seakeep::green::transient_green;
  const double g = 9.81;
  struct P {
    double R, Z, t;
  };
  for (const P& p : {P{2.0, -1.0, 0.8}, P{2.0, -0.3, 2.0}, P{5.0, -0.5, 7.0}, P{10.0, -0.01, 15.0},
                     P{0.5, -3.0, 4.0}, P{40.0, -0.02, 30.0}, P{0.0, -2.0, 3.0}}) {
    const auto e = transient_green(p.R, p.Z, p.t, g);
    const auto a = transient_green(table(), p.R, p.Z, p.t, g);
    const auto b = table().evaluate(p.R, p.Z, p.t, g);
    INFO("R = " << p.R << ", Z = " << p.Z << ", t = " << p.t);
    CHECK(a.Gf == b.Gf);
    CHECK(a.dGft_dZ == b.dGft_dZ);
    const double r0 = std::hypot(p.R, p.Z);
    // Scale of each quantity per unit non-dimensional value (so the kernel tolerance carries over).
    const double sg = 2.0 * std::sqrt(g / (r0 * r0 * r0));
    CHECK(std::fabs(a.Gf - e.Gf) <= 1e-6 * std::max(2.0 / r0, std::fabs(e.Gf)));
    CHECK(std::fabs(a.Gf_t - e.Gf_t) <= 1e-6 * std::max(sg, std::fabs(e.Gf_t)));
    CHECK(std::fabs(a.dGft_dR - e.dGft_dR) <= 1e-6 * std::max(sg / r0, std::fabs(e.dGft_dR)));
    CHECK(std::fabs(a.dGft_dZ - e.dGft_dZ) <= 1e-6 * std::max(sg / r0, std::fabs(e.dGft_dZ)));
  }
  const auto z = table().evaluate(3.0, -1.0, 0.0, g);
  CHECK(z.Gf == 0.0);
  CHECK(z.Gf_t == 0.0);
}

TEST_CASE("fast exp and sincos used by the table", "[green][transient][table]") {
  for (double x = 0.0; x < 2e6; x = x * 1.37 + 0.013) {
    double s, c;
    seakeep::green::detail::fast_sincos(x, s, c);
    CHECK(std::fabs(s - std::sin(x)) <= 2e-15 + 2e-16 * x);
    CHECK(std::fabs(c - std::cos(x)) <= 2e-15 + 2e-16 * x);
  }
  for (double x = 0.0; x > -700.0; x = x * 1.21 - 0.017) {
    CHECK(std::fabs(seakeep::green::detail::fast_exp(x) / std::exp(x) - 1.0) <= 1e-14);
  }
  CHECK(seakeep::green::detail::fast_exp(-800.0) == 0.0);
}

TEST_CASE("transient table: the batch memory evaluation gives evaluate_memory bit for bit", "[green][transient][table]") {
  // evaluate_memory_batch (the level-3 memory sums' inner loop) reorders evaluate_memory's work
  // across points, not its operations per point: the same numbers, in the near table, the far table
  // with and without its oscillatory part, at the waterline and deep, at R = Z = 0, for non-finite
  // arguments and at t ≤ 0, in batches that are not multiples of the four-point width and that span
  // more than one of its 64-point passes.
  const TransientKernelTable& t = table();
  std::vector<double> R, Z;
  std::mt19937 gen(20261222);
  std::uniform_real_distribution<double> horizontal(0.0, 200.0), depth(-13.0, 0.0);
  for (int k = 0; k < 997; ++k) {
    R.push_back(horizontal(gen));
    Z.push_back(k % 7 == 0 ? -1e-4 * depth(gen) * depth(gen) : depth(gen));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const auto& [r, z] : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {0.0, -0.5}, {3.0, 0.0}, {nan, -1.0}, {2.0, nan}, {inf, -1.0}, {1e-300, -1e-300}, {5.0, -0.0}}) {
    R.insert(R.begin() + 3 * static_cast<long>(R.size() / 8), r);
    Z.insert(Z.begin() + 3 * static_cast<long>(Z.size() / 8), z);
  }
  int compared = 0, differ = 0;
  for (double lag : {-1.0, 0.0, 0.2, 1.0, 3.7, 9.0, 20.0, 41.3, 60.0, 200.0}) {
    for (std::size_t count : {R.size(), std::size_t{3}, std::size_t{65}}) {
      std::vector<double> gt(count), gr(count), gz(count);
      t.evaluate_memory_batch(R.data(), Z.data(), count, lag, seakeep::default_gravity, gt.data(), gr.data(), gz.data());
      for (std::size_t k = 0; k < count; ++k) {
        const seakeep::green::TransientGreen a = t.evaluate_memory(R[k], Z[k], lag);
        const auto same = [](double u, double v) { return u == v || (std::isnan(u) && std::isnan(v)); };
        ++compared;
        if (!same(a.Gf_t, gt[k]) || !same(a.dGft_dR, gr[k]) || !same(a.dGft_dZ, gz[k])) ++differ;
      }
    }
  }
  INFO((t.uses_avx2() ? "AVX2" : "SSE2") << " form; " << differ << " of " << compared << " differ");
  CHECK(differ == 0);
  CHECK(compared > 10000);
}
