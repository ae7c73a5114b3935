// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reader for tests/data/hulme1982_hemisphere_heave.csv (Hulme 1982, floating hemisphere in heave;
// its header gives the source): ka, A33/(ρ 2/3 π a³), B33/(ρ ω 2/3 π a³), one row per line.
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace seakeep::bem::test {

struct HulmeRow {
  double ka, a33, b33;
};

inline std::vector<HulmeRow> hulme() {
  std::ifstream in(std::string(SEAKEEP_TEST_DATA_DIR) + "/hulme1982_hemisphere_heave.csv");
  REQUIRE(in.good());
  std::vector<HulmeRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    HulmeRow r{};
    s >> r.ka >> r.a33 >> r.b33;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace seakeep::bem::test
