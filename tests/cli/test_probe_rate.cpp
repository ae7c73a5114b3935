// SPDX-License-Identifier: Apache-2.0
// rw2's ∂φ/∂t at levels 3–4 (lib/cli/probe_rate.hpp): φ at one fixed field point differenced over the
// samples, against the analytic rate; and `seakeep run` at level 3 with the bow out of the water.
#include <algorithm>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <seakeep/core/state_archive.hpp>

#include "cli_files.hpp"
#include "probe_rate.hpp"

TEST_CASE("ProbeRate: BDF2 of the field point's potential over equal samples, a backward difference over unequal ones",
          "[cli][probe]") {
  const double omega = 1.0, dt = 0.05, amplitude = 3.0;
  const auto phi = [&](double t) { return amplitude * std::sin(omega * t); };
  const auto exact = [&](double t) { return amplitude * omega * std::cos(omega * t); };
  seakeep::cli::ProbeRate rate;
  seakeep::cli::ProbeRate restored;
  double worst = 0.0;
  for (int n = 0; n <= 60; ++n) {
    const double t = n * dt;
    const double got = rate.update(phi(t), t, -7.0);
    if (n == 0) CHECK(got == -7.0);  // the fallback until a second sample exists
    if (n == 1) CHECK(got == Approx((phi(t) - phi(0.0)) / dt).epsilon(1e-14));
    if (n >= 2) worst = std::max(worst, std::abs(got - exact(t)));
    if (n == 30) {  // a checkpoint: the restored estimator continues bit for bit
      seakeep::StateWriter w;
      rate.save(w);
      const std::string bytes = w.bytes();
      seakeep::StateReader r(bytes, "probe-rate test");
      restored.restore(r);
      CHECK(r.at_end());
    }
    if (n > 30) CHECK(restored.update(phi(t), t, 0.0) == got);
  }
  // BDF2's truncation: at most the third time derivative's size times dt²/3.
  const double bdf2 = amplitude * omega * omega * omega * dt * dt / 3.0;
  INFO("worst rate error " << worst << " (BDF2 bound " << bdf2 << ")");
  CHECK(worst <= 1.01 * bdf2);
  CHECK(worst > 0.1 * bdf2);  // second order, not exact: the estimator is a difference

  // After a step of another length: the backward difference over the last one.
  const double t = 3.0 + 0.02;
  CHECK(rate.update(phi(t), t, 0.0) == Approx((phi(t) - phi(3.0)) / 0.02).epsilon(1e-12));
}

namespace {

/// The columns t, rw1, rw2, rw3 of a timeseries.csv.
struct Relative {
  std::vector<double> t, rw1, rw2, rw3;
};

Relative relative_columns(const std::string& csv) {
  auto c = seakeep::cli_test::read_columns(csv, {"t", "rw1", "rw2", "rw3"});
  return {std::move(c[0]), std::move(c[1]), std::move(c[2]), std::move(c[3])};
}

/// timeseries.csv of fig06 at `level` with the overrides (a scratch folder per group and level), and
/// its summary.json into `summary` when given.
std::string fig06_series(const std::string& group, int level, std::vector<std::string> overrides,
                         std::string* summary = nullptr) {
  const auto dir = seakeep::cli_test::scratch(group, "level" + std::to_string(level));
  overrides.push_back("level=" + std::to_string(level));
  const int status = seakeep::cli_test::run_cli("fig06_wigley_fn020_wl12_ka008.toml", overrides, dir);
  INFO(seakeep::cli_test::slurp(dir / "stderr.txt"));
  REQUIRE(status == 0);
  if (summary != nullptr) *summary = seakeep::cli_test::read_text(dir / "run" / "summary.json");
  return seakeep::cli_test::read_text(dir / "run" / "timeseries.csv");
}

/// summary.json's "disturbance_point": [x, y, z].
std::vector<double> disturbance_point(const std::string& summary) {
  std::smatch m;
  const std::regex key("\"disturbance_point\": \\[([^,]+), ([^,]+), ([^\\]]+)\\]");
  REQUIRE(std::regex_search(summary, m, key));
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

}  // namespace

TEST_CASE("seakeep run at level 3: rw2 stays of level 1's size while the bow is out of the water", "[cli][probe][heavy]") {
  // fig06 (Wigley, Fn 0.2, λ/L 1.2, kA 0.08) on 8 × 3 panels a side, Δt 0.3 s, 45 s: the FP keel leaves
  // the water in part of every encounter period. rw2 at level 3 comes from φ at the fixed point by
  // eq. (12); the local fit of the panels' φ used before extrapolated from the foremost wetted panels
  // there and gave |rw2| to 14 m against level 1's 1.7 m (docs/validation.md, "rw2 at a field point").
  const std::vector<std::string> overrides = {"hull.panels_length=8", "hull.panels_girth=3", "time.dt=0.3",
                                              "time.duration=45", "output.transient=0",
                                              "'hull.near_pairs=\"centroid\"'"};
  const Relative by_level[2] = {relative_columns(fig06_series("probe", 1, overrides)),
                                relative_columns(fig06_series("probe", 3, overrides))};
  const double draft = 6.25;  // the Wigley's (METHOD.md §9); the probe sits at the FP keel
  double level1 = 0.0, wet = 0.0, dry = 0.0;
  int dry_samples = 0;
  for (std::size_t i = 0; i < by_level[0].t.size(); ++i) {
    if (by_level[0].t[i] >= 20.0) level1 = std::max(level1, std::abs(by_level[0].rw2[i]));
  }
  const Relative& r = by_level[1];
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 20.0) continue;
    const bool out = r.rw1[i] - r.rw3[i] > draft;  // the rigid relative motion lifts the keel above the wave
    (out ? dry : wet) = std::max(out ? dry : wet, std::abs(r.rw2[i]));
    dry_samples += out ? 1 : 0;
  }
  INFO("largest |rw2| from 20 s: level 1 " << level1 << " m; level 3 keel wet " << wet << " m, keel out " << dry
                                           << " m (" << dry_samples << " samples)");
  CHECK(dry_samples >= 10);
  CHECK(level1 > 0.5);
  CHECK(dry <= level1);      // measured 0.66 against 1.71 m (the fit: 14.1 m)
  CHECK(wet <= 2.0 * level1);  // measured 2.76 m at the re-entries, where the hull passes the point (the fit: 7.3 m)
}

TEST_CASE("seakeep run at level 3: rw2's and rvel2's means at speed, the steady bow wave, are level 1's", "[cli][probe][heavy]") {
  // fig06 at vanishing steepness (kA 0.001) on 16 × 4 panels a side, Δt 0.3 s, 30 s: the hull barely
  // moves, so the steady disturbance at the probe is level 1's at both levels. rw2 = −(1/g) ∂φ/∂t in
  // the earth frame (eq. 26) holds it as the −U ∂φ/∂x of a point fixed in the ship frame, taken at
  // level 3 on the fluid side of the mean hull (docs/validation.md, "rw2 at a field point").
  const std::vector<std::string> overrides = {"hull.panels_length=16", "hull.panels_girth=4", "time.dt=0.3",
                                              "time.duration=30", "wave.steepness=0.001", "output.transient=12",
                                              "'hull.near_pairs=\"centroid\"'"};
  double mean[2] = {0.0, 0.0}, vertical[2] = {0.0, 0.0};
  std::vector<double> point[2];
  for (int k = 0; k < 2; ++k) {
    std::string summary;
    const auto c = seakeep::cli_test::read_columns(fig06_series("probe_mean", k == 0 ? 1 : 3, overrides, &summary),
                                                   {"t", "rw2", "rvel2"});
    point[k] = disturbance_point(summary);
    int n = 0;
    for (std::size_t i = 0; i < c[0].size(); ++i) {
      if (c[0][i] < 12.0) continue;
      mean[k] += c[1][i];
      vertical[k] += c[2][i];
      ++n;
    }
    mean[k] /= n;
    vertical[k] /= n;
  }
  INFO("mean rw2 over 12-30 s: level 1 " << mean[0] << " m, level 3 " << mean[1] << " m; mean rvel2 "
                                         << vertical[0] << " and " << vertical[1] << " m/s");
  CHECK(mean[0] > 0.3);  // the steady bow wave, far above the wave's own 0.02 m
  // Measured +0.07 %; without the −U ∂φ/∂x term level 3's mean is 0.001 m, and with the difference
  // across the source sheet (the point on the hull) it was 26 % low on a 60 s run.
  CHECK(std::abs(mean[1] - mean[0]) <= 0.02 * mean[0]);
  // rvel2 = V_D = ∂φ/∂z at the point (the paper's): the steady flow's upwelling at the bow, 0.67 m/s
  // (0.11 U), from the level-1 solver's field history and from level 3's eq. (12) at the point
  // (measured +0.66 %). The ship-frame rate of rw2 (seakeep's rvel2 before) has a mean of about 0.
  CHECK(vertical[0] > 0.3);
  CHECK(std::abs(vertical[1] - vertical[0]) <= 0.02 * vertical[0]);
  // summary.json says where: the same point at both levels, beside the bow's top panel of 16 × 4 (a
  // station of L/16 = 6.25 m aft of the FP, the top girth row; measured (46.86, 0.67, −0.79) m; on 8 × 3 it
  // is at x = 43.6 m).
  INFO("disturbance point " << point[0][0] << ", " << point[0][1] << ", " << point[0][2] << " m");
  CHECK(point[0] == point[1]);
  CHECK(point[0][0] > 50.0 - 6.25);
  CHECK(point[0][0] < 50.0);
  CHECK(point[0][2] < 0.0);
  CHECK(point[0][2] > -6.25 / 4.0);
  CHECK(std::abs(point[0][1]) < 1.0);
}
