// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: WAMIT .gdf reader (read_gdf_file), with the basic mesh checks on.
#include <seakeep/geometry/mesh_io.hpp>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = seakeep::fuzz::scratch_path(".gdf");
  seakeep::fuzz::write_file(path, data, size);
  seakeep::fuzz::expect_parse_or_located_error(
      path,
      [&] {
        const auto gdf = seakeep::geometry::read_gdf_file(path);
        if (gdf.mesh.panel_count() < 1) seakeep::fuzz::contract_violation("accepted", "a mesh without panels");
      },
      [](const seakeep::Error&) { return false; });  // every reader error is an InputError
  return 0;
}
