// SPDX-License-Identifier: Apache-2.0
#include <catch2/catch.hpp>

#include <seakeep/core/error.hpp>
#include <seakeep/io/case_file.hpp>

using namespace seakeep;

namespace {
const char* wigley_case = R"(title = "Wigley Fn 0.2, lambda/L 1.2, kA 0.08"
level = 1
[hull]
name = "wigley"
[speed]
froude = 0.2
[wave]
type = "regular"
length_ratio = 1.2
steepness = 0.08
[time]
dt = 0.05
duration = 60.0
[dofs]
free = ["heave", "pitch"]
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    io::parse_case(text, "case.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("A paper case reads with its values and defaults", "[io]") {
  const io::Case c = io::parse_case(wigley_case, "case.toml");
  CHECK(c.level == 1);
  CHECK(c.hull == "wigley");
  CHECK(*c.froude == Approx(0.2));
  CHECK(*c.wave.length_ratio == Approx(1.2));
  CHECK(*c.wave.steepness == Approx(0.08));
  CHECK(c.wave.heading_deg == 180.0);
  CHECK(c.dt == 0.05);
  CHECK(c.free == std::array<bool, 6>{false, false, true, false, true, false});
  CHECK(c.integrator == "rk4");
}

TEST_CASE("Overrides given with --set apply to any key, with TOML values", "[io]") {
  const io::Case c = io::parse_case(wigley_case, "case.toml", {"level=2", "wave.length_ratio=1.5", "speed.froude=0", "time.integrator=euler"});
  CHECK(c.level == 2);
  CHECK(*c.wave.length_ratio == Approx(1.5));
  CHECK(*c.froude == 0.0);
  CHECK(c.integrator == "euler");
}

TEST_CASE("Case-file errors name the file, the line and the key", "[io]") {
  std::string text = wigley_case;
  CHECK_THAT(error_of(text + "colour = 3\n"), Catch::Contains("case.toml:16: unknown key 'dofs.colour'; valid keys in [dofs]: free"));
  CHECK_THAT(error_of("colour = 3\n" + text), Catch::Contains("case.toml:1: unknown key 'colour'; valid top-level keys"));
  std::string typo = text;
  typo.replace(typo.find("length_ratio"), 12, "lenght_ratio");
  CHECK_THAT(error_of(typo), Catch::Contains("case.toml:9: unknown key 'wave.lenght_ratio'") && Catch::Contains("valid keys in [wave]"));
  std::string wrong_type = text;
  wrong_type.replace(wrong_type.find("steepness = 0.08"), 16, "steepness = \"big\"");
  CHECK_THAT(error_of(wrong_type), Catch::Contains("case.toml:10: wave.steepness must be a number, got a string"));
  std::string missing = text;
  missing.replace(missing.find("duration = 60.0"), 15, "");
  CHECK_THAT(error_of(missing), Catch::Contains("[time] needs dt [s] and duration [s]"));
  std::string bad_dt = text;
  bad_dt.replace(bad_dt.find("dt = 0.05"), 9, "dt = -0.05");
  CHECK_THAT(error_of(bad_dt), Catch::Contains("case.toml:12: time.dt must be positive, got -0.05"));
  CHECK_THAT(error_of(text, {"level=7"}), Catch::Contains("level = 7 is not valid; valid: 1 … 4 (1 linear"));
  CHECK_THAT(error_of(text, {"wave.colour=red"}), Catch::Contains("unknown key 'wave.colour'"));
  CHECK_THAT(error_of(text, {"nolevel"}), Catch::Contains("expected key=value"));
  CHECK_THAT(error_of(text + "[dofs2]\n"), Catch::Contains("unknown key 'dofs2'"));
  CHECK_THAT(error_of("level = \n"), Catch::Contains("case.toml:1: TOML syntax"));
  std::string bad_dof = text;
  bad_dof.replace(bad_dof.find("\"pitch\""), 7, "\"pich\"");
  CHECK_THAT(error_of(bad_dof), Catch::Contains("'pich' is not a degree of freedom"));
}

TEST_CASE("hull.near_pairs: the near-pair rule of the memory coefficients, centroid by default, checked", "[io]") {
  CHECK(io::parse_case(wigley_case, "case.toml").near_pairs == "centroid");
  CHECK(io::parse_case(wigley_case, "case.toml", {"hull.near_pairs=\"adaptive\""}).near_pairs == "adaptive");
  CHECK_THAT(error_of(wigley_case, {"hull.near_pairs=\"gauss\""}),
             Catch::Contains("hull.near_pairs = 'gauss' is not valid; valid values: adaptive, centroid"));
}

TEST_CASE("speed.steady_disturbance: on by default, a boolean, checked", "[io]") {
  CHECK(io::parse_case(wigley_case, "case.toml").steady_disturbance);
  CHECK_FALSE(io::parse_case(wigley_case, "case.toml", {"speed.steady_disturbance=false"}).steady_disturbance);
  CHECK_THAT(error_of(wigley_case, {"speed.steady_disturbance=\"no\""}),
             Catch::Contains("speed.steady_disturbance must be true or false, got a string"));
}

TEST_CASE("[nonlinear]: the memory length and the dry-point rule of levels 3-4, checked", "[io]") {
  const io::Case plain = io::parse_case(wigley_case, "case.toml");
  CHECK_FALSE(plain.memory_length.has_value());  // the whole history
  CHECK(plain.dry_points == "zero");             // the paper's rule
  const io::Case c = io::parse_case(std::string(wigley_case) + "[nonlinear]\nmemory_length = 20.0\ndry_points = \"continued\"\n",
                                    "case.toml");
  CHECK(*c.memory_length == 20.0);
  CHECK(c.dry_points == "continued");
  CHECK(*io::parse_case(wigley_case, "case.toml", {"nonlinear.memory_length=0.05"}).memory_length == 0.05);  // one step
  CHECK_THAT(error_of(wigley_case, {"nonlinear.memory_length=0.04"}),
             Catch::Contains("nonlinear.memory_length = 0.04 s is shorter than one step (time.dt = 0.05 s)"));
  CHECK_THAT(error_of(wigley_case, {"nonlinear.dry_points=\"wet\""}),
             Catch::Contains("nonlinear.dry_points = 'wet' is not valid; valid values: continued, zero"));
  CHECK_THAT(error_of(std::string(wigley_case) + "[nonlinear]\nmemory_lenght = 20.0\n"),
             Catch::Contains("case.toml:17: unknown key 'nonlinear.memory_lenght'") && Catch::Contains("memory_length"));
}

TEST_CASE("[nonlinear]: the reference far history's lag, checked", "[io]") {
  CHECK_FALSE(io::parse_case(wigley_case, "case.toml").reference_lag.has_value());  // off
  CHECK(*io::parse_case(std::string(wigley_case) + "[nonlinear]\nreference_lag = 8.0\n", "case.toml").reference_lag == 8.0);
  CHECK(*io::parse_case(wigley_case, "case.toml", {"nonlinear.reference_lag=0.05"}).reference_lag == 0.05);  // one dt
  for (const char* bad : {"0.04", "0", "-2.5"}) {
    CHECK_THAT(error_of(wigley_case, {std::string("nonlinear.reference_lag=") + bad}),
               Catch::Contains(std::string("nonlinear.reference_lag = ") + bad +
                               " s is shorter than one step (time.dt = 0.05 s)"));
  }
}

TEST_CASE("[nonlinear]: the far-history coarsening's lag and stride, checked", "[io]") {
  const io::Case plain = io::parse_case(wigley_case, "case.toml");
  CHECK_FALSE(plain.far_history_lag.has_value());  // off: the direct sums
  CHECK(plain.far_history_stride == 3);
  const io::Case c = io::parse_case(std::string(wigley_case) + "[nonlinear]\nfar_history_lag = 10.0\nfar_history_stride = 5\n",
                                    "case.toml");
  CHECK(*c.far_history_lag == 10.0);
  CHECK(c.far_history_stride == 5);
  CHECK(*io::parse_case(wigley_case, "case.toml", {"nonlinear.far_history_lag=0.15"}).far_history_lag == 0.15);  // 3 dt
  for (const char* bad : {"0.1", "0", "-2.5"}) {
    CHECK_THAT(error_of(wigley_case, {std::string("nonlinear.far_history_lag=") + bad}),
               Catch::Contains(std::string("nonlinear.far_history_lag = ") + bad +
                               " s is shorter than three steps (3 time.dt = 0.15 s)"));
  }
  for (const char* bad : {"4", "0", "101", "-1"}) {
    CHECK_THAT(error_of(wigley_case, {std::string("nonlinear.far_history_stride=") + bad}),
               Catch::Contains(std::string("nonlinear.far_history_stride = ") + bad + " is not valid") &&
                   Catch::Contains("valid: an odd number, 1 … 99 steps"));
  }
  CHECK_THAT(error_of(wigley_case, {"nonlinear.far_history_stride=3.0"}),
             Catch::Contains("nonlinear.far_history_stride must be an integer"));
}

TEST_CASE("[nonlinear]: the carry's neighbour count, checked", "[io]") {
  CHECK(io::parse_case(wigley_case, "case.toml").carry_neighbours == 6);
  CHECK(io::parse_case(wigley_case, "case.toml", {"nonlinear.carry_neighbours=12"}).carry_neighbours == 12);
  for (const char* bad : {"2", "0", "33", "-6"}) {
    CHECK_THAT(error_of(wigley_case, {std::string("nonlinear.carry_neighbours=") + bad}),
               Catch::Contains(std::string("nonlinear.carry_neighbours = ") + bad + " is not valid; valid: 3 … 32"));
  }
}

#include <filesystem>

TEST_CASE("Every case file in examples/cases reads", "[io]") {
  const std::filesystem::path dir = std::filesystem::path(SEAKEEP_DATA_DIR).parent_path() / "examples" / "cases";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path().string());
    const io::Case c = io::read_case(entry.path().string());
    CHECK(c.dt > 0.0);
    CHECK(c.free[2]);
    CHECK(c.free[4]);
    for (int level : {1, 2, 3, 4}) CHECK_NOTHROW(io::read_case(entry.path().string(), {"level=" + std::to_string(level)}));
    ++count;
  }
  CHECK(count >= 8);
}
