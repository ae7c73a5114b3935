// SPDX-License-Identifier: Apache-2.0
// docs/case-file.md against the parser: the same keys, types, units, defaults and valid ranges as
// io::case_keys(), every documented key accepted, every documented literal default the parser's own.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <seakeep/core/error.hpp>
#include <seakeep/io/case_file.hpp>

using namespace seakeep;
using namespace seakeep::io;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

/// Rows of the key tables of docs/case-file.md: "| `name` | type | unit | default | valid | meaning |",
/// keyed by name, cells trimmed.
std::map<std::string, std::vector<std::string>> documented_keys() {
  const std::string path = std::string(SEAKEEP_DATA_DIR) + "/../docs/case-file.md";
  std::ifstream in(path);
  REQUIRE(in.good());
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) cells.push_back(trim(cell));
    if (!cells.empty() && cells.back().empty()) cells.pop_back();
    INFO(line);
    REQUIRE(cells.size() == 6);
    REQUIRE(cells[0].size() > 2);
    const std::string name = cells[0].substr(1, cells[0].size() - 2);
    CHECK(rows.count(name) == 0);  // documented once
    rows[name] = cells;
  }
  return rows;
}

std::string shown_default(const CaseKey& k) {
  if (!k.default_value.empty()) return "`" + std::string(k.default_value) + "`";
  return k.default_note.empty() ? "—" : std::string(k.default_note);
}

std::string or_dash(std::string_view s) { return s.empty() ? "—" : std::string(s); }

/// Everything a case holds, as text, to compare two parsed cases.
std::string describe(const Case& c) {
  std::ostringstream o;
  o.precision(17);
  auto opt = [&](const auto& v) {
    if (v) o << *v; else o << "none";
    o << ";";
  };
  auto vec = [&](const std::optional<Vec3>& v) {
    if (v) o << v->x() << "," << v->y() << "," << v->z(); else o << "none";
    o << ";";
  };
  o << c.title << ";" << c.level << ";" << c.hull << ";" << c.panels_length << ";" << c.panels_girth << ";"
    << c.fk_subdivision << ";";
  opt(c.mass);
  vec(c.cog);
  vec(c.radii_of_gyration);
  opt(c.froude);
  opt(c.speed);
  const WaveSpec& w = c.wave;
  o << w.type << ";";
  opt(w.length_ratio);
  opt(w.length);
  opt(w.period);
  opt(w.steepness);
  opt(w.amplitude);
  o << w.significant_height << ";" << w.mean_period << ";" << w.peak_period << ";" << w.gamma << ";" << w.components
    << ";" << w.seed << ";" << w.heading_deg << ";" << c.dt << ";" << c.duration << ";" << c.integrator << ";"
    << c.ramp << ";";
  for (bool f : c.free) o << f;
  o << ";";
  vec(c.probe);
  o << c.slam_coefficient << ";" << c.transient << ";" << c.rho << ";" << c.g;
  return o.str();
}

/// A value that the parser accepts for a key on its own in a calm-water case.
std::string sample_value(const CaseKey& k) {
  if (!k.default_value.empty()) return std::string(k.default_value);
  if (k.type == "number") return "0.5";
  if (k.type == "integer") return "2";
  if (k.type == "array of 3 numbers") return "[1.0, 0.0, -1.0]";
  return "";
}

const char* calm_case = "[wave]\ntype = \"none\"\n[time]\ndt = 0.1\nduration = 1.0\n";
const char* regular_case = "[wave]\nlength_ratio = 1.2\nsteepness = 0.05\n[time]\ndt = 0.1\nduration = 1.0\n";

}  // namespace

TEST_CASE("docs/case-file.md lists every key the parser accepts, as the parser has it", "[io][docs]") {
  const auto documented = documented_keys();
  std::set<std::string> known;
  for (const CaseKey& k : case_keys()) {
    const std::string name = dotted_name(k);
    known.insert(name);
    INFO("key " << name);
    REQUIRE(documented.count(name) == 1);
    const auto& row = documented.at(name);
    CHECK(row[1] == std::string(k.type));
    CHECK(row[2] == or_dash(k.unit));
    CHECK(row[3] == shown_default(k));
    CHECK(row[4] == or_dash(k.valid));
    CHECK_FALSE(row[5].empty());
  }
  for (const auto& [name, row] : documented) {
    INFO("documented key " << name);
    CHECK(known.count(name) == 1);
  }
}

TEST_CASE("every documented key is accepted by the parser, and an undocumented one is refused", "[io][docs]") {
  for (const auto& [name, row] : documented_keys()) {
    const CaseKey* key = nullptr;
    for (const CaseKey& k : case_keys()) {
      if (dotted_name(k) == name) key = &k;
    }
    INFO("documented key " << name);
    REQUIRE(key != nullptr);
    if (key->type == "table") {
      // A table name is accepted as a table ([time] and [wave] are in the base case already).
      if (name != "time" && name != "wave") CHECK_NOTHROW(parse_case(std::string(calm_case) + "[" + name + "]\n", "t.toml"));
      continue;
    }
    const std::string value = sample_value(*key);
    REQUIRE_FALSE(value.empty());
    // The alternatives of a regular wave go into a calm-water case, everything else into a regular one.
    static const std::set<std::string> alternatives{"wave.length_ratio", "wave.length", "wave.period", "wave.steepness",
                                                    "wave.amplitude"};
    CHECK_NOTHROW(parse_case(alternatives.count(name) ? calm_case : regular_case, "t.toml", {name + "=" + value}));
  }
  CHECK_THROWS_AS(parse_case(calm_case, "t.toml", {"hull.panels=20"}), InputError);
  CHECK_THROWS_AS(parse_case(std::string(calm_case) + "[hull]\nname = \"wigley\"\npanel_length = 3\n", "t.toml"),
                  InputError);
}

TEST_CASE("a documented literal default is the parser's default", "[io][docs]") {
  const std::string base = describe(parse_case(regular_case, "t.toml"));
  int checked = 0;
  for (const CaseKey& k : case_keys()) {
    if (k.default_value.empty()) continue;
    INFO("key " << dotted_name(k) << " = " << k.default_value);
    CHECK(describe(parse_case(regular_case, "t.toml", {dotted_name(k) + "=" + std::string(k.default_value)})) == base);
    ++checked;
  }
  CHECK(checked >= 15);
  // The defaults in words that name a value the parser holds.
  const Case c = parse_case(regular_case, "t.toml");
  CHECK_FALSE(c.mass);
  CHECK_FALSE(c.cog);
  CHECK_FALSE(c.probe);
  CHECK_FALSE(c.froude);
  CHECK_FALSE(c.speed);
}
