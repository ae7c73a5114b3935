// SPDX-License-Identifier: Apache-2.0
// `seakeep run` needs a hull surface it can re-mesh and a draft: a mesh file and an offsets table in
// hull.name are refused with exit 2 and a message that names the case file, the hull and the hulls
// that are valid (an offsets table used to fail with "needs --draft", an option `run` does not have).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "cli_files.hpp"

namespace fs = std::filesystem;

TEST_CASE("seakeep run refuses a mesh file or an offsets table as the hull, naming the case and the valid hulls", "[cli]") {
  const std::string source_dir = fs::path(SEAKEEP_DATA_DIR).parent_path().string();
  const std::string case_name = "fig06_wigley_fn020_wl12_ka008.toml";
  struct Input {
    std::string name, hull, says;
  };
  const Input inputs[] = {
      {"mesh", source_dir + "/tests/data/meshes/unit_cube.gdf", "is a mesh file"},
      {"offsets", source_dir + "/data/s175_sections_shipx.csv", "is an offsets table"},
  };
  for (const auto& in : inputs) {
    DYNAMIC_SECTION(in.name) {
      const fs::path dir = seakeep::cli_test::scratch("run_hull", in.name);
      const int status = seakeep::cli_test::run_cli(case_name, {"'hull.name=\"" + in.hull + "\"'"}, dir);
      const std::string err = seakeep::cli_test::slurp(dir / "stderr.txt");
      INFO(err);
      CHECK(status == 2);
      CHECK(err.find(case_name) != std::string::npos);
      CHECK(err.find(in.hull) != std::string::npos);
      CHECK(err.find(in.says) != std::string::npos);
      CHECK(err.find("wigley, wigley-parabolic, s175") != std::string::npos);
      CHECK(err.find("--draft") == std::string::npos);
      CHECK_FALSE(fs::exists(dir / "run" / "timeseries.csv"));
    }
  }
}
