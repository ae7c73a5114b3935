// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: offsets-table CSV (the S175 section format), read the way `seakeep` reads a
// HULL argument ending in .csv (cli::parse_hull: read_offsets_csv, then the OffsetsHull surface),
// and the surface sampled: an accepted table must give a finite surface.
#include <cmath>
#include <string>

#include <seakeep/geometry/offsets_hull.hpp>

#include "fuzz_common.hpp"
#include "hull_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = seakeep::fuzz::scratch_path(".csv");
  seakeep::fuzz::write_file(path, data, size);
  seakeep::fuzz::expect_parse_or_located_error(
      path,
      [&] {
        const seakeep::cli::HullInput hull = seakeep::cli::parse_hull(path, "", 2.0);
        if (!hull.surface) seakeep::fuzz::contract_violation("accepted", "an offsets table without a surface");
        for (int i = 0; i <= 4; ++i) {
          for (int j = 0; j <= 4; ++j) {
            const seakeep::Vec3 p = hull.surface->point(0.25 * i, 0.25 * j);
            if (!p.allFinite()) {
              seakeep::fuzz::contract_violation("accepted", "an offsets table whose surface is not finite");
            }
          }
        }
      },
      // OffsetsHull's own checks name the station (ParameterError from validate_offsets and the
      // deck extension).
      [](const seakeep::Error& e) {
        const std::string what = e.what();
        return what.find("station") != std::string::npos || what.find("offsets") != std::string::npos;
      });
  return 0;
}
