// SPDX-License-Identifier: Apache-2.0
// The stable contract of `seakeep hydrostatics` and `seakeep mesh`: JSON keys and values, tables,
// and clear errors for bad hull arguments.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <limits>
#include <tuple>
#include <unistd.h>
#include <map>
#include <string>

#include <seakeep/core/error.hpp>

#include "commands.hpp"
#include "hull_input.hpp"

using namespace seakeep;
using namespace seakeep::cli;

namespace {

/// The number after "key": in a flat JSON object.
double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + key.size() + 3));
}

}  // namespace

TEST_CASE("hydrostatics --json has every documented key with consistent values", "[cli]") {
  HydrostaticsArgs args;
  args.hull = "wigley";
  args.json = true;
  args.panels = 1200;
  std::ostringstream out;
  REQUIRE(run_hydrostatics(args, out) == 0);
  const std::string json = out.str();
  for (const char* key : {"volume", "displacement_t", "wetted_area", "waterplane_area", "lcb", "vcb", "lcf",
                          "bm_t", "bm_l", "gm_t", "gm_l", "restoring"}) {
    CHECK(json.find(std::string("\"") + key + "\":") != std::string::npos);
  }
  const double volume = json_number(json, "volume");
  CHECK(json_number(json, "displacement_t") == Approx(1.025 * volume).epsilon(1e-10));
  CHECK(volume == Approx(3504.57).epsilon(3e-3));  // analytic eq. (22) volume, see test_wigley_hydrostatics
  CHECK(json_number(json, "gm_t") == Approx(json_number(json, "vcb") + json_number(json, "bm_t")).epsilon(1e-9));
  // Restoring: 36 numbers, C33 = ρ g A_WP.
  const auto at = json.find("\"restoring\": [");
  REQUIRE(at != std::string::npos);
  std::istringstream numbers(json.substr(at + 14));
  std::vector<double> c;
  std::string token;
  while (std::getline(numbers, token, ',')) {
    c.push_back(std::stod(token));
    if (token.find(']') != std::string::npos) break;
  }
  REQUIRE(c.size() == 36u);
  CHECK(c[2 * 6 + 2] == Approx(1025.0 * 9.81 * json_number(json, "waterplane_area")).epsilon(1e-10));
}

TEST_CASE("hydrostatics --draft sinks the hull; GM needs KG", "[cli]") {
  HydrostaticsArgs args;
  args.hull = "cylinder:radius=4,draft=3";
  args.draft = 4.0;
  args.json = true;
  std::ostringstream out;
  REQUIRE(run_hydrostatics(args, out) == 0);
  CHECK(json_number(out.str(), "vcb") == Approx(-2.0).epsilon(1e-9));
  CHECK(out.str().find("\"gm_t\"") == std::string::npos);  // no KG known for the cylinder
  args.kg = 2.0;
  std::ostringstream with_kg;
  REQUIRE(run_hydrostatics(args, with_kg) == 0);
  const double bm = json_number(with_kg.str(), "bm_t");
  CHECK(json_number(with_kg.str(), "gm_t") == Approx(2.0 + bm - 2.0).epsilon(1e-9));  // KB + BM − KG
}

TEST_CASE("Bad hull arguments name the token and what is valid", "[cli]") {
  auto message = [](const std::string& spec) {
    try {
      parse_hull(spec, data_directory());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("wigly"), Catch::Contains("unknown hull 'wigly'") && Catch::Contains("valid hulls"));
  CHECK_THAT(message("hemisphere:radius=-1"), Catch::Contains("not a positive length"));
  CHECK_THAT(message("cylinder:radius=4"), Catch::Contains("missing parameter draft"));
  CHECK_THAT(message("cylinder:radius=4,dratf=3"), Catch::Contains("unknown parameter 'dratf=3'"));
  CHECK_THAT(message("missing.gdf"), Catch::Contains("no such file"));
  HydrostaticsArgs args;
  args.hull = "wigley";
  args.draft = 20.0;
  std::ostringstream out;
  CHECK_THROWS_WITH(run_hydrostatics(args, out), Catch::Contains("outside the hull"));
}

TEST_CASE("hydrostatics of imported meshes: a closed box, and an open one refused", "[cli]") {
  const auto dir = std::filesystem::temp_directory_path() / "seakeep_cli_mesh_test";
  std::filesystem::create_directories(dir);
  // A 4 m × 2 m × 1 m box, bottom at z = −0.5: WAMIT GDF, normals out of the body.
  const std::string box = (dir / "box.gdf").string();
  const char* panels[] = {
      "-2 -1 -0.5  -2 1 -0.5  2 1 -0.5  2 -1 -0.5",   // bottom (n = −z)
      "-2 -1 0.5  2 -1 0.5  2 1 0.5  -2 1 0.5",       // top
      "-2 -1 -0.5  2 -1 -0.5  2 -1 0.5  -2 -1 0.5",   // y = −1
      "-2 1 -0.5  -2 1 0.5  2 1 0.5  2 1 -0.5",       // y = +1
      "-2 -1 -0.5  -2 -1 0.5  -2 1 0.5  -2 1 -0.5",   // x = −2
      "2 -1 -0.5  2 1 -0.5  2 1 0.5  2 -1 0.5"};      // x = +2
  {
    std::ofstream f(box);
    f << "box\n1.0 9.81\n0 0\n6\n";
    for (const char* p : panels) f << p << "\n";
  }
  HydrostaticsArgs args;
  args.hull = box;
  args.json = true;
  std::ostringstream out;
  REQUIRE(run_hydrostatics(args, out) == 0);
  CHECK(json_number(out.str(), "volume") == Approx(4.0).epsilon(1e-12));
  CHECK(json_number(out.str(), "waterplane_area") == Approx(8.0).epsilon(1e-12));
  CHECK(json_number(out.str(), "vcb") == Approx(-0.25).epsilon(1e-12));
  CHECK(json_number(out.str(), "bm_t") == Approx(4.0 * 8.0 / 12.0 / 4.0).epsilon(1e-12));
  // Without its top and one side the box is open above the waterline: refused, naming the panel.
  const std::string open = (dir / "open.gdf").string();
  {
    std::ofstream f(open);
    f << "open box\n1.0 9.81\n0 0\n4\n";
    for (int i : {0, 2, 4, 5}) f << panels[i] << "\n";
  }
  args.hull = open;
  std::ostringstream ignored;
  CHECK_THROWS_WITH(run_hydrostatics(args, ignored), Catch::Contains("open.gdf") || Catch::Contains("open box") || Catch::Contains("open"));
}

TEST_CASE("seakeep executable: hydrostatics table, mesh VTK, exit status on error", "[cli]") {
  const std::string exe = SEAKEEP_CLI_EXE;
  const auto dir = std::filesystem::temp_directory_path() / "seakeep_cli_test";
  std::filesystem::create_directories(dir);
  const auto vtk = (dir / "wigley.vtk").string();
  CHECK(std::system((exe + " mesh wigley --panels 400 --vtk " + vtk + " > /dev/null").c_str()) == 0);
  std::ifstream in(vtk);
  std::string first;
  std::getline(in, first);
  CHECK_THAT(first, Catch::StartsWith("# vtk DataFile"));
  CHECK(std::system((exe + " hydrostatics s175 > /dev/null").c_str()) == 0);
  CHECK(std::system((exe + " hydrostatics nonsense 2> /dev/null").c_str()) != 0);
  CHECK(std::system((exe + " hydrostatics --help > /dev/null").c_str()) == 0);
}

TEST_CASE("radiation CSV: header, a row for every i, j, and list errors", "[cli]") {
  RadiationArgs args;
  args.hull = "hemisphere:radius=1";
  args.omega = "1.5,2.5";
  args.panels = 64;
  args.duration = 3.0;
  args.progress = false;
  std::ostringstream out;
  REQUIRE(run_radiation(args, out) == 0);
  std::istringstream lines(out.str());
  std::string line;
  std::getline(lines, line);
  CHECK(line == "omega,i,j,added_mass,damping");
  int rows = 0;
  double a33 = 0.0;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.rfind("1.5,3,3,", 0) == 0) a33 = std::stod(line.substr(8));
  }
  CHECK(rows == 72);
  // Hulme (1982): A33/(ρ 2/3 π a³) ≈ 0.77 at ka = ω²a/g = 0.23; 64 panels and a 3 s record are coarse.
  CHECK(a33 / (1025.0 * 2.0 / 3.0 * 3.14159265358979) == Approx(0.77).margin(0.06));
  args.omega = "1,x";
  CHECK_THROWS_WITH(run_radiation(args, out), Catch::Contains("'x' is not a positive number"));
  args.omega = "1";
  args.speed = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(run_radiation(args, out), Catch::Contains("--speed inf: must be a finite speed"));
  args.speed = 1.0;
  args.speed_pressure = "tuk";
  CHECK_THROWS_WITH(run_radiation(args, out), Catch::Contains("--speed-pressure 'tuk': expected 'bernoulli'"));
}

namespace {

/// (omega, i, j) → (added_mass, damping) from `seakeep radiation` CSV.
std::map<std::tuple<double, int, int>, std::pair<double, double>> radiation_table(const std::string& csv) {
  std::map<std::tuple<double, int, int>, std::pair<double, double>> table;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    double w = 0.0, a = 0.0, b = 0.0;
    int i = 0, j = 0;
    s >> w >> i >> j >> a >> b;
    table[{w, i, j}] = {a, b};
  }
  return table;
}

}  // namespace

TEST_CASE("radiation --speed: the Neumann-Kelvin m-terms on top of the velocity coefficients, mirror symmetry", "[cli][speed]") {
  // Wigley hull (fore-aft symmetric), 64 panels, Fn 0.2, a short record: a check of the command's
  // composition, not of the coefficients' accuracy.
  RadiationArgs args;
  args.hull = "wigley";
  args.omega = "0.8,1.2";
  args.panels = 64;
  args.duration = 8.0;
  args.dt = 0.4;
  args.progress = false;
  const double speed = 0.2 * std::sqrt(9.81 * 100.0);
  args.speed = speed;
  std::ostringstream full_out, velocity_out, reverse_out;
  REQUIRE(run_radiation(args, full_out) == 0);
  args.velocity_only = true;
  REQUIRE(run_radiation(args, velocity_out) == 0);
  args.speed = -speed;
  REQUIRE(run_radiation(args, reverse_out) == 0);
  const auto full = radiation_table(full_out.str());
  const auto velocity = radiation_table(velocity_out.str());
  const auto reverse = radiation_table(reverse_out.str());
  REQUIRE(full.size() == 72);
  for (double w : {0.8, 1.2}) {
    for (int i = 1; i <= 6; ++i) {
      const auto v3 = velocity.at({w, i, 3});
      const auto v2 = velocity.at({w, i, 2});
      const double scale = 1e-9 * (std::abs(v3.first) + std::abs(v3.second) * (1.0 + 1.0 / w) + 1.0);
      // Columns 1–4: the m-terms touch only pitch and yaw.
      for (int j = 1; j <= 4; ++j) CHECK(full.at({w, i, j}) == velocity.at({w, i, j}));
      CHECK(full.at({w, i, 5}).first - velocity.at({w, i, 5}).first == Approx(-speed * v3.second / (w * w)).margin(scale));
      CHECK(full.at({w, i, 5}).second - velocity.at({w, i, 5}).second == Approx(speed * v3.first).margin(scale * speed));
      CHECK(full.at({w, i, 6}).first - velocity.at({w, i, 6}).first == Approx(speed * v2.second / (w * w)).margin(scale));
      CHECK(full.at({w, i, 6}).second - velocity.at({w, i, 6}).second == Approx(-speed * v2.first).margin(scale * speed));
    }
    // Mirror x -> -x of the fore-aft symmetric hull maps U to -U, keeps heave, reverses pitch:
    // the velocity-only heave–pitch coupling changes sign, heave–heave does not.
    const auto h = velocity.at({w, 3, 3}), hr = reverse.at({w, 3, 3});
    const auto c = velocity.at({w, 3, 5}), cr = reverse.at({w, 3, 5});
    CHECK(hr.first == Approx(h.first).epsilon(1e-6));
    CHECK(hr.second == Approx(h.second).epsilon(1e-6).margin(1e-6 * std::abs(h.first) * w));
    CHECK(cr.first == Approx(-c.first).epsilon(1e-6).margin(1e-6 * std::abs(h.first) * 50.0));
    CHECK(cr.second == Approx(-c.second).epsilon(1e-6).margin(1e-6 * std::abs(h.second) * 50.0));
    // At speed the coupling is there (zero at U = 0 for this hull).
    CHECK(std::abs(c.first) > 1e-3 * std::abs(h.first) * 50.0);
  }
}

TEST_CASE("mesh --vtk makes the file's folder, and names a folder it cannot make", "[cli]") {
  const auto dir = std::filesystem::temp_directory_path() / ("seakeep_cli_mesh_folder_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  MeshArgs args;
  args.hull = "wigley";
  args.panels = 200;
  args.vtk = (dir / "new" / "sub" / "wigley.vtk").string();
  std::ostringstream out;
  REQUIRE(run_mesh(args, out) == 0);
  std::ifstream in(args.vtk);
  std::string first;
  std::getline(in, first);
  CHECK_THAT(first, Catch::StartsWith("# vtk DataFile"));
  // A plain file where the folder should be: the error names the option, the file and the folder.
  std::ofstream(dir / "plain") << "not a folder\n";
  args.vtk = (dir / "plain" / "wigley.vtk").string();
  CHECK_THROWS_WITH(run_mesh(args, out), Catch::Contains("--vtk") && Catch::Contains("cannot create the folder") &&
                                             Catch::Contains((dir / "plain").string()));
  std::filesystem::remove_all(dir);
}
