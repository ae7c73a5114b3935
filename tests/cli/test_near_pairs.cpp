// SPDX-License-Identifier: Apache-2.0
// hull.near_pairs reaches the memory coefficients of `seakeep run`: the S175 at zero speed, level 1,
// 16 × 5 panels per side (160 wetted panels), Δt 0.3 s. With the centroid rule the flared stern-counter
// waterline panel's lag-1 self coefficient is many times its panel integral and the source recursion
// diverges within seconds, which the watchdog stops (exit 4; docs/validation.md, "The S175 at zero
// speed"); with hull.near_pairs = "adaptive" the same case runs its 30 s with heave and pitch of the
// size of the wave's (A = 0.08/k = 2.23 m at λ/L 1; METHOD.md §9's fig19 case at Fn 0).
// The second case: the same at level 3 (the re-panelised hull), where the same fault shows.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_files.hpp"

using seakeep::cli_test::largest;

namespace {

/// Exit statuses of the case run with the centroid and with the adaptive near-pair rule, and their
/// timeseries.csv (the centroid run's "" when it did not finish).
struct ByRule {
  int centroid = -1;
  int adaptive = -1;
  std::string centroid_series;
  std::string adaptive_series;
};

ByRule run_by_rule(const std::string& name, const std::vector<std::string>& overrides) {
  const std::string case_name = "fig19_s175_fn0275_wl10_ka008.toml";
  ByRule r;
  const auto centroid_dir = seakeep::cli_test::scratch("near_pairs", name + "_centroid");
  auto centroid_overrides = overrides;
  centroid_overrides.push_back("'hull.near_pairs=\"centroid\"'");  // the case file takes the adaptive rule
  r.centroid = seakeep::cli_test::run_cli(case_name, centroid_overrides, centroid_dir);
  INFO("centroid rule: " << seakeep::cli_test::slurp(centroid_dir / "stderr.txt"));
  if (r.centroid == 0) r.centroid_series = seakeep::cli_test::read_text(centroid_dir / "run" / "timeseries.csv");
  auto adaptive_overrides = overrides;
  adaptive_overrides.push_back("'hull.near_pairs=\"adaptive\"'");
  const auto adaptive_dir = seakeep::cli_test::scratch("near_pairs", name + "_adaptive");
  r.adaptive = seakeep::cli_test::run_cli(case_name, adaptive_overrides, adaptive_dir);
  INFO("adaptive rule: " << seakeep::cli_test::slurp(adaptive_dir / "stderr.txt"));
  REQUIRE(r.adaptive == 0);
  r.adaptive_series = seakeep::cli_test::read_text(adaptive_dir / "run" / "timeseries.csv");
  // summary.json echoes the rule the run used.
  CHECK(seakeep::cli_test::read_text(adaptive_dir / "run" / "summary.json").find("\"near_pairs\": \"adaptive\"") !=
        std::string::npos);
  return r;
}

}  // namespace

TEST_CASE("hull.near_pairs = adaptive: the S175 at zero speed runs where the centroid rule diverges (level 1)", "[cli][heavy]") {
  const ByRule r = run_by_rule("level1", {"speed.froude=0", "hull.panels_length=16", "hull.panels_girth=5",
                                          "hull.fk_subdivision=1", "time.dt=0.3", "time.duration=30", "time.ramp=6",
                                          "output.transient=12"});
  CHECK(r.centroid == 4);  // the watchdog: motion beyond its bound or not finite
  const double heave = largest(r.adaptive_series, "heave", 12.0);
  const double pitch = largest(r.adaptive_series, "pitch", 12.0);
  INFO("heave " << heave << " m, pitch " << pitch << " rad over 12-30 s");
  CHECK(heave > 0.2);
  CHECK(heave < 4.0);
  CHECK(pitch > 0.01);
  CHECK(pitch < 0.15);
}

TEST_CASE("hull.near_pairs = adaptive reaches level 3: the S175 at zero speed runs where the centroid rule diverges", "[cli][level3][heavy]") {
  // The same case at level 3 over 30 s: the centroid rule's memory coefficients carry the same fault
  // into the re-panelised hull's sums. Measured on 2026-12-21 (the to-deck mesh with its calm-waterline
  // node): heave grows to 8.7 m by t = 24 s and the hull is thrown clear of the water, so that it
  // cannot be meshed (exit 2) at t ≈ 28 s; on 2026-12-14 the watchdog stopped it at t = 7.2 s (exit 4).
  // Since the carry's spread rule (2026-12-22, bem::carry_to_points) it grows more slowly and
  // finishes the 30 s: heave half-range per period 1.26, 1.59 m, largest |heave| 4.25 m and pitch
  // 7.3°, against the adaptive rule's 0.53, 0.75 m, 0.76 m and 2.9° (wave amplitude 2.23 m).
  const ByRule r = run_by_rule("level3", {"level=3", "speed.froude=0", "hull.panels_length=16", "hull.panels_girth=5",
                                          "hull.fk_subdivision=1", "time.dt=0.3", "time.duration=30", "time.ramp=6",
                                          "output.transient=0"});
  // Stopped (the watchdog, or a hull that cannot be meshed), or at least 3 times the adaptive run's heave.
  CHECK((r.centroid == 4 || r.centroid == 2 ||
         (r.centroid == 0 && largest(r.centroid_series, "heave", 0.0) > 3.0 * largest(r.adaptive_series, "heave", 0.0))));
  CHECK(largest(r.adaptive_series, "heave", 0.0) < 2.0);
  CHECK(largest(r.adaptive_series, "pitch", 0.0) < 0.1);
}
