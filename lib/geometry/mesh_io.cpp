// SPDX-License-Identifier: Apache-2.0
#include <seakeep/geometry/mesh_io.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <unordered_map>

#include <fmt/format.h>

#include <seakeep/core/error.hpp>
#include <seakeep/geometry/mesh_check.hpp>

namespace seakeep::geometry {

namespace {

// ---------------------------------------------------------------------------------------------
// Text input

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "cannot open the file for reading (does it exist?)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), 0, "read error");
  return data;
}

/// Lines of a text file without their terminators ("\n" or "\r\n"); line k is number k + 1.
std::vector<std::string_view> split_lines(const std::string& data) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < data.size()) {
    std::size_t end = data.find('\n', start);
    if (end == std::string::npos) end = data.size();
    std::size_t stop = end;
    if (stop > start && data[stop - 1] == '\r') --stop;
    lines.emplace_back(data.data() + start, stop - start);
    start = end + 1;
  }
  return lines;
}

bool is_separator(char c, bool comma) {
  return std::isspace(static_cast<unsigned char>(c)) != 0 || (comma && c == ',');
}

std::vector<std::string_view> split_tokens(std::string_view line, bool comma = false) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i], comma)) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_separator(line[i], comma)) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

/// A finite real number, the whole token; Fortran's D exponent (1.5D+02) is accepted.
bool parse_double(std::string_view token, double& value) {
  std::string text(token);
  for (char& c : text) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

bool parse_int(std::string_view token, long& value) {
  const std::string text(token);
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtol(text.c_str(), &end, 10);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

std::string quoted(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  if (token.size() <= max_shown) return fmt::format("'{}'", token);
  return fmt::format("'{}...'", token.substr(0, max_shown));
}

/// A whitespace-separated token stream over lines, for formats whose values may be arranged
/// freely on lines (.gdf coordinates, ASCII STL).
class TokenStream {
 public:
  TokenStream(const std::vector<std::string_view>& lines, std::size_t first_line, bool comma)
      : lines_(lines), next_line_(first_line), comma_(comma) {}

  /// Next token; false at the end of the file.
  bool next(std::string_view& token, long& line) {
    while (pos_ >= tokens_.size()) {
      if (next_line_ >= lines_.size()) return false;
      tokens_ = split_tokens(lines_[next_line_], comma_);
      pos_ = 0;
      ++next_line_;
    }
    token = tokens_[pos_++];
    line = static_cast<long>(next_line_);
    return true;
  }
  /// Drops the rest of the current line.
  void skip_line() { pos_ = tokens_.size(); }
  /// Number of the last line read (the last line of the file once the stream is exhausted).
  [[nodiscard]] long last_line() const { return static_cast<long>(std::max<std::size_t>(next_line_, 1)); }

 private:
  const std::vector<std::string_view>& lines_;
  std::size_t next_line_;
  bool comma_;
  std::vector<std::string_view> tokens_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Assembling a mesh from per-panel corner coordinates

/// Panels as listed in a file: four corners each (a triangle repeats one), and where each panel
/// is in the file (a line, or for binary STL a byte offset).
struct RawPanels {
  std::vector<Vec3> corners;
  std::vector<long> lines;         ///< 1-based line of each panel (0 for binary files)
  std::vector<long> byte_offsets;  ///< byte offset of each panel (binary files only)

  [[nodiscard]] std::size_t size() const { return lines.size(); }
  void add(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, long line,
           long offset = -1) {
    corners.insert(corners.end(), {a, b, c, d});
    lines.push_back(line);
    if (offset >= 0) byte_offsets.push_back(offset);
  }
};

/// Where panel p is, for messages: "file:line: panel p" or "file: facet p (byte offset o)".
[[noreturn]] void fail_at_panel(const std::string& file, const RawPanels& raw, std::size_t p,
                                const std::string& what) {
  if (!raw.byte_offsets.empty()) {
    throw InputError(file, 0, fmt::format("facet {} (byte offset {}): {}", p, raw.byte_offsets[p], what));
  }
  throw InputError(file, raw.lines[p], fmt::format("panel {}: {}", p, what));
}

double corner_diagonal(const std::vector<Vec3>& corners) {
  if (corners.empty()) return 0.0;
  Vec3 lo = corners.front(), hi = corners.front();
  for (const Vec3& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  return (hi - lo).norm();
}

/// Makes a symmetric half mesh lie on the positive side of the plane coordinate[axis] = 0,
/// mirroring it (and reversing the corner order, to keep the normals outward) if it lies on the
/// negative side; a half mesh on both sides is an error.
void to_positive_half(RawPanels& raw, int axis, double tol, const std::string& file,
                      const std::string& flag) {
  const char name = "xyz"[axis];
  long first_positive = -1, first_negative = -1;
  for (std::size_t p = 0; p < raw.size(); ++p) {
    bool positive = false, negative = false;
    for (int k = 0; k < 4; ++k) {
      const double v = raw.corners[4 * p + static_cast<std::size_t>(k)][axis];
      positive = positive || v > tol;
      negative = negative || v < -tol;
    }
    if (positive && negative) {
      fail_at_panel(file, raw, p,
                    fmt::format("{} declares {} = 0 a plane of symmetry, so the panels must all "
                                "lie on one side of it (the half to be mirrored), but this panel "
                                "crosses {} = 0",
                                flag, name, name));
    }
    if (positive && first_positive < 0) first_positive = static_cast<long>(p);
    if (negative && first_negative < 0) first_negative = static_cast<long>(p);
  }
  if (first_positive >= 0 && first_negative >= 0) {
    fail_at_panel(file, raw, static_cast<std::size_t>(std::max(first_positive, first_negative)),
                  fmt::format("{} declares {} = 0 a plane of symmetry, so the panels must all lie on "
                              "one side of it (the half to be mirrored), but panel {} lies at {} > 0 "
                              "and panel {} at {} < 0",
                              flag, name, first_positive, name, first_negative, name));
  }
  if (first_negative < 0) return;
  for (std::size_t p = 0; p < raw.size(); ++p) {
    Vec3* c = &raw.corners[4 * p];
    for (int k = 0; k < 4; ++k) c[k][axis] = -c[k][axis];
    std::swap(c[1], c[3]);
  }
}

/// Appends the mirror image of every panel in the plane x = 0 (GDF ISX = 1).
void add_x_mirror(RawPanels& raw) {
  const std::size_t n = raw.size();
  for (std::size_t p = 0; p < n; ++p) {
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) {
      c[k] = raw.corners[4 * p + static_cast<std::size_t>(k)];
      c[k].x() = -c[k].x();
    }
    raw.add(c[0], c[3], c[2], c[1], raw.lines[p], raw.byte_offsets.empty() ? -1 : raw.byte_offsets[p]);
  }
}

/// Merges points closer than `tol` (the first of a cluster represents it); returns the index of
/// each point's representative in `unique`.
std::vector<int> merge_points(const std::vector<Vec3>& points, double tol, std::vector<Vec3>& unique) {
  struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const noexcept {
      const auto h = static_cast<std::uint64_t>(k[0]) * 73856093ULL ^
                     static_cast<std::uint64_t>(k[1]) * 19349663ULL ^
                     static_cast<std::uint64_t>(k[2]) * 83492791ULL;
      return static_cast<std::size_t>(h);
    }
  };
  const double cell = tol > 0.0 ? tol : 1.0;
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> grid;
  grid.reserve(points.size());
  std::vector<int> index(points.size());
  unique.clear();
  // Cell numbers are clamped before the conversion (a point 1e22 cells from the origin is not an
  // int64): the clamped border cells only gather far points, whose distances are still compared.
  auto cell_index = [cell](double coordinate) {
    return static_cast<std::int64_t>(std::clamp(std::floor(coordinate / cell), -4e18, 4e18));
  };
  auto cell_of = [&](const Vec3& x) {
    return std::array<std::int64_t, 3>{cell_index(x.x()), cell_index(x.y()), cell_index(x.z())};
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& x = points[i];
    const auto c = cell_of(x);
    int found = -1;
    for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx) {
      for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy) {
        for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int u : it->second) {
            if ((unique[static_cast<std::size_t>(u)] - x).norm() <= tol) {
              found = u;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(unique.size());
      unique.push_back(x);
      grid[c].push_back(found);
    }
    index[i] = found;
  }
  return index;
}

/// Merges shared corners, turns panels with a repeated corner into triangles, runs the basic
/// checks (reported by file position) and returns the mesh.
PanelMesh assemble(const std::string& file, const RawPanels& raw, Symmetry symmetry,
                   const MeshReadOptions& options) {
  if (raw.size() == 0) throw InputError(file, 0, "the file defines no panels");
  const double tol = options.relative_merge_tolerance * corner_diagonal(raw.corners);
  std::vector<Vec3> unique;
  const std::vector<int> corner_vertex = merge_points(raw.corners, tol, unique);

  PanelIndices panels(static_cast<Index>(raw.size()), 4);
  for (std::size_t p = 0; p < raw.size(); ++p) {
    int distinct[4];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const int v = corner_vertex[4 * p + static_cast<std::size_t>(k)];
      if (n == 0 || distinct[n - 1] != v) distinct[n++] = v;
    }
    while (n > 1 && distinct[n - 1] == distinct[0]) --n;
    if (n < 3 && options.check) {
      fail_at_panel(file, raw, p,
                    fmt::format("degenerate panel: only {} distinct corner{} (corners closer than "
                                "{:.3g} m are merged); a panel needs three or four",
                                n, n == 1 ? "" : "s", tol));
    }
    for (int k = 0; k < 4; ++k) {
      panels(static_cast<Index>(p), k) = k < n ? distinct[k] : (k == 3 ? -1 : distinct[0]);
    }
  }
  Points vertices(static_cast<Index>(unique.size()), 3);
  for (std::size_t v = 0; v < unique.size(); ++v) vertices.row(static_cast<Index>(v)) = unique[v].transpose();

  PanelMesh mesh = make_mesh(std::move(vertices), std::move(panels));
  mesh.symmetry = symmetry;
  if (options.check) {
    try {
      check_mesh(mesh, MeshCheckOptions::basic());
    } catch (const MeshError& e) {
      if (e.panel() < 0) throw InputError(file, 0, e.what());
      // MeshError's text starts "panel N: ", which fail_at_panel adds itself.
      std::string what = e.what();
      const std::string prefix = fmt::format("panel {}: ", e.panel());
      if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
      fail_at_panel(file, raw, static_cast<std::size_t>(e.panel()), what);
    }
  }
  mesh.source = file;
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// STL

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::uint32_t read_u32_le(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

float read_f32_le(const unsigned char* p) {
  const std::uint32_t bits = read_u32_le(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

void write_u32_le(std::ostream& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v & 0xFFu), static_cast<char>((v >> 8) & 0xFFu),
                     static_cast<char>((v >> 16) & 0xFFu), static_cast<char>((v >> 24) & 0xFFu)};
  out.write(b, 4);
}

void write_f32_le(std::ostream& out, double value) {
  const auto f = static_cast<float>(value);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  write_u32_le(out, bits);
}

constexpr std::size_t stl_header_bytes = 84;
constexpr std::size_t stl_facet_bytes = 50;

/// ASCII if it starts with "solid" and its beginning is text mentioning facets; a binary file
/// whose size matches its facet count is binary even when its header starts with "solid".
bool stl_is_ascii(const std::string& data) {
  if (data.size() >= stl_header_bytes) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    const std::uint64_t count = read_u32_le(bytes + 80);
    if (data.size() == stl_header_bytes + stl_facet_bytes * count) return false;
  }
  std::size_t i = 0;
  while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
  if (!iequals(std::string_view(data).substr(i, 5), "solid")) return false;
  const std::string_view head = std::string_view(data).substr(0, 1024);
  for (char c : head) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0 || (u < 32 && !std::isspace(u))) return false;
  }
  std::string lower(head);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  return lower.find("facet") != std::string::npos || lower.find("endsolid") != std::string::npos;
}

RawPanels parse_stl_binary(const std::string& file, const std::string& data) {
  if (data.size() < stl_header_bytes) {
    throw InputError(file, 0,
                     fmt::format("truncated binary STL: the file has {} bytes, fewer than the 84 of "
                                 "the header (80 bytes of text and a 4-byte facet count)",
                                 data.size()));
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint64_t count = read_u32_le(bytes + 80);
  const std::uint64_t expected = stl_header_bytes + stl_facet_bytes * count;
  if (data.size() < expected) {
    const std::uint64_t complete = (data.size() - stl_header_bytes) / stl_facet_bytes;
    throw InputError(file, 0,
                     fmt::format("truncated binary STL: the header declares {} facets, which need "
                                 "{} bytes, but the file has {} bytes; facet {} (byte offset {}) "
                                 "is incomplete or missing{}",
                                 count, expected, data.size(), complete,
                                 stl_header_bytes + stl_facet_bytes * complete,
                                 expected > 2 * data.size() ? " (is this an STL file at all?)" : ""));
  }
  if (data.size() > expected) {
    throw InputError(file, 0,
                     fmt::format("binary STL with {} bytes after its last facet: the header "
                                 "declares {} facets ({} bytes) but the file has {} bytes",
                                 data.size() - expected, count, expected, data.size()));
  }
  RawPanels raw;
  raw.corners.reserve(4 * count);
  for (std::uint64_t f = 0; f < count; ++f) {
    const std::size_t offset = stl_header_bytes + stl_facet_bytes * f;
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) {
        const double x = read_f32_le(bytes + offset + 12 + 12 * k + 4 * c);
        if (!std::isfinite(x)) {
          throw InputError(file, 0,
                           fmt::format("facet {} (byte offset {}): vertex {} has a non-finite "
                                       "coordinate {}; coordinates must be finite numbers",
                                       f, offset, k, x));
        }
        v[k][c] = x;
      }
    }
    raw.add(v[0], v[1], v[2], v[2], 0, static_cast<long>(offset));
  }
  return raw;
}

RawPanels parse_stl_ascii(const std::string& file, const std::string& data) {
  const auto lines = split_lines(data);
  TokenStream tokens(lines, 0, false);
  RawPanels raw;
  std::string_view token;
  long line = 0;
  std::size_t facet = 0;
  auto truncated = [&](std::string_view expected) -> InputError {
    return InputError(file, tokens.last_line(),
                      fmt::format("truncated ASCII STL: the file ends inside facet {} where {} "
                                  "was expected",
                                  facet, expected));
  };
  auto expect = [&](std::string_view keyword) {
    if (!tokens.next(token, line)) throw truncated(fmt::format("'{}'", keyword));
    if (!iequals(token, keyword)) {
      throw InputError(file, line,
                       fmt::format("facet {}: expected '{}' but found {}", facet, keyword, quoted(token)));
    }
  };
  auto number = [&](std::string_view what) {
    if (!tokens.next(token, line)) throw truncated(what);
    double value = 0.0;
    if (!parse_double(token, value)) {
      throw InputError(file, line,
                       fmt::format("facet {}: {} is {}, which is not a finite number", facet, what,
                                   quoted(token)));
    }
    return value;
  };
  bool in_solid = false;
  while (tokens.next(token, line)) {
    if (!in_solid) {
      if (!iequals(token, "solid")) {
        throw InputError(file, line,
                         fmt::format("expected 'solid' to start an ASCII STL solid but found {}",
                                     quoted(token)));
      }
      tokens.skip_line();  // the solid's name
      in_solid = true;
      continue;
    }
    if (iequals(token, "endsolid")) {
      tokens.skip_line();
      in_solid = false;
      continue;
    }
    if (!iequals(token, "facet")) {
      throw InputError(file, line,
                       fmt::format("expected 'facet' or 'endsolid' but found {}", quoted(token)));
    }
    const long facet_line = line;
    expect("normal");
    for (const char* c : {"normal x", "normal y", "normal z"}) number(c);
    expect("outer");
    expect("loop");
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      expect("vertex");
      for (int c = 0; c < 3; ++c) v[k][c] = number(fmt::format("vertex {} {}", k, "xyz"[c]));
    }
    if (!tokens.next(token, line)) throw truncated("'endloop'");
    if (!iequals(token, "endloop")) {
      throw InputError(file, line,
                       fmt::format("facet {}: expected 'endloop' after three vertices but found {} "
                                   "(only triangular facets are valid STL)",
                                   facet, quoted(token)));
    }
    expect("endfacet");
    raw.add(v[0], v[1], v[2], v[2], facet_line);
    ++facet;
  }
  if (in_solid) {
    throw InputError(file, tokens.last_line(),
                     fmt::format("truncated ASCII STL: the file ends after {} facets without "
                                 "'endsolid'",
                                 facet));
  }
  return raw;
}

// ---------------------------------------------------------------------------------------------
// Writers

std::ofstream open_for_writing(const std::filesystem::path& path, bool binary = false) {
  std::ofstream out(path, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!out) throw Error(fmt::format("{}: cannot open the file for writing", path.string()));
  return out;
}

void finish_writing(std::ofstream& out, const std::filesystem::path& path) {
  out.close();
  if (!out) throw Error(fmt::format("{}: write error", path.string()));
}

void verify_indices(const PanelMesh& mesh) {
  const Index nv = mesh.vertex_count();
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    for (int k = 0; k < mesh.corner_count(p); ++k) {
      const int v = mesh.panels(p, k);
      SEAKEEP_VERIFY(v >= 0 && v < nv,
                     "panel {}: corner {} has vertex index {}, but the mesh has {} vertices", p, k,
                     v, nv);
    }
  }
}

std::string vtk_name(const std::string& name) {
  std::string out = name.empty() ? std::string("field") : name;
  for (char& c : out) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

GdfFile read_gdf_file(const std::filesystem::path& path, const MeshReadOptions& options) {
  const std::string file = path.string();
  const std::string data = read_bytes(path);
  const auto lines = split_lines(data);
  GdfFile gdf;
  if (lines.size() < 4) {
    throw InputError(file, static_cast<long>(std::max<std::size_t>(lines.size(), 1)),
                     fmt::format("truncated GDF header: the file has {} line{}, but a GDF file "
                                 "starts with 4 (title; ULEN GRAV; ISX ISY; NPAN)",
                                 lines.size(), lines.size() == 1 ? "" : "s"));
  }
  gdf.title = std::string(lines[0]);
  {
    const auto t = split_tokens(lines[1], true);
    if (t.size() < 2 || !parse_double(t[0], gdf.ulen) || !parse_double(t[1], gdf.gravity)) {
      throw InputError(file, 2, "expected 'ULEN GRAV' (two numbers: the characteristic length "
                                "[m] and gravity [m/s²])");
    }
    if (!(gdf.ulen > 0.0) || !(gdf.gravity > 0.0)) {
      throw InputError(file, 2,
                       fmt::format("ULEN = {} and GRAV = {} must both be positive", gdf.ulen, gdf.gravity));
    }
  }
  {
    const auto t = split_tokens(lines[2], true);
    long isx = 0, isy = 0;
    if (t.size() < 2 || !parse_int(t[0], isx) || !parse_int(t[1], isy) || isx < 0 || isx > 1 ||
        isy < 0 || isy > 1) {
      throw InputError(file, 3, "expected 'ISX ISY' (two symmetry flags, each 0 or 1)");
    }
    gdf.isx = static_cast<int>(isx);
    gdf.isy = static_cast<int>(isy);
  }
  long npan = 0;
  {
    const auto t = split_tokens(lines[3], true);
    if (t.empty() || !parse_int(t[0], npan) || npan < 1) {
      throw InputError(file, 4,
                       fmt::format("expected NPAN, the number of panels (a positive integer), but "
                                   "found {}",
                                   t.empty() ? std::string("an empty line") : quoted(t[0])));
    }
  }
  // A panel is 12 numbers, at least 23 bytes: a count that the rest of the file could not hold
  // even at one byte per panel is refused before anything is sized by it (found by fuzzing: NPAN
  // near 2^62 overflowed 4 * NPAN, and NPAN = 1e9 asked for 96 GB).
  const std::size_t body_bytes =
      lines.size() > 4 ? data.size() - static_cast<std::size_t>(lines[4].data() - data.data()) : 0;
  if (static_cast<unsigned long>(npan) > body_bytes) {
    throw InputError(file, 4,
                     fmt::format("NPAN = {} panels cannot fit in the {} bytes after line 4 (each "
                                 "panel is 12 coordinates): the file is truncated or NPAN is wrong",
                                 npan, body_bytes));
  }
  TokenStream tokens(lines, 4, true);
  RawPanels raw;
  raw.corners.reserve(4 * std::min(static_cast<std::size_t>(npan), body_bytes / 23 + 1));
  static constexpr const char* axis_name[3] = {"x", "y", "z"};
  for (long p = 0; p < npan; ++p) {
    Vec3 c[4];
    long panel_line = 0;
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        std::string_view token;
        long line = 0;
        if (!tokens.next(token, line)) {
          const long read = 12 * p + 3 * k + a;
          throw InputError(file, tokens.last_line(),
                           fmt::format("truncated GDF: NPAN = {} panels need {} coordinates (12 "
                                       "per panel), but the file ends after {}, in panel {} ({} "
                                       "more panel{} expected)",
                                       npan, 12 * npan, read, p, npan - p,
                                       npan - p == 1 ? "" : "s"));
        }
        if (k == 0 && a == 0) panel_line = line;
        if (!parse_double(token, c[k][a])) {
          throw InputError(file, line,
                           fmt::format("panel {}, vertex {}: coordinate {} is {}, which is not a "
                                       "finite number",
                                       p, k + 1, axis_name[a], quoted(token)));
        }
      }
    }
    raw.add(c[0], c[1], c[2], c[3], panel_line);
  }
  {
    std::string_view token;
    long line = 0;
    if (tokens.next(token, line)) {
      throw InputError(file, line,
                       fmt::format("unexpected data {} after the {} panels that NPAN on line 4 "
                                   "declares: NPAN must count every panel",
                                   quoted(token), npan));
    }
  }
  const double tol = options.relative_merge_tolerance * corner_diagonal(raw.corners);
  if (gdf.isy == 1) to_positive_half(raw, 1, tol, file, "ISY = 1");
  if (gdf.isx == 1) {
    to_positive_half(raw, 0, tol, file, "ISX = 1");
    add_x_mirror(raw);
  }
  gdf.mesh = assemble(file, raw, gdf.isy == 1 ? Symmetry::port_starboard : Symmetry::none, options);
  return gdf;
}

PanelMesh read_gdf(const std::filesystem::path& path, const MeshReadOptions& options) {
  return read_gdf_file(path, options).mesh;
}

PanelMesh read_stl(const std::filesystem::path& path, const MeshReadOptions& options) {
  const std::string file = path.string();
  const std::string data = read_bytes(path);
  if (data.empty()) throw InputError(file, 0, "the file is empty");
  const RawPanels raw = stl_is_ascii(data) ? parse_stl_ascii(file, data) : parse_stl_binary(file, data);
  return assemble(file, raw, Symmetry::none, options);
}

PanelMesh read_nemoh(const std::filesystem::path& path, const MeshReadOptions& options) {
  const std::string file = path.string();
  const std::string data = read_bytes(path);
  const auto lines = split_lines(data);
  std::size_t i = 0;
  auto next_nonblank = [&]() {
    while (i < lines.size() && split_tokens(lines[i], true).empty()) ++i;
    return i < lines.size();
  };
  if (!next_nonblank()) throw InputError(file, 0, "the file is empty: expected the header '2 ISYM'");
  long isym = 0;
  {
    const auto t = split_tokens(lines[i], true);
    long flag = 0;
    if (t.size() < 2 || !parse_int(t[0], flag) || !parse_int(t[1], isym) || (isym != 0 && isym != 1)) {
      throw InputError(file, static_cast<long>(i + 1),
                       "expected the header '2 ISYM' (two integers; ISYM = 1 for a mesh symmetric "
                       "about y = 0, 0 otherwise)");
    }
    ++i;
  }
  // The next non-blank line's number and tokens; the end of the file there is a truncation.
  auto next_record = [&](long& line, std::size_t count, const char* items, const char* terminator) {
    if (!next_nonblank()) {
      throw InputError(file, static_cast<long>(lines.size()),
                       fmt::format("truncated Nemoh mesh: the file ends after {} {} without the "
                                   "terminator {} that ends the list",
                                   count, items, terminator));
    }
    line = static_cast<long>(i + 1);
    return split_tokens(lines[i++], true);
  };
  std::vector<Vec3> vertices;
  while (true) {
    long line = 0;
    const auto t = next_record(line, vertices.size(), "vertices", "(a line '0 0. 0. 0.')");
    long index = 0;
    if (!parse_int(t[0], index)) {
      throw InputError(file, line,
                       fmt::format("expected a vertex line 'index x y z' (or the terminator '0 0. 0. "
                                   "0.'), but the index {} is not an integer",
                                   quoted(t[0])));
    }
    if (index == 0) break;
    if (t.size() < 4) {
      throw InputError(file, line,
                       fmt::format("vertex {}: expected 'index x y z' (4 values) but found {}",
                                   vertices.size() + 1, t.size()));
    }
    Vec3 x;
    for (int a = 0; a < 3; ++a) {
      if (!parse_double(t[static_cast<std::size_t>(a) + 1], x[a])) {
        throw InputError(file, line,
                         fmt::format("vertex {}: coordinate {} is {}, which is not a finite number",
                                     vertices.size() + 1, "xyz"[a], quoted(t[static_cast<std::size_t>(a) + 1])));
      }
    }
    vertices.push_back(x);
  }
  const long nv = static_cast<long>(vertices.size());
  RawPanels raw;
  while (true) {
    long line = 0;
    const auto t = next_record(line, raw.size(), "panels", "'0 0 0 0'");
    long first = 0;
    if (parse_int(t[0], first) && first == 0) break;
    if (t.size() < 4) {
      throw InputError(file, line,
                       fmt::format("panel {}: expected four vertex indices (a triangle repeats "
                                   "one) but found {} value{}",
                                   raw.size(), t.size(), t.size() == 1 ? "" : "s"));
    }
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) {
      long v = 0;
      const auto& token = t[static_cast<std::size_t>(k)];
      if (!parse_int(token, v)) {
        throw InputError(file, line,
                         fmt::format("panel {}: vertex index {} is not an integer", raw.size(),
                                     quoted(token)));
      }
      if (v < 1 || v > nv) {
        throw InputError(file, line,
                         fmt::format("panel {}: corner {} has vertex index {}, but the file "
                                     "defines {} vertices (valid: 1 to {})",
                                     raw.size(), k + 1, v, nv, nv));
      }
      c[k] = vertices[static_cast<std::size_t>(v - 1)];
    }
    raw.add(c[0], c[1], c[2], c[3], line);
  }
  // Corners are re-merged by position: Nemoh meshes often repeat the vertices of a seam.
  if (isym == 1) {
    const double tol = options.relative_merge_tolerance * corner_diagonal(raw.corners);
    to_positive_half(raw, 1, tol, file, "ISYM = 1");
  }
  return assemble(file, raw, isym == 1 ? Symmetry::port_starboard : Symmetry::none, options);
}

PanelMesh read_mesh(const std::filesystem::path& path, const MeshReadOptions& options) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  if (ext == ".gdf") return read_gdf(path, options);
  if (ext == ".stl") return read_stl(path, options);
  if (ext == ".dat") return read_nemoh(path, options);
  throw InputError(path.string(), 0,
                   fmt::format("unknown mesh file extension '{}': valid are .gdf (WAMIT), .stl "
                               "(ASCII or binary STL) and .dat (Nemoh)",
                               ext));
}

void write_gdf(const std::filesystem::path& path, const PanelMesh& mesh, double ulen,
               double gravity, const std::string& title) {
  verify_indices(mesh);
  SEAKEEP_VERIFY(ulen > 0.0 && gravity > 0.0, "write_gdf: ULEN = {} and GRAV = {} must be positive",
                 ulen, gravity);
  auto out = open_for_writing(path);
  std::string header = title.empty() ? fmt::format("seakeep mesh {}", mesh.source) : title;
  std::replace(header.begin(), header.end(), '\n', ' ');
  out << header << '\n';
  out << fmt::format("{} {}   ULEN GRAV\n", ulen, gravity);
  out << fmt::format("0 {}   ISX ISY\n", mesh.symmetry == Symmetry::port_starboard ? 1 : 0);
  out << mesh.panel_count() << '\n';
  for (Index p = 0; p < mesh.panel_count(); ++p) {
    for (int k = 0; k < 4; ++k) {
      const Vec3 x = mesh.corner(p, mesh.is_triangle(p) && k == 3 ? 2 : k);
      out << fmt::format("{} {} {}\n", x.x(), x.y(), x.z());
    }
  }
  finish_writing(out, path);
}

void write_stl(const std::filesystem::path& path, const PanelMesh& mesh, StlFormat format) {
  verify_indices(mesh);
  const PanelMesh whole = full_mesh(mesh);
  std::vector<std::array<Vec3, 3>> facets;
  facets.reserve(static_cast<std::size_t>(2 * whole.panel_count()));
  for (Index p = 0; p < whole.panel_count(); ++p) {
    facets.push_back({whole.corner(p, 0), whole.corner(p, 1), whole.corner(p, 2)});
    if (!whole.is_triangle(p)) facets.push_back({whole.corner(p, 0), whole.corner(p, 2), whole.corner(p, 3)});
  }
  auto normal_of = [](const std::array<Vec3, 3>& f) {
    const Vec3 n = (f[1] - f[0]).cross(f[2] - f[0]);
    const double len = n.norm();
    return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  };
  if (format == StlFormat::binary) {
    SEAKEEP_VERIFY(facets.size() <= 0xFFFFFFFFu, "write_stl: {} facets exceed binary STL's limit",
                   facets.size());
    auto out = open_for_writing(path, true);
    char header[80] = {};
    const std::string text = "seakeep binary STL, metres";  // must not start with "solid"
    std::memcpy(header, text.data(), text.size());
    out.write(header, sizeof header);
    write_u32_le(out, static_cast<std::uint32_t>(facets.size()));
    for (const auto& f : facets) {
      const Vec3 n = normal_of(f);
      for (int c = 0; c < 3; ++c) write_f32_le(out, n[c]);
      for (const Vec3& v : f) {
        for (int c = 0; c < 3; ++c) write_f32_le(out, v[c]);
      }
      const char attribute[2] = {0, 0};
      out.write(attribute, 2);
    }
    finish_writing(out, path);
    return;
  }
  auto out = open_for_writing(path);
  out << "solid seakeep\n";
  for (const auto& f : facets) {
    const Vec3 n = normal_of(f);
    out << fmt::format("  facet normal {} {} {}\n    outer loop\n", n.x(), n.y(), n.z());
    for (const Vec3& v : f) out << fmt::format("      vertex {} {} {}\n", v.x(), v.y(), v.z());
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid seakeep\n";
  finish_writing(out, path);
}

void write_vtk(const std::filesystem::path& path, const PanelMesh& mesh,
               const std::vector<VtkScalarField>& scalars,
               const std::vector<VtkVectorField>& vectors) {
  verify_indices(mesh);
  const Index np = mesh.panel_count();
  for (const auto& [name, values] : scalars) {
    SEAKEEP_VERIFY(values.size() == np, "write_vtk: scalar field '{}' has {} values, but the mesh has {} panels",
                   name, values.size(), np);
  }
  for (const auto& [name, values] : vectors) {
    SEAKEEP_VERIFY(values.rows() == np, "write_vtk: vector field '{}' has {} rows, but the mesh has {} panels",
                   name, values.rows(), np);
  }
  auto out = open_for_writing(path);
  std::string title = mesh.source.empty() ? std::string("seakeep panel mesh") : "seakeep panel mesh " + mesh.source;
  std::replace(title.begin(), title.end(), '\n', ' ');
  if (title.size() > 255) title.resize(255);  // the legacy format's title limit
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  out << fmt::format("POINTS {} double\n", mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    out << fmt::format("{} {} {}\n", mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  }
  Index size = 0;
  for (Index p = 0; p < np; ++p) size += 1 + mesh.corner_count(p);
  out << fmt::format("POLYGONS {} {}\n", np, size);
  for (Index p = 0; p < np; ++p) {
    if (mesh.is_triangle(p)) {
      out << fmt::format("3 {} {} {}\n", mesh.panels(p, 0), mesh.panels(p, 1), mesh.panels(p, 2));
    } else {
      out << fmt::format("4 {} {} {} {}\n", mesh.panels(p, 0), mesh.panels(p, 1), mesh.panels(p, 2),
                         mesh.panels(p, 3));
    }
  }
  if (!scalars.empty() || !vectors.empty()) {
    out << fmt::format("CELL_DATA {}\n", np);
    for (const auto& [name, values] : scalars) {
      out << fmt::format("SCALARS {} double 1\nLOOKUP_TABLE default\n", vtk_name(name));
      for (Index p = 0; p < np; ++p) out << fmt::format("{}\n", values[p]);
    }
    for (const auto& [name, values] : vectors) {
      out << fmt::format("VECTORS {} double\n", vtk_name(name));
      for (Index p = 0; p < np; ++p) {
        out << fmt::format("{} {} {}\n", values(p, 0), values(p, 1), values(p, 2));
      }
    }
  }
  finish_writing(out, path);
}

}  // namespace seakeep::geometry
