// SPDX-License-Identifier: Apache-2.0
// `seakeep run` end to end on a tiny case: the ParaView collection of --vtk-every (the files it
// lists exist and parse with consistent counts; at levels 3-4 every step's own wetted mesh), the outputs against docs/outputs.md (the
// timeseries.csv header and the summary.json keys), and stderr when it is not a terminal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_files.hpp"
#include "run_case.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::read_text;

namespace {

fs::path fresh_dir(const std::string& name) { return seakeep::cli_test::scratch("test_vtk", name); }

/// The Wigley hull on a coarse mesh in a small regular head wave: 20 s (more than two wave
/// periods, which the harmonic summary needs) in 134 samples.
const char* tiny_case = R"(title = "tiny"
level = 1
[hull]
name = "wigley"
panels_length = 8
panels_girth = 3
[wave]
type = "regular"
length_ratio = 1.2
steepness = 0.04
[time]
dt = 0.15
duration = 20.0
ramp = 5.0
[output]
transient = 5.0
)";

/// The same in a small irregular (ITTC) head sea.
std::string tiny_irregular_case() {
  std::string text = tiny_case;
  const std::string regular = "type = \"regular\"\nlength_ratio = 1.2\nsteepness = 0.04\n";
  text.replace(text.find(regular), regular.size(),
               "type = \"ittc\"\nsignificant_height = 1.0\nmean_period = 8.0\ncomponents = 20\nseed = 3\n");
  return text;
}

/// Runs `seakeep run` on a case text in `dir` with extra options; returns the exit status.
int run_tiny(const fs::path& dir, const std::string& options, const std::string& text = tiny_case) {
  std::ofstream(dir / "tiny.toml") << text;
  const std::string command = std::string("\"") + SEAKEEP_CLI_EXE + "\" run \"" + (dir / "tiny.toml").string() + "\" --out \"" +
                              (dir / "out").string() + "\" " + options + " 2> \"" + (dir / "stderr.txt").string() + "\"";
  return std::system(command.c_str());
}

/// Values of the attribute `name` of every element in an XML text.
std::vector<std::string> attributes(const std::string& xml, const std::string& name) {
  std::vector<std::string> out;
  const std::regex re(" " + name + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), re); it != std::sregex_iterator(); ++it) out.push_back((*it)[1]);
  return out;
}

/// Numbers in the body of the DataArray whose Name is `name` (or the first unnamed one when empty).
std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const std::string open = name.empty() ? "<DataArray type=\"Float64\" NumberOfComponents=\"3\"" : "Name=\"" + name + "\"";
  const auto at = xml.find(open);
  REQUIRE(at != std::string::npos);
  const auto body = xml.find('>', at) + 1;
  const auto end = xml.find("</DataArray>", body);
  std::istringstream in(xml.substr(body, end - body));
  std::vector<double> values;
  double v = 0.0;
  while (in >> v) values.push_back(v);
  return values;
}

/// The per-panel (cell) fields of a hull_NNNNNN.vtp file at every level (docs/outputs.md, "VTK output").
const std::vector<std::string> hull_fields{"pressure", "phi", "dphi_dt", "sigma", "p_disturbance", "p_incident",
                                           "p_hydrostatic", "wet"};

/// A hull_NNNNNN.vtp file read back: its counts consistent (3 coordinates a point, one offset a
/// panel, connectivity within the points) and every per-panel field one finite value a panel.
/// Returns {points, panels}.
std::pair<int, int> check_hull_file(const std::string& hull) {
  const int points = std::stoi(attributes(hull, "NumberOfPoints").at(0));
  const int polys = std::stoi(attributes(hull, "NumberOfPolys").at(0));
  CHECK(data_array(hull, "").size() == static_cast<std::size_t>(3 * points));
  const auto offsets = data_array(hull, "offsets");
  REQUIRE(offsets.size() == static_cast<std::size_t>(polys));
  CHECK(data_array(hull, "connectivity").size() == static_cast<std::size_t>(offsets.back()));
  for (double index : data_array(hull, "connectivity")) CHECK((index >= 0 && index < points));
  CHECK(attributes(hull, "Name").size() >= hull_fields.size());
  for (const std::string& field : hull_fields) {
    INFO(field);
    const auto values = data_array(hull, field);
    CHECK(values.size() == static_cast<std::size_t>(polys));
    for (double v : values) CHECK(std::isfinite(v));
  }
  return {points, polys};
}

/// Names in the first column of the tables of one section ("## <title>") of docs/outputs.md (with
/// `indented`: also of tables indented under a list item).
std::vector<std::string> documented(const std::string& section, bool indented = false) {
  const std::string text = read_text(fs::path(SEAKEEP_DATA_DIR) / ".." / "docs" / "outputs.md");
  const auto start = text.find("## " + section);
  REQUIRE(start != std::string::npos);
  const auto next = text.find("\n## ", start + 3);
  std::istringstream in(text.substr(start, next == std::string::npos ? std::string::npos : next - start));
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    if (indented) line.erase(0, line.find_first_not_of(' ') == std::string::npos ? 0 : line.find_first_not_of(' '));
    if (line.rfind("| `", 0) != 0) continue;
    const auto close = line.find('`', 3);
    names.push_back(line.substr(3, close - 3));
  }
  return names;
}

}  // namespace

TEST_CASE("run --vtk-every writes a ParaView collection whose files exist and parse", "[cli][vtk]") {
  const fs::path dir = fresh_dir("vtk");
  REQUIRE(run_tiny(dir, "--vtk-every 40") == 0);
  const fs::path out = dir / "out";
  const std::string pvd = read_text(out / "run.pvd");
  CHECK(pvd.find("type=\"Collection\"") != std::string::npos);
  const auto files = attributes(pvd, "file");
  const auto times = attributes(pvd, "timestep");
  const auto parts = attributes(pvd, "part");
  // Samples 0..133 (t = 0 and 133 steps): every 40th is 0, 40, 80, 120; a hull and a wave file each.
  REQUIRE(files.size() == 8);
  REQUIRE(times.size() == 8);
  const std::vector<double> expected_t{0.0, 6.0, 12.0, 18.0};
  for (std::size_t k = 0; k < files.size(); ++k) {
    INFO(files[k]);
    CHECK(fs::exists(out / files[k]));
    CHECK(std::stod(times[k]) == Approx(expected_t[k / 2]).margin(1e-9));
    CHECK(parts[k] == (k % 2 == 0 ? "0" : "1"));
    CHECK(files[k] == (k % 2 == 0 ? "vtk/hull_" : "vtk/wave_") + std::string(k / 2 == 0 ? "000000" : k / 2 == 1 ? "000040" : k / 2 == 2 ? "000080" : "000120") + ".vtp");
  }

  // A hull file: counts consistent, every field one value per panel, wet in {0, 1}.
  const std::string hull = read_text(out / files[6]);
  const auto [points, polys] = check_hull_file(hull);
  CHECK(polys > 40);
  int wet = 0;
  for (double v : data_array(hull, "wet")) {
    CHECK((v == 0.0 || v == 1.0));
    wet += v == 1.0 ? 1 : 0;
  }
  CHECK(wet > polys / 2);  // a small wave leaves most of the mean wetted hull wet
  // The disturbance potential is not zero once the wave has reached the hull (t = 18 s).
  double largest_phi = 0.0;
  for (double v : data_array(hull, "phi")) largest_phi = std::max(largest_phi, std::abs(v));
  CHECK(largest_phi > 1e-3);
  // Nor is the source strength σ [m/s]: of the size of the incident velocities on the hull (ω A ≈
  // 0.55 m/s for A = 0.76 m at λ = 120 m).
  double largest_sigma = 0.0;
  for (double v : data_array(hull, "sigma")) largest_sigma = std::max(largest_sigma, std::abs(v));
  CHECK(largest_sigma > 1e-2);
  CHECK(largest_sigma < 20.0);
  // The fields are the documented ones (docs/outputs.md, "VTK output"), no more and no fewer.
  CHECK(documented("VTK output", true) == hull_fields);
  std::vector<std::string> names = attributes(hull, "Name");
  names.erase(std::remove_if(names.begin(), names.end(), [](const std::string& n) { return n == "connectivity" || n == "offsets"; }),
              names.end());
  CHECK(names == hull_fields);

  // A wave file: the 40 × 20 patch, elevation within the wave amplitude (kA 0.04 at λ = 120 m: 0.76 m).
  const std::string wave = read_text(out / files[7]);
  CHECK(std::stoi(attributes(wave, "NumberOfPolys").at(0)) == 800);
  CHECK(std::stoi(attributes(wave, "NumberOfPoints").at(0)) == 41 * 21);
  const auto elevation = data_array(wave, "elevation");
  REQUIRE(elevation.size() == 800);
  double largest = 0.0;
  for (double v : elevation) largest = std::max(largest, std::abs(v));
  CHECK(largest > 0.3);
  CHECK(largest < 0.77);
}

/// The incident elevation at (x, y) interpolated bilinearly from a wave_NNNNNN.vtp patch (its points,
/// a (41 × 21) grid, x fastest).
double patch_elevation(const std::vector<double>& patch, double x, double y) {
  constexpr int nx = 40, ny = 20;
  const double x0 = patch[0], y0 = patch[1];
  const double hx = (patch[3 * nx] - x0) / nx, hy = (patch[3 * (ny * (nx + 1)) + 1] - y0) / ny;
  const double u = (x - x0) / hx, v = (y - y0) / hy;
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, nx - 1), j = std::clamp(static_cast<int>(std::floor(v)), 0, ny - 1);
  const double a = u - i, b = v - j;
  auto z = [&](int ii, int jj) { return patch[3 * static_cast<std::size_t>(jj * (nx + 1) + ii) + 2]; };
  return (1 - a) * (1 - b) * z(i, j) + a * (1 - b) * z(i + 1, j) + (1 - a) * b * z(i, j + 1) + a * b * z(i + 1, j + 1);
}

TEST_CASE("run --vtk-every at levels 3 and 4 writes every written step's own wetted mesh", "[cli][vtk][level3][heavy]") {
  for (const int level : {3, 4}) {
    INFO("level " << level);
    const fs::path dir = fresh_dir("vtk_level" + std::to_string(level));
    // 30 steps of 0.3 s (the wave ramped in over the first 5 s; the harmonic summary over the whole
    // run, one encounter period): samples 0, 10, 20, 30 are written.
    REQUIRE(run_tiny(dir, "--quiet --vtk-every 10 --set level=" + std::to_string(level) +
                              " --set time.dt=0.3 --set time.duration=9 --set output.transient=0") == 0);
    const fs::path out = dir / "out";
    const std::string pvd = read_text(out / "run.pvd");
    const auto files = attributes(pvd, "file");
    const auto parts = attributes(pvd, "part");
    REQUIRE(files.size() == 8);
    // The bounds of the run's re-panelised meshes (summary.json, from the force model's records).
    const std::string summary = read_text(out / "summary.json");
    std::smatch m;
    REQUIRE(std::regex_search(summary, m, std::regex("\"wetted_meshes\": \\{\"panels\": \\[([0-9]+), ([0-9]+)\\]")));
    const int fewest = std::stoi(m[1].str()), most = std::stoi(m[2].str());
    std::set<int> counts;
    double highest = -1e300;  // the highest hull vertex over the written steps
    for (std::size_t k = 0; k < files.size(); k += 2) {
      INFO(files[k]);
      REQUIRE(parts[k] == "0");
      REQUIRE(parts[k + 1] == "1");
      const std::string hull = read_text(out / files[k]);
      // The panel count is the force model's at that step: φ comes from the model, one value per
      // panel (check_hull_file), within the bounds of the run's meshes.
      const auto [points, polys] = check_hull_file(hull);
      counts.insert(polys);
      CHECK(polys >= fewest);
      CHECK(polys <= most);
      const auto xyz = data_array(hull, "");
      REQUIRE(xyz.size() == static_cast<std::size_t>(3 * points));
      for (double v : data_array(hull, "wet")) CHECK(v == 1.0);  // a re-panelised mesh is the wetted surface
      // σ of the model's own mesh, not all zero once the ramped wave is there (t ≥ 3 s).
      if (k > 0) {
        double largest_sigma = 0.0;
        for (double v : data_array(hull, "sigma")) largest_sigma = std::max(largest_sigma, std::abs(v));
        CHECK(largest_sigma > 1e-3);
        CHECK(largest_sigma < 20.0);
      }
      // The wetted panels lie below z = 0 (level 3) or below the incident surface η_I (level 4, the
      // original, unmapped panels), η_I read from the step's own wave patch (bilinear on its 5 m grid:
      // ≤ A (k h)²/8 = 0.0065 m for A = 0.76 m, k h = 2π/24; 0.02 m allowed), with the waterline on it.
      const auto patch = data_array(read_text(out / files[k + 1]), "");
      REQUIRE(patch.size() == 3u * 41u * 21u);
      double top = -1e300;  // the largest z − η_I (level 3: z) over the vertices
      for (int v = 0; v < points; ++v) {
        const double x = xyz[3 * v], y = xyz[3 * v + 1], z = xyz[3 * v + 2];
        highest = std::max(highest, z);
        top = std::max(top, level == 3 ? z : z - patch_elevation(patch, x, y));
      }
      CHECK(top <= (level == 3 ? 1e-9 : 0.02));
      CHECK(top >= (level == 3 ? -1e-9 : -0.02));
    }
    INFO("panel counts of the written steps: " << counts.size() << " distinct");
    // Level 4 meshes the hull up to η_I, above z = 0 under the crests (0.76 m here); level 3 never.
    if (level == 4) {
      CHECK(highest > 0.3);
    } else {
      CHECK(highest <= 1e-9);
    }
  }
}

TEST_CASE("run --vtk-every at level 3 follows the panel count as the re-panelised mesh changes", "[cli][vtk][level3][heavy]") {
  // The main job's case (Wigley, Fn 0.2, kA 0.08, ramped over 12 s) at level 3 on 12 × 3 panels a side,
  // dt 0.2 for 12 s: the mesh has 72 quadrilaterals at rest and, at t = 12 s, 68 panels of which 4
  // are triangles (a station whose wetted girth has shrunk gets fewer girth panels).
  const fs::path dir = fresh_dir("vtk_level3_fig06");
  REQUIRE(seakeep::cli_test::run_cli("fig06_wigley_fn020_wl12_ka008.toml",
                                     {"level=3", "hull.panels_length=12", "hull.panels_girth=3", "time.duration=12",
                                      "time.dt=0.2", "output.transient=0"},
                                     dir, "--vtk-every 30") == 0);
  const fs::path out = dir / "run";
  const auto files = attributes(read_text(out / "run.pvd"), "file");
  REQUIRE(files.size() == 6);  // samples 0, 30, 60
  std::smatch m;
  const std::string summary = read_text(out / "summary.json");
  REQUIRE(std::regex_search(summary, m, std::regex("\"wetted_meshes\": \\{\"panels\": \\[([0-9]+), ([0-9]+)\\]")));
  std::vector<int> counts;
  int triangles = 0;
  for (std::size_t k = 0; k < files.size(); k += 2) {
    INFO(files[k]);
    const std::string hull = read_text(out / files[k]);
    const int polys = std::stoi(attributes(hull, "NumberOfPolys").at(0));
    counts.push_back(polys);
    CHECK(data_array(hull, "phi").size() == static_cast<std::size_t>(polys));  // the model's panels at that step
    CHECK(polys >= std::stoi(m[1].str()));
    CHECK(polys <= std::stoi(m[2].str()));
    const auto offsets = data_array(hull, "offsets");
    REQUIRE(offsets.size() == static_cast<std::size_t>(polys));
    for (std::size_t q = 0; q < offsets.size(); ++q) {
      const double corners = offsets[q] - (q == 0 ? 0.0 : offsets[q - 1]);
      CHECK((corners == 3.0 || corners == 4.0));
      triangles += corners == 3.0 ? 1 : 0;
    }
    const auto xyz = data_array(hull, "");
    for (std::size_t v = 2; v < xyz.size(); v += 3) CHECK(xyz[v] <= 1e-9);  // below z = 0
    for (double p : data_array(hull, "pressure")) CHECK(std::isfinite(p));
  }
  CHECK(counts.front() == 72);
  CHECK(counts.back() < counts.front());  // the count changed from file to file
  CHECK(triangles > 0);
}

TEST_CASE("timeseries.csv and summary.json are what docs/outputs.md says", "[cli][docs][heavy]") {
  const fs::path dir = fresh_dir("outputs");
  REQUIRE(run_tiny(dir, "") == 0);
  const fs::path out = dir / "out";

  // timeseries.csv: the documented columns, in order, and the function that lists them.
  std::ifstream series(out / "timeseries.csv");
  std::string header;
  REQUIRE(std::getline(series, header));
  std::vector<std::string> written;
  std::stringstream ss(header);
  for (std::string name; std::getline(ss, name, ',');) written.push_back(name);
  CHECK(written == documented("timeseries.csv"));
  CHECK(written == seakeep::cli::timeseries_columns());

  // summary.json: the documented top-level keys and the keys of each response entry.
  const std::string summary = read_text(out / "summary.json");
  std::set<std::string> top;
  std::set<std::string> response;
  const std::regex top_key("\n  \"([a-z_0-9]+)\":");
  for (auto it = std::sregex_iterator(summary.begin(), summary.end(), top_key); it != std::sregex_iterator(); ++it) top.insert((*it)[1]);
  const std::regex inner_key("\\{\"([a-z_]+)\":|, \"([a-z_]+)\":");
  const auto heave = summary.find("\"heave\": {");
  REQUIRE(heave != std::string::npos);
  const std::string entry = summary.substr(heave + 9, summary.find('}', heave) - heave - 8);
  for (auto it = std::sregex_iterator(entry.begin(), entry.end(), inner_key); it != std::sregex_iterator(); ++it) {
    response.insert((*it)[1].matched ? (*it)[1].str() : (*it)[2].str());
  }
  std::set<std::string> documented_top;
  for (const auto& k : documented("summary.json")) documented_top.insert(k);
  documented_top.erase("wetted_meshes");  // levels 3-4 only (the run below is level 1)
  documented_top.erase("level_profile");   // levels 3-4 only
  for (const char* k : {"memory_length", "far_history_lag", "far_history_stride", "reference_lag", "carry_neighbours", "convective_term", "quadratic_pressure"}) documented_top.erase(k);  // levels 3-4 only
  std::set<std::string> documented_regular;
  for (const auto& k : documented("Response entries, regular waves")) documented_regular.insert(k);
  CHECK(top == documented_top);
  CHECK(response == documented_regular);
  // Every timeseries column but t has a response entry.
  for (std::size_t i = 1; i < written.size(); ++i) CHECK(summary.find("\"" + written[i] + "\": {") != std::string::npos);
  CHECK(summary.find(std::string("\"seakeep_version\": \"") + seakeep::cli::seakeep_version() + "\"") != std::string::npos);

  // Irregular seas give statistics instead of harmonics, under the same top-level keys.
  REQUIRE(run_tiny(dir, "", tiny_irregular_case()) == 0);
  const std::string irregular = read_text(out / "summary.json");
  const auto heave_irregular = irregular.find("\"heave\": {");
  REQUIRE(heave_irregular != std::string::npos);
  const std::string entry_irregular =
      irregular.substr(heave_irregular + 9, irregular.find('}', heave_irregular) - heave_irregular - 8);
  std::set<std::string> response_irregular;
  for (auto it = std::sregex_iterator(entry_irregular.begin(), entry_irregular.end(), inner_key); it != std::sregex_iterator(); ++it) {
    response_irregular.insert((*it)[1].matched ? (*it)[1].str() : (*it)[2].str());
  }
  std::set<std::string> documented_irregular;
  for (const auto& k : documented("Response entries, irregular seas")) documented_irregular.insert(k);
  CHECK(response_irregular == documented_irregular);
  std::set<std::string> top_irregular;
  for (auto it = std::sregex_iterator(irregular.begin(), irregular.end(), top_key); it != std::sregex_iterator(); ++it) {
    top_irregular.insert((*it)[1]);
  }
  CHECK(top_irregular == documented_top);
}

TEST_CASE("run at level 4 (body exact) writes the re-panelised and mapped mesh bounds into summary.json", "[cli][level4][heavy]") {
  const fs::path dir = fresh_dir("level4");
  REQUIRE(run_tiny(dir, "--quiet --set level=4 --set time.dt=0.3 --set time.duration=15") == 0);
  const std::string summary = read_text(dir / "out" / "summary.json");
  CHECK(summary.find("\"level\": 4,") != std::string::npos);
  const std::regex bounds("\"wetted_meshes\": \\{\"panels\": \\[([0-9]+), ([0-9]+)\\], \"max_aspect_ratio\": [0-9.e+-]+, "
                          "\"min_area\": [0-9.e+-]+, \"mapping_max_turn_deg\": ([0-9.e+-]+), \"mapping_min_area_ratio\": "
                          "([0-9.e+-]+), \"elevation_range\": \\[([0-9.e+-]+), ([0-9.e+-]+)\\], "
                          "\"dropped_keel_fraction\": ([0-9.e+-]+)\\}");
  std::smatch m;
  REQUIRE(std::regex_search(summary, m, bounds));
  INFO(m[0].str());
  CHECK(std::stoi(m[1].str()) > 0);
  // The wave of the tiny case (kA 0.04, ramped in over 5 s): the map turns normals by at most atan(kA).
  CHECK(std::stod(m[3].str()) > 0.1);
  CHECK(std::stod(m[3].str()) <= std::atan(0.04) * 180.0 / M_PI * 1.02);
  CHECK(std::stod(m[4].str()) > 0.99);
  CHECK(std::stod(m[5].str()) < 0.0);
  CHECK(std::stod(m[6].str()) > 0.0);
  // The tiny case's keel line stays wet in one piece: nothing of it is left unmeshed.
  CHECK(std::stod(m[7].str()) == 0.0);
  // The per-part profile: every part was timed, their sum is within the run's wall time, one accept per
  // step, and the memory coefficients need kernel evaluations.
  const std::regex profile("\"level_profile\": \\{\"meshing_s\": ([0-9.e+-]+), \"rankine_s\": ([0-9.e+-]+), "
                           "\"coefficients_s\": ([0-9.e+-]+), \"solve_s\": ([0-9.e+-]+), \"carry_s\": ([0-9.e+-]+), "
                           "\"forces_s\": ([0-9.e+-]+), \"accepted_steps\": ([0-9]+), \"kernel_evaluations\": ([0-9]+)\\}");
  std::smatch q;
  REQUIRE(std::regex_search(summary, q, profile));
  INFO(q[0].str());
  double parts = 0.0;
  for (int i = 1; i <= 6; ++i) {
    CHECK(std::stod(q[i].str()) > 0.0);
    parts += std::stod(q[i].str());
  }
  std::smatch w;
  REQUIRE(std::regex_search(summary, w, std::regex("\"wall_time_s\": ([0-9.e+-]+)")));
  CHECK(parts <= 1.01 * std::stod(w[1].str()) + 0.01);
  CHECK(std::stoi(q[7].str()) == 51);  // t = 0 and the 50 steps of 15 s at dt 0.3
  CHECK(std::stoull(q[8].str()) > 0);
  std::smatch r;
  REQUIRE(std::regex_search(summary, r, std::regex("\"peak_memory_mib\": ([0-9.]+)")));
  CHECK(std::stod(r[1].str()) > 1.0);
}

TEST_CASE("run on a stderr that is not a terminal prints no bar, only the opening and summary lines", "[cli][heavy]") {
  const fs::path dir = fresh_dir("quiet");
  REQUIRE(run_tiny(dir, "") == 0);
  const std::string plain = read_text(dir / "stderr.txt");
  CHECK(plain.find('\r') == std::string::npos);
  CHECK(plain.find("seakeep run: 133 steps") != std::string::npos);
  CHECK(std::count(plain.begin(), plain.end(), '\n') == 2);
  REQUIRE(run_tiny(dir, "--quiet") == 0);
  const std::string quiet = read_text(dir / "stderr.txt");
  CHECK(std::count(quiet.begin(), quiet.end(), '\n') == 1);
  CHECK(quiet.rfind("seakeep run: 133 steps", 0) == 0);
  // The version summary.json records is the one --version prints.
  const std::string version = (dir / "version.txt").string();
  REQUIRE(std::system((std::string("\"") + SEAKEEP_CLI_EXE + "\" --version > \"" + version + "\"").c_str()) == 0);
  CHECK(read_text(version).find(seakeep::cli::seakeep_version()) != std::string::npos);
}
