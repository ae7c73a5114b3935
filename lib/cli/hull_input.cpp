// SPDX-License-Identifier: Apache-2.0
#include "hull_input.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <algorithm>

#include <fmt/format.h>

#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/mesh_check.hpp>
#include <seakeep/geometry/mesh_io.hpp>
#include <seakeep/geometry/offsets_hull.hpp>

namespace seakeep::cli {

namespace {

constexpr const char* valid_forms =
    "valid hulls: wigley, wigley-parabolic, s175, hemisphere:radius=R, cylinder:radius=R,draft=T, "
    "or a .gdf/.stl/.dat mesh file or a .csv offsets table";

/// Parses "key=value,key=value" with the allowed keys, each a finite number.
std::map<std::string, double> parse_parameters(const std::string& spec, const std::string& text,
                                               const std::set<std::string>& keys) {
  std::map<std::string, double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos || keys.count(key) == 0) {
      throw ParameterError(fmt::format("hull '{}': unknown parameter '{}'; expected {}", spec, item,
                                       fmt::join(keys, "=..., ")  ) + "=...");
    }
    const std::string number = item.substr(eq + 1);
    char* stop = nullptr;
    errno = 0;
    const double value = std::strtod(number.c_str(), &stop);
    if (number.empty() || *stop != '\0' || errno != 0 || !std::isfinite(value) || value <= 0.0) {
      throw ParameterError(fmt::format("hull '{}': {} = '{}' is not a positive length in metres", spec, key, number));
    }
    values[key] = value;
    start = end + 1;
  }
  for (const auto& k : keys) {
    if (values.count(k) == 0) throw ParameterError(fmt::format("hull '{}': missing parameter {}=...", spec, k));
  }
  return values;
}

}  // namespace

std::string hull_file_extension(const std::string& spec) {
  std::string ext = std::filesystem::path(spec).extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

HullInput parse_hull(const std::string& spec, const std::string& data_dir, double draft) {
  HullInput in;
  const std::string head = spec.substr(0, spec.find(':'));
  const std::string rest = spec.find(':') == std::string::npos ? "" : spec.substr(spec.find(':') + 1);
  if (spec == "wigley") {
    in.surface = std::make_shared<geometry::WigleyHull>();
    // Issue 5's default loading for the Wigley: centre of gravity on the calm waterline (KG = T).
    in.default_kg = in.surface->particulars().draft;
    return in;
  }
  if (spec == "wigley-parabolic") {
    in.surface = std::make_shared<geometry::ParabolicWigleyHull>();
    in.default_kg = in.surface->particulars().draft;
    return in;
  }
  if (spec == "s175") {
    in.surface = geometry::make_s175_hull(data_dir);
    in.default_kg = geometry::S175LoadingData{}.vcg_above_base;
    return in;
  }
  if (head == "hemisphere" && !rest.empty()) {
    const auto v = parse_parameters(spec, rest, {"radius"});
    in.surface = std::make_shared<geometry::Hemisphere>(v.at("radius"));
    return in;
  }
  if (head == "cylinder" && !rest.empty()) {
    const auto v = parse_parameters(spec, rest, {"radius", "draft"});
    in.surface = std::make_shared<geometry::TruncatedCylinder>(v.at("radius"), v.at("draft"));
    return in;
  }
  const std::filesystem::path path(spec);
  const std::string ext = hull_file_extension(spec);
  if (ext == ".gdf" || ext == ".stl" || ext == ".dat" || ext == ".csv") {
    if (!std::filesystem::exists(path)) {
      throw ParameterError(fmt::format("hull '{}': no such file", spec));
    }
    if (ext == ".csv") {
      if (!(draft > 0.0)) {
        throw ParameterError(fmt::format(
            "hull '{}': an offsets table needs --draft T (its z is measured above the baseline, x from "
            "midship positive forward)", spec));
      }
      geometry::OffsetsCsvOptions options;
      options.baseline_to_waterline = draft;
      geometry::OffsetsTable table = geometry::read_offsets_csv(spec, options);
      double beam = 0.0;
      double top = 0.0;
      for (const auto& st : table.stations) {
        for (const auto& p : st.points) {
          beam = std::max(beam, 2.0 * p.x());
          top = std::max(top, p.y());
        }
      }
      table.particulars = {table.stations.back().x - table.stations.front().x, beam, draft, top + draft};
      in.surface = std::make_shared<geometry::OffsetsHull>(std::move(table));
      in.draft_applied = true;
    } else {
      in.mesh = geometry::read_mesh(spec);
      // Hydrostatics and clipping need a closed body (or one closed by the waterplane z = 0 or the
      // symmetry plane) with outward normals.
      geometry::check_mesh(in.mesh, geometry::MeshCheckOptions::closed());
    }
    return in;
  }
  throw ParameterError(fmt::format("unknown hull '{}'; {}", spec, valid_forms));
}

}  // namespace seakeep::cli
