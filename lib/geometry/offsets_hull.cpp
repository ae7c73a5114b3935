// SPDX-License-Identifier: Apache-2.0
#include <seakeep/geometry/offsets_hull.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

#include <seakeep/core/error.hpp>

namespace seakeep::geometry {

namespace {

// ---------------------------------------------------------------------------------------------
// CSV parsing

constexpr const char* csv_columns = "section_id, x, point_index, half_breadth_y, z_above_baseline";
// Half-breadth accepted as "on the centre plane" at the keel end of a section [m]; the data are
// written to 0.1 mm (ShipX float32 with 4 decimals), so 1e-6 m only absorbs round-off.
constexpr double centreline_tolerance = 1e-6;
// Two rows of one section must share x to this tolerance [m] (same written value).
constexpr double same_x_tolerance = 1e-6;
// Largest |coordinate| accepted [m]. No hull spans 100 km; beyond that a value is a typing or unit
// error, and girths 1e16 times a segment length lose the resolution of the arc-length
// parametrisation (found by fuzzing: a half-breadth of 1e16 m gave NaN surface points).
constexpr double max_offset_coordinate = 1e5;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

bool parse_long(const std::string& text, long& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtol(text.c_str(), &end, 10);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

struct RawRow {
  long line = 0;
  double x = 0.0;
  long index = 0;
  double y = 0.0;
  double z = 0.0;
};

struct RawSection {
  std::string id;
  std::vector<RawRow> rows;
};

// ---------------------------------------------------------------------------------------------
// Shape-preserving piecewise-cubic Hermite interpolation (PCHIP). Slopes as in Fritsch & Butland
// (1984) / Moler's pchip and boost::math::interpolators::pchip (Boost 1.74): the weighted harmonic
// mean of the neighbouring secants, zero at a local extremum, the one-sided secant at the ends.
// On every interval the cubic stays between its end values, so interpolated half-breadths of
// non-negative data are never negative and never exceed the data.

double pchip_interior_slope(double h0, double h1, double d0, double d1) {
  if (d0 == 0.0 || d1 == 0.0 || (d0 > 0.0) != (d1 > 0.0)) return 0.0;
  const double w1 = 2.0 * h1 + h0;
  const double w2 = h1 + 2.0 * h0;
  return (w1 + w2) / (w1 / d0 + w2 / d1);
}

std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::vector<double> secant(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) secant[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  d[0] = secant[0];
  d[n - 1] = secant[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i)
    d[i] = pchip_interior_slope(x[i] - x[i - 1], x[i + 1] - x[i], secant[i - 1], secant[i]);
  return d;
}

double hermite(double t, double h, double y0, double y1, double d0, double d1) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * h * d0 +
         (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * h * d1;
}

// Index i of the interval [x[i], x[i+1]] holding xq (clamped to the end intervals).
std::size_t interval(const std::vector<double>& x, double xq) {
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  const auto i = static_cast<std::ptrdiff_t>(it - x.begin()) - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(x.size()) - 2));
}

// Samples per polyline segment when measuring the girth of the interpolated section: 8 chords
// per segment put the chord-sum error below 1e-4 of the girth for the S175 sections (the
// curvature of a PCHIP segment is bounded by its secant change), far below the digitisation.
constexpr int girth_samples_per_segment = 8;
// Spacing of the added straight nodes of the deck extension [m]: the 1 m waterline spacing of
// the S175 body plan.
constexpr double extension_step = 1.0;
// Cap on the nodes of one straight piece of the extension: a deck far above a section (a mistyped
// z in the table) must not become millions of nodes (found by fuzzing: z = 750000 m made the
// constructor run for minutes). 64 keeps the 1 m spacing for extensions up to 64 m.
constexpr double max_extension_nodes = 64.0;

// A section polyline keel → deck, with consecutive duplicates removed.
struct Polyline {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::size_t> data_node;  // index in `points` of each table point
};

Polyline extended_polyline(const OffsetsStation& station, double deck_z, double y_cap) {
  Polyline poly;
  for (const auto& p : station.points) {
    if (poly.points.empty() || (p - poly.points.back()).norm() > 1e-9) poly.points.push_back(p);
    poly.data_node.push_back(poly.points.size() - 1);
  }
  SEAKEEP_VERIFY(poly.points.size() >= 2,
                 "offsets station '{}' at x = {} m: all its points coincide; a section needs two "
                 "distinct points", station.label, station.x);
  const Eigen::Vector2d top = poly.points.back();
  SEAKEEP_VERIFY(deck_z >= top.y() - 1e-9,
                 "offsets station '{}' at x = {} m reaches z = {} m, above the deck z = {} m; "
                 "the deck must be at or above every section's top",
                 station.label, station.x, top.y(), deck_z);
  if (deck_z <= top.y() + 1e-9) return poly;
  // Deck extension: continue the top segment's flare dy/dz straight up (never inward:
  // tumblehome is not extrapolated), with the half-breadth capped at y_cap (the moulded
  // half-breadth B/2: a hull is nowhere wider than its moulded breadth), then wall-sided.
  const Eigen::Vector2d below = poly.points[poly.points.size() - 2];
  const double dz = top.y() - below.y();
  const double slope = dz > 1e-9 ? std::max(0.0, (top.x() - below.x()) / dz) : 0.0;
  const double cap = std::max(y_cap, top.x());
  double z_corner = deck_z;
  if (slope > 0.0 && top.x() + slope * (deck_z - top.y()) > cap)
    z_corner = top.y() + (cap - top.x()) / slope;
  const auto add_straight = [&poly](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double length = (b - a).norm();
    if (length <= 1e-9) return;
    const int n = static_cast<int>(std::clamp(std::ceil(length / extension_step - 1e-9), 1.0, max_extension_nodes));
    for (int i = 1; i <= n; ++i) poly.points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  };
  const Eigen::Vector2d corner(std::min(cap, top.x() + slope * (z_corner - top.y())), z_corner);
  add_straight(top, corner);
  add_straight(corner, Eigen::Vector2d(corner.x(), deck_z));
  return poly;
}

// The section as PCHIP functions of normalised girth length v: a first PCHIP in chord length
// through the polyline, sampled finely to measure its arc length, then the final PCHIP in arc
// length through those samples (which include the polyline nodes, so the data lie on it).
OffsetsHull::SectionCurve girth_curve(const Polyline& poly, std::vector<double>& data_v) {
  const std::size_t n = poly.points.size();
  std::vector<double> t(n, 0.0), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = poly.points[i].x();
    z[i] = poly.points[i].y();
    if (i > 0) t[i] = t[i - 1] + (poly.points[i] - poly.points[i - 1]).norm();
  }
  const auto dy = pchip_slopes(t, y);
  const auto dz = pchip_slopes(t, z);
  OffsetsHull::SectionCurve c;
  const int m = girth_samples_per_segment;
  c.v.reserve((n - 1) * m + 1);
  double s = 0.0;
  Eigen::Vector2d previous(y[0], z[0]);
  c.v.push_back(0.0);
  c.y.push_back(y[0]);
  c.z.push_back(z[0]);
  std::vector<double> node_s(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    for (int k = 1; k <= m; ++k) {
      Eigen::Vector2d p;
      if (k == m) {
        p = Eigen::Vector2d(y[i + 1], z[i + 1]);
      } else {
        const double tau = static_cast<double>(k) / m;
        p = Eigen::Vector2d(std::max(0.0, hermite(tau, h, y[i], y[i + 1], dy[i], dy[i + 1])),
                            hermite(tau, h, z[i], z[i + 1], dz[i], dz[i + 1]));
      }
      s += (p - previous).norm();
      previous = p;
      c.v.push_back(s);
      c.y.push_back(p.x());
      c.z.push_back(p.y());
    }
    node_s[i + 1] = s;
  }
  for (auto& v : c.v) v /= s;
  c.v.back() = 1.0;
  c.dy = pchip_slopes(c.v, c.y);
  c.dz = pchip_slopes(c.v, c.z);
  data_v.clear();
  for (const std::size_t node : poly.data_node) data_v.push_back(node_s[node] / s);
  return c;
}

std::string describe_station(const OffsetsStation& st, std::size_t i) {
  return st.label.empty() ? fmt::format("offsets station {} (x = {} m)", i, st.x)
                          : fmt::format("offsets station '{}' (x = {} m)", st.label, st.x);
}

}  // namespace

// -----------------------------------------------------------------------------------------------

OffsetsTable read_offsets_csv(const std::string& path, const OffsetsCsvOptions& options) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the offsets file for reading");

  std::vector<RawSection> sections;
  std::string text;
  long line_no = 0;
  bool header_allowed = true;
  while (std::getline(in, text)) {
    ++line_no;
    const std::string line = trim(text);
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split_csv(line);
    double probe = 0.0;
    if (header_allowed && !fields.empty() && !parse_double(fields[0], probe) &&
        std::none_of(fields.begin(), fields.end(), [&probe](const std::string& f) { return parse_double(f, probe); })) {
      header_allowed = false;  // one column-name row before the data
      continue;
    }
    header_allowed = false;
    if (fields.size() != 5)
      throw InputError(path, line_no,
                       fmt::format("expected 5 comma-separated columns ({}), found {}", csv_columns,
                                   fields.size()));
    RawRow row;
    row.line = line_no;
    static constexpr const char* names[] = {"section_id", "x", "point_index", "half_breadth_y",
                                            "z_above_baseline"};
    double* targets[] = {nullptr, &row.x, nullptr, &row.y, &row.z};
    for (int c : {1, 3, 4}) {
      if (!parse_double(fields[static_cast<std::size_t>(c)], *targets[c]) || !std::isfinite(*targets[c]))
        throw InputError(path, line_no,
                         fmt::format("column {} ({}) is '{}', not a finite number", c + 1, names[c],
                                     fields[static_cast<std::size_t>(c)]));
      if (std::abs(*targets[c]) > max_offset_coordinate)
        throw InputError(path, line_no,
                         fmt::format("column {} ({}) is {} m, beyond the ±{} m an offsets table may "
                                     "span (a typing or unit error?)",
                                     c + 1, names[c], *targets[c], max_offset_coordinate));
    }
    if (!parse_long(fields[2], row.index))
      throw InputError(path, line_no,
                       fmt::format("column 3 (point_index) is '{}', not an integer", fields[2]));
    if (fields[0].empty())
      throw InputError(path, line_no, "column 1 (section_id) is empty; give each section an id");
    if (row.y < 0.0)
      throw InputError(path, line_no,
                       fmt::format("negative half-breadth y = {} m; half-breadths must be >= 0 "
                                   "(the table describes the y >= 0 half of the hull)", row.y));
    if (sections.empty() || sections.back().id != fields[0]) {
      for (const auto& s : sections)
        if (s.id == fields[0])
          throw InputError(path, line_no,
                           fmt::format("section '{}' appears again (its rows started at line {}); "
                                       "the rows of a section must be contiguous",
                                       fields[0], s.rows.front().line));
      sections.push_back({fields[0], {}});
    } else {
      const RawRow& prev = sections.back().rows.back();
      if (std::abs(row.x - prev.x) > same_x_tolerance)
        throw InputError(path, line_no,
                         fmt::format("x = {} m differs from x = {} m of the previous row of section "
                                     "'{}'; every row of a section must have the same x",
                                     row.x, prev.x, fields[0]));
      if (row.index != prev.index + 1)
        throw InputError(path, line_no,
                         fmt::format("point_index {} follows {} in section '{}'; expected {} "
                                     "(consecutive point indices)",
                                     row.index, prev.index, fields[0], prev.index + 1));
    }
    sections.back().rows.push_back(row);
  }
  if (sections.empty())
    throw InputError(path, 0, fmt::format("no data rows; expected rows of {}", csv_columns));
  if (sections.size() < 2)
    throw InputError(path, sections.front().rows.front().line,
                     "only one section; a hull needs at least two stations");

  OffsetsTable table;
  table.source = path;
  table.particulars = options.particulars;
  const double sign = options.flip_x ? -1.0 : 1.0;
  for (const auto& raw : sections) {
    const long first_line = raw.rows.front().line;
    if (raw.rows.size() < 2)
      throw InputError(path, first_line,
                       fmt::format("section '{}' has {} point; a section needs at least 2 points "
                                   "(keel on the centre plane to the top)",
                                   raw.id, raw.rows.size()));
    OffsetsStation st;
    st.x = sign * raw.rows.front().x;
    st.label = raw.id;
    st.line = first_line;
    // The keel end is the lower end (the end on the centre plane when both are level).
    const RawRow& a = raw.rows.front();
    const RawRow& b = raw.rows.back();
    bool reverse = b.z < a.z || (b.z == a.z && b.y < a.y);
    const RawRow& keel = reverse ? b : a;
    if (keel.y > centreline_tolerance)
      throw InputError(path, keel.line,
                       fmt::format("section '{}' ends at its lowest point with half-breadth y = {} m; "
                                   "the keel end of a section must lie on the centre plane y = 0",
                                   raw.id, keel.y));
    st.points.reserve(raw.rows.size());
    for (const auto& r : raw.rows)
      st.points.emplace_back(r.y, r.z - options.baseline_to_waterline);
    if (reverse) std::reverse(st.points.begin(), st.points.end());
    st.points.front().x() = 0.0;
    table.stations.push_back(std::move(st));
  }
  // Station x strictly monotone along the file, either way; stored aft → fore.
  const bool increasing = table.stations[1].x > table.stations[0].x;
  for (std::size_t i = 1; i < table.stations.size(); ++i) {
    const double dx = table.stations[i].x - table.stations[i - 1].x;
    if (!(increasing ? dx > 0.0 : dx < 0.0))
      throw InputError(path, table.stations[i].line,
                       fmt::format("section '{}' at x = {} m (hull frame) does not continue the strictly "
                                   "{} station order of the sections before it (previous x = {} m); "
                                   "sections must be listed in strictly monotone x",
                                   table.stations[i].label, table.stations[i].x,
                                   increasing ? "increasing" : "decreasing", table.stations[i - 1].x));
  }
  if (!increasing) std::reverse(table.stations.begin(), table.stations.end());
  return table;
}

void validate_offsets(const OffsetsTable& table) {
  SEAKEEP_VERIFY(table.stations.size() >= 2, "offsets table '{}' has {} station(s); a hull needs at least 2",
                 table.source, table.stations.size());
  for (std::size_t i = 0; i < table.stations.size(); ++i) {
    const auto& st = table.stations[i];
    SEAKEEP_VERIFY(std::isfinite(st.x) && std::abs(st.x) <= max_offset_coordinate,
                   "{}: x is not finite or beyond ±{} m", describe_station(st, i), max_offset_coordinate);
    if (i > 0)
      SEAKEEP_VERIFY(st.x > table.stations[i - 1].x,
                     "{}: stations must have strictly increasing x (aft to fore); previous x = {} m",
                     describe_station(st, i), table.stations[i - 1].x);
    SEAKEEP_VERIFY(st.points.size() >= 2, "{}: {} point(s); a section needs at least 2",
                   describe_station(st, i), st.points.size());
    for (std::size_t j = 0; j < st.points.size(); ++j) {
      const auto& p = st.points[j];
      SEAKEEP_VERIFY(std::isfinite(p.x()) && std::isfinite(p.y()), "{}: point {} is not finite",
                     describe_station(st, i), j);
      SEAKEEP_VERIFY(std::abs(p.x()) <= max_offset_coordinate && std::abs(p.y()) <= max_offset_coordinate,
                     "{}: point {} = ({}, {}) m lies beyond the ±{} m an offsets table may span",
                     describe_station(st, i), j, p.x(), p.y(), max_offset_coordinate);
      SEAKEEP_VERIFY(p.x() >= 0.0, "{}: point {} has half-breadth {} m; half-breadths must be >= 0",
                     describe_station(st, i), j, p.x());
    }
    SEAKEEP_VERIFY(st.points.front().x() <= centreline_tolerance,
                   "{}: the first point (keel) has y = {} m; it must lie on the centre plane y = 0",
                   describe_station(st, i), st.points.front().x());
  }
}

// -----------------------------------------------------------------------------------------------

Eigen::Vector2d OffsetsHull::SectionCurve::evaluate(double vq) const {
  vq = std::clamp(vq, 0.0, 1.0);
  const std::size_t i = interval(v, vq);
  const double h = v[i + 1] - v[i];
  const double t = (vq - v[i]) / h;
  return {std::max(0.0, hermite(t, h, y[i], y[i + 1], dy[i], dy[i + 1])),
          hermite(t, h, z[i], z[i + 1], dz[i], dz[i + 1])};
}

OffsetsHull::OffsetsHull(OffsetsTable table, OffsetsHullOptions options) : table_(std::move(table)) {
  validate_offsets(table_);
  for (auto& st : table_.stations) st.points.front().x() = 0.0;  // within the centreline tolerance
  const HullParticulars& p = table_.particulars;
  SEAKEEP_VERIFY(options.bow_closure_length > 0.0 && options.stern_closure_length > 0.0,
                 "offsets hull: closure lengths must be > 0 m; got bow {} m, stern {} m",
                 options.bow_closure_length, options.stern_closure_length);
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& st : table_.stations) top = std::max(top, st.points.back().y());
  deck_z_ = std::isnan(options.deck_z) ? (p.depth > 0.0 ? p.depth - p.draft : top) : options.deck_z;
  SEAKEEP_VERIFY(std::isfinite(deck_z_), "offsets hull: deck_z = {} m is not finite", deck_z_);
  const double y_cap = std::isnan(options.max_half_breadth)
                           ? (p.beam > 0.0 ? 0.5 * p.beam : std::numeric_limits<double>::infinity())
                           : options.max_half_breadth;
  name_ = options.name.empty() ? fmt::format("offsets ({})", table_.source) : options.name;

  const std::size_t n = table_.stations.size();
  x_.reserve(n + 2);
  sections_.reserve(n + 2);
  point_v_.resize(n);
  std::vector<SectionCurve> curves;
  for (std::size_t i = 0; i < n; ++i) {
    const auto poly = extended_polyline(table_.stations[i], deck_z_, y_cap);
    curves.push_back(girth_curve(poly, point_v_[i]));
  }
  // End closures: zero-width stations a closure length beyond the end sections, keeping the end
  // section's z(v) so that the surface meets the centre plane at u = 0 and u = 1 along a
  // vertical line from the end section's keel point to the deck.
  const auto closure = [](SectionCurve c) {
    std::fill(c.y.begin(), c.y.end(), 0.0);
    std::fill(c.dy.begin(), c.dy.end(), 0.0);
    return c;
  };
  x_aft_ = table_.stations.front().x - options.stern_closure_length;
  x_fore_ = table_.stations.back().x + options.bow_closure_length;
  x_.push_back(x_aft_);
  sections_.push_back(closure(curves.front()));
  for (std::size_t i = 0; i < n; ++i) {
    x_.push_back(table_.stations[i].x);
    sections_.push_back(std::move(curves[i]));
  }
  x_.push_back(x_fore_);
  sections_.push_back(closure(sections_.back()));
}

double OffsetsHull::point_v(std::size_t station, std::size_t point) const {
  SEAKEEP_VERIFY(station < point_v_.size() && point < point_v_[station].size(),
                 "offsets hull: no point {} at station {}", point, station);
  return point_v_[station][point];
}

Vec3 OffsetsHull::point(double u, double v) const {
  // u is linear in x; across the stations y and z at fixed v are PCHIP functions of x, evaluated
  // locally (the slopes at the interval ends need only the stations either side).
  const double x = u <= 0.0 ? x_aft_ : (u >= 1.0 ? x_fore_ : x_aft_ + u * (x_fore_ - x_aft_));
  const std::size_t k = interval(x_, x);
  const std::size_t last = x_.size() - 1;
  const Eigen::Vector2d p0 = sections_[k].evaluate(v);
  const Eigen::Vector2d p1 = sections_[k + 1].evaluate(v);
  const double h = x_[k + 1] - x_[k];
  const Eigen::Vector2d secant = (p1 - p0) / h;
  Eigen::Vector2d d0 = secant, d1 = secant;
  if (k > 0) {
    const double hm = x_[k] - x_[k - 1];
    const Eigen::Vector2d sm = (p0 - sections_[k - 1].evaluate(v)) / hm;
    for (int c = 0; c < 2; ++c) d0[c] = pchip_interior_slope(hm, h, sm[c], secant[c]);
  }
  if (k + 1 < last) {
    const double hp = x_[k + 2] - x_[k + 1];
    const Eigen::Vector2d sp = (sections_[k + 2].evaluate(v) - p1) / hp;
    for (int c = 0; c < 2; ++c) d1[c] = pchip_interior_slope(h, hp, secant[c], sp[c]);
  }
  const double t = (x - x_[k]) / h;
  const double y = hermite(t, h, p0.x(), p1.x(), d0.x(), d1.x());
  const double z = hermite(t, h, p0.y(), p1.y(), d0.y(), d1.y());
  return {x, std::max(0.0, y), z};
}

// -----------------------------------------------------------------------------------------------
// S175

Vec3 S175LoadingData::cog() const {
  const HullParticulars p = s175_particulars();
  return {lcg_from_ap - 0.5 * p.length, 0.0, vcg_above_base - p.draft};
}

double S175LoadingData::lcb_x() const { return lcb_from_ap - 0.5 * s175_particulars().length; }

double S175LoadingData::vcb_z() const { return kb - s175_particulars().draft; }

HullParticulars s175_particulars() {
  // ITTC S-175 container ship (Singh & Sen 2007 Table 1; METHOD.md §9): Lpp 175 m, B 25.4 m,
  // T 9.5 m, D 15.4 m; L, B and T also in the header of data/s175_sections_shipx.csv.
  return {175.0, 25.4, 9.5, 15.4};
}

OffsetsTable read_s175_table(const std::string& data_dir) {
  OffsetsCsvOptions options;
  options.flip_x = true;  // the file's x = −87.5 m is the bow (its ORIENTATION line)
  options.particulars = s175_particulars();
  options.baseline_to_waterline = options.particulars.draft;
  return read_offsets_csv(data_dir + "/s175_sections_shipx.csv", options);
}

HullPtr make_s175_hull(const std::string& data_dir) {
  OffsetsHullOptions options;
  // Closures 1 m beyond the FP section (bulb half-breadth 1.34 m there: a nose about as long as
  // the bulb is wide) and beyond the transom section 1.66 m aft of the AP; the added volume,
  // about half an end section's area times 1 m, is < 0.05 % of the displacement.
  options.bow_closure_length = 1.0;
  options.stern_closure_length = 1.0;
  options.name = "s175 (ShipX sections, MSS 736a3d1; top slope extended from 11 m to the 15.4 m deck)";
  return std::make_shared<OffsetsHull>(read_s175_table(data_dir), options);
}

}  // namespace seakeep::geometry
