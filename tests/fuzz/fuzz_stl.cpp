// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: STL reader (ASCII and binary, detected from the content).
#include <seakeep/geometry/mesh_io.hpp>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = seakeep::fuzz::scratch_path(".stl");
  seakeep::fuzz::write_file(path, data, size);
  seakeep::fuzz::expect_parse_or_located_error(
      path,
      [&] {
        const auto mesh = seakeep::geometry::read_stl(path);
        if (mesh.panel_count() < 1) seakeep::fuzz::contract_violation("accepted", "a mesh without panels");
      },
      [](const seakeep::Error&) { return false; });
  return 0;
}
