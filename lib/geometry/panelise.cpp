// SPDX-License-Identifier: Apache-2.0
// Re-panelisation of a parametric hull below a cutting surface. The wetted region is meshed in the
// hull's (u, v) parameter space with the waterline found by root finding on each station, so that
// panels follow the waterline exactly without the slivers that clipping a fixed mesh leaves.
#include <seakeep/geometry/panelise.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <boost/math/tools/roots.hpp>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>

namespace seakeep::geometry {

SurfaceElevation calm_water() {
  return [](double, double) { return 0.0; };
}

namespace {

/// Node positions of one station, bottom (keel) to top (waterline or deck).
struct Station {
  double u = 0.0;
  double v_top = 0.0;
  bool top_on_surface = true;  // false when the deck edge is below η
  std::vector<Vec3> nodes;     // hull frame
  int waterline_node = -1;     // to-deck meshes: the index in nodes of the calm waterline z = 0, else −1
};

class Mesher {
 public:
  Mesher(const HullSurface& hull, const SurfaceElevation& eta, const Pose& pose, double side,
         bool to_deck)
      : hull_(hull), eta_(eta), pose_(pose), side_(side), to_deck_(to_deck) {}

  [[nodiscard]] bool to_deck() const noexcept { return to_deck_; }
  [[nodiscard]] double side() const noexcept { return side_; }

  [[nodiscard]] Vec3 body_point(double u, double v) const {
    Vec3 p = hull_.point(u, v);
    p.y() *= side_;
    return p;
  }

  /// Height of the hull point above the cutting surface (earth frame); negative when wet.
  [[nodiscard]] double clearance(double u, double v) const {
    if (to_deck_) return -1.0;
    const Vec3 e = pose_.apply(body_point(u, v));
    return e.z() - eta_(e.x(), e.y());
  }

  /// v of the first crossing of the cutting surface going up the station from the keel.
  [[nodiscard]] double waterline_v(double u, bool* on_surface) const {
    *on_surface = true;
    if (to_deck_) {
      *on_surface = false;
      return 1.0;
    }
    constexpr int samples = 64;
    double v_lo = 0.0;
    double f_lo = clearance(u, 0.0);
    if (f_lo >= 0.0) return 0.0;  // keel on or above the surface: the station collapses
    for (int i = 1; i <= samples; ++i) {
      const double v_hi = static_cast<double>(i) / samples;
      const double f_hi = clearance(u, v_hi);
      if (f_hi >= 0.0) return refine(u, v_lo, v_hi, f_lo, f_hi);
      v_lo = v_hi;
      f_lo = f_hi;
    }
    *on_surface = false;  // deck edge under water
    return 1.0;
  }

  [[nodiscard]] double refine(double u, double a, double b, double fa, double fb) const {
    if (fb == 0.0) return b;
    std::uintmax_t iterations = 200;
    const auto f = [&](double v) { return clearance(u, v); };
    const auto tol = [](double x, double y) { return std::abs(x - y) <= 1e-15; };
    const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, iterations);
    // Take the end with the smaller residual.
    const double fr0 = std::abs(f(r.first));
    const double fr1 = std::abs(f(r.second));
    return fr0 <= fr1 ? r.first : r.second;
  }

  [[nodiscard]] double keel_root(double a, double b) const {
    const double fa = clearance(a, 0.0);
    const double fb = clearance(b, 0.0);
    std::uintmax_t iterations = 200;
    const auto f = [&](double u) { return clearance(u, 0.0); };
    const auto tol = [](double x, double y) { return std::abs(x - y) <= 1e-15; };
    const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, iterations);
    // Return the end on the wet side so that the end station keeps a wet keel point.
    return f(r.first) <= 0.0 ? r.first : r.second;
  }

 private:
  const HullSurface& hull_;
  const SurfaceElevation& eta_;
  const Pose& pose_;
  double side_;
  bool to_deck_;
};

double station_parameter(double t, StationSpacing spacing) {
  if (spacing == StationSpacing::cosine) return 0.5 * (1.0 - std::cos(pi * t));
  return t;
}

/// The wetted intervals [ua, ub] of the keel line v = 0 (the same on both sides), in increasing u.
/// Where the keel line is wet in several pieces, each piece is meshed on its own (e.g. the forefoot
/// wet in a crest beyond a dry stretch at level 4) except those beside the longest that span at most
/// `max_dropped_keel` of u each (below the resolution of any usable station spacing: e.g. the S175's
/// stern keel wet over 0.9 m aft of a dry stretch), which are left unmeshed; their extent goes to
/// *dropped.
constexpr double max_dropped_keel = 0.01;

std::vector<std::pair<double, double>> wetted_keel_ranges(const Mesher& mesher, const HullSurface& hull,
                                                          double* dropped) {
  constexpr int samples = 400;
  std::vector<double> f(samples + 1);
  for (int i = 0; i <= samples; ++i) f[static_cast<std::size_t>(i)] = mesher.clearance(static_cast<double>(i) / samples, 0.0);
  // The wet runs of samples, [first, last] each.
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i <= samples; ++i) {
    if (f[static_cast<std::size_t>(i)] >= 0.0) continue;
    if (!runs.empty() && runs.back().second == i - 1) {
      runs.back().second = i;
    } else {
      runs.emplace_back(i, i);
    }
  }
  if (runs.empty()) {
    throw Error(fmt::format(
        "{}: the hull is entirely above the cutting surface (its keel line is dry everywhere); "
        "check the draft, the heave offset or the wave elevation",
        hull.name()));
  }
  std::size_t main = 0;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    if (runs[r].second - runs[r].first > runs[main].second - runs[main].first) main = r;
  }
  std::vector<std::pair<double, double>> pieces;
  double other = 0.0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    // A piece of k wet samples spans at most (k + 1)/samples of u (to the dry samples beside it).
    const double span = static_cast<double>(runs[r].second - runs[r].first + 2) / samples;
    if (r != main && span <= max_dropped_keel) {
      other += span;
      continue;
    }
    const int first = runs[r].first, last = runs[r].second;
    double ua = 0.0;
    double ub = 1.0;
    if (first > 0) ua = mesher.keel_root(static_cast<double>(first - 1) / samples, static_cast<double>(first) / samples);
    if (last < samples) ub = mesher.keel_root(static_cast<double>(last) / samples, static_cast<double>(last + 1) / samples);
    pieces.emplace_back(ua, ub);
  }
  if (dropped != nullptr) *dropped = other;
  return pieces;
}

/// Chord length along a station from the keel to v.
double girth_length(const Mesher& mesher, double u, double v_top) {
  constexpr int chords = 24;
  double length = 0.0;
  Vec3 previous = mesher.body_point(u, 0.0);
  for (int i = 1; i <= chords; ++i) {
    const Vec3 p = mesher.body_point(u, v_top * i / chords);
    length += (p - previous).norm();
    previous = p;
  }
  return length;
}

/// n + 1 nodes from the keel to v_top, uniform in v between the knuckles below v_top, which
/// always get a node; each segment gets a share of the n intervals by its extent in v.
/// A forced node at v_node (0 < v_node < v_top; a negative value: none) counts as a knuckle; when
/// `node_index` is given it receives that node's index in the result (−1 when there is none).
std::vector<Vec3> station_nodes(const HullSurface& hull, const Mesher& mesher, double u, double v_top, int n,
                                double v_node = -1.0, int* node_index = nullptr) {
  std::vector<Vec3> nodes;
  if (node_index != nullptr) *node_index = -1;
  if (n == 0) {
    nodes.push_back(mesher.body_point(u, 0.0));
    return nodes;
  }
  std::vector<double> knuckles = hull.knuckles(u);
  const bool forced = v_node > 1e-12 && v_node < v_top - 1e-12;
  if (forced) {
    knuckles.push_back(v_node);
    std::sort(knuckles.begin(), knuckles.end());
  }
  std::vector<double> breaks{0.0};
  for (double k : knuckles) {
    if (k > breaks.back() + 1e-12 && k < v_top - 1e-12) breaks.push_back(k);
  }
  breaks.push_back(v_top);
  const int segments = static_cast<int>(breaks.size()) - 1;
  const int intervals = std::max(n, segments);
  std::vector<int> counts(static_cast<std::size_t>(segments), 1);
  int assigned = segments;
  // Hand out the remaining intervals to the segment with the largest extent per interval.
  while (assigned < intervals) {
    std::size_t best = 0;
    double best_size = -1.0;
    for (std::size_t s = 0; s < counts.size(); ++s) {
      const double size = (breaks[s + 1] - breaks[s]) / counts[s];
      if (size > best_size) {
        best_size = size;
        best = s;
      }
    }
    ++counts[best];
    ++assigned;
  }
  nodes.push_back(mesher.body_point(u, 0.0));
  for (std::size_t s = 0; s < counts.size(); ++s) {
    for (int j = 1; j <= counts[s]; ++j) {
      const double v = j == counts[s] ? breaks[s + 1] : breaks[s] + (breaks[s + 1] - breaks[s]) * j / counts[s];
      if (forced && node_index != nullptr && j == counts[s] && std::abs(breaks[s + 1] - v_node) <= 1e-12) {
        *node_index = static_cast<int>(nodes.size());
      }
      nodes.push_back(mesher.body_point(u, v));
    }
  }
  return nodes;
}

struct HalfMesh {
  std::vector<Vec3> vertices;  // hull frame
  std::vector<std::array<int, 4>> panels;
  std::vector<WaterlineSegment> waterline;
  double max_aspect_ratio = 0.0;
  bool deck_immersed = false;
  double worst_length = 0.0;  // of the worst panel: extent along u and along v
  double worst_girth = 0.0;
};

double aspect_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double* along_u,
                    double* along_v) {
  // a→b and d→c run along v (girth); a→d and b→c along u.
  const double lv = 0.5 * ((b - a).norm() + (c - d).norm());
  const double lu = 0.5 * ((d - a).norm() + (c - b).norm());
  *along_u = lu;
  *along_v = lv;
  const double small = std::min(lu, lv);
  return small > 0.0 ? std::max(lu, lv) / small : std::numeric_limits<double>::infinity();
}

/// One panel of the strip between two stations A and B, from the keel up: a quadrilateral
/// (A_i, A_i+1, B_j+1, B_j), or a triangle that advances one station only.
struct ZipStep {
  enum Kind { quad, advance_a, advance_b } kind;
  int i, j;  // the lower nodes on A and B
};

/// Greedy zip of A_i0..A_i1 with B_j0..B_j1 by the girth parameter normalised over that range:
/// quadrilaterals where the nodes match, a triangle where one station is ahead.
void zip_greedy(int i0, int i1, int j0, int j1, std::vector<ZipStep>* steps) {
  const int na = i1 - i0;
  const int nb = j1 - j0;
  auto ta = [&](int i) { return na > 0 ? static_cast<double>(i - i0) / na : 0.0; };
  auto tb = [&](int j) { return nb > 0 ? static_cast<double>(j - j0) / nb : 0.0; };
  int i = i0;
  int j = j0;
  while (i < i1 || j < j1) {
    const bool can_a = i < i1;
    const bool can_b = j < j1;
    const double m_quad = can_a && can_b ? std::abs(ta(i + 1) - tb(j + 1)) : 1e300;
    const double m_a = can_a ? std::abs(ta(i + 1) - tb(j)) : 1e300;
    const double m_b = can_b ? std::abs(ta(i) - tb(j + 1)) : 1e300;
    if (m_quad <= m_a && m_quad <= m_b) {
      steps->push_back({ZipStep::quad, i, j});
      ++i;
      ++j;
    } else if (m_a <= m_b) {
      steps->push_back({ZipStep::advance_a, i, j});
      ++i;
    } else {
      steps->push_back({ZipStep::advance_b, i, j});
      ++j;
    }
  }
}

/// The panels of the strip between stations of na and nb girth intervals. Equal counts give
/// quadrilaterals only. Where they differ, the |na − nb| triangles go to the interior of the girth:
/// the top (waterline) row is a quadrilateral at both stations, so that no triangle has two corners
/// on the waterline (its collocation point would lie only a third of its height below the surface,
/// where the memory part of the transient Green function between source and field points both near
/// z = 0 oscillates faster than the time step resolves), and so is the keel row when the smaller
/// count allows it (a triangle there can lie flat on the centre plane next to a stem). A collapsed
/// station (one node) gets a fan of triangles.
std::vector<ZipStep> zip_strip(int na, int nb) {
  std::vector<ZipStep> steps;
  const int lo = std::min(na, nb);
  if (na == nb || lo == 0) {
    zip_greedy(0, na, 0, nb, &steps);
    return steps;
  }
  if (lo == 1) {  // the triangles below a waterline quadrilateral
    zip_greedy(0, na - 1, 0, nb - 1, &steps);
    steps.push_back({ZipStep::quad, na - 1, nb - 1});
    return steps;
  }
  steps.push_back({ZipStep::quad, 0, 0});
  zip_greedy(1, na - 1, 1, nb - 1, &steps);
  steps.push_back({ZipStep::quad, na - 1, nb - 1});
  return steps;
}

/// One wetted piece [ua, ub] of the keel line, its strips, and whether it is meshed.
struct KeelPiece {
  double ua = 0.0;
  double ub = 1.0;
  int strips = 1;
  bool meshed = true;
};

/// The stations of a piece on one side (u, v_top, top_on_surface) and their wetted girths.
std::vector<Station> piece_stations(const Mesher& mesher, const KeelPiece& piece, StationSpacing spacing,
                                    std::vector<double>* girth) {
  std::vector<Station> stations(static_cast<std::size_t>(piece.strips) + 1);
  girth->assign(stations.size(), 0.0);
  for (std::size_t k = 0; k < stations.size(); ++k) {
    Station& s = stations[k];
    s.u = piece.ua + (piece.ub - piece.ua) * station_parameter(static_cast<double>(k) / piece.strips, spacing);
    s.v_top = mesher.waterline_v(s.u, &s.top_on_surface);
    (*girth)[k] = s.v_top > 0.0 ? girth_length(mesher, s.u, s.v_top) : 0.0;
  }
  return stations;
}

/// The wetted pieces of the keel line (wetted_keel_ranges), decided once for both sides (the keel
/// line lies on the centre plane, so the halves meet along it): each gets panels_length strips over
/// the pieces together, shared by their extents in u, at least two a piece (one piece: panels_length).
/// A piece beside the longest whose wetted girth stays below half a girth panel of the largest station
/// on either side (a keel barely under a crest) is not meshed: its slivers along the keel would have
/// collocation points next to their mirror images on the centre plane. *dropped: the u extent of the
/// pieces left unmeshed, the short ones of wetted_keel_ranges included.
std::vector<KeelPiece> keel_pieces(const HullSurface& hull, const std::vector<const Mesher*>& sides,
                                   const PanelisationOptions& options, double* dropped) {
  std::vector<KeelPiece> pieces;
  for (const auto& [ua, ub] : wetted_keel_ranges(*sides.front(), hull, dropped)) pieces.push_back({ua, ub, 1, true});
  double wetted_u = 0.0;
  for (const KeelPiece& p : pieces) wetted_u += p.ub - p.ua;
  for (KeelPiece& p : pieces) {
    p.strips = pieces.size() == 1 ? options.panels_length
                                  : std::max(2, static_cast<int>(std::lround(options.panels_length * (p.ub - p.ua) / wetted_u)));
  }
  if (pieces.size() == 1) return pieces;
  std::vector<double> piece_girth(pieces.size(), 0.0);
  double max_girth = 0.0;
  std::vector<double> girth;
  for (const Mesher* side : sides) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      (void)piece_stations(*side, pieces[i], options.spacing, &girth);
      piece_girth[i] = std::max(piece_girth[i], *std::max_element(girth.begin(), girth.end()));
    }
  }
  for (const double g : piece_girth) max_girth = std::max(max_girth, g);
  std::size_t longest = 0;
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    if (pieces[i].ub - pieces[i].ua > pieces[longest].ub - pieces[longest].ua) longest = i;
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (i != longest && piece_girth[i] < max_girth / (2.0 * options.panels_girth)) {
      pieces[i].meshed = false;
      *dropped += pieces[i].ub - pieces[i].ua;
    }
  }
  return pieces;
}

void mesh_stations(const HullSurface& hull, const Mesher& mesher, const PanelisationOptions& options, double side,
                   double max_girth, std::vector<Station>& stations, const std::vector<double>& girth, HalfMesh* half);

/// One side's half of the mesh over the keel pieces that are meshed; the girth counts are set against
/// the largest wetted girth of this side over every piece.
HalfMesh mesh_half(const HullSurface& hull, const Mesher& mesher, const PanelisationOptions& options, double side,
                   const std::vector<KeelPiece>& pieces) {
  SEAKEEP_VERIFY(options.panels_length >= 1 && options.panels_girth >= 1,
                 "panelisation: panels_length and panels_girth must be at least 1, got {} and {}",
                 options.panels_length, options.panels_girth);
  HalfMesh out;
  std::vector<std::vector<Station>> stations(pieces.size());
  std::vector<std::vector<double>> girth(pieces.size());
  double max_girth = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    stations[i] = piece_stations(mesher, pieces[i], options.spacing, &girth[i]);
    for (std::size_t k = 0; k < stations[i].size(); ++k) {
      if (!stations[i][k].top_on_surface && pieces[i].meshed) out.deck_immersed = true;
      max_girth = std::max(max_girth, girth[i][k]);
    }
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].meshed) mesh_stations(hull, mesher, options, side, max_girth, stations[i], girth[i], &out);
  }
  return out;
}

/// The panels and waterline segments of one wetted piece's stations, appended to *out (its vertices
/// numbered after those already there). max_girth: the largest wetted girth over every piece.
void mesh_stations(const HullSurface& hull, const Mesher& mesher, const PanelisationOptions& options, double side,
                   double max_girth, std::vector<Station>& stations, const std::vector<double>& girth, HalfMesh* half) {
  HalfMesh& out = *half;
  // Girth panel counts: the full count wherever the wetted girth is at least half the largest, fewer
  // where a station's girth collapses (keel crossing the surface, narrow ends), so that panels there
  // stay compact; the strips between stations of different counts get triangles.
  const int nv = options.panels_girth;
  std::vector<int> count(stations.size(), 0);
  for (std::size_t k = 0; k < stations.size(); ++k) {
    // A station whose wetted girth is below a micrometre per metre is collapsed: one node.
    if (girth[k] > 1e-6 * std::max(max_girth, 1.0)) {
      count[k] = std::clamp(static_cast<int>(std::lround(2.0 * nv * girth[k] / max_girth)), 1, nv);
    }
  }
  // Next to a collapsed station (the keel crossing the surface) the strip is a fan from one point on
  // the surface; one girth panel at the neighbour makes it a single triangle, whose collocation point
  // lies a third of the neighbour's whole wetted depth below the surface instead of a third of its
  // top interval.
  for (std::size_t k = 0; k < stations.size(); ++k) {
    if (count[k] != 0) continue;
    if (k > 0 && count[k - 1] > 1) count[k - 1] = 1;
    if (k + 1 < stations.size() && count[k + 1] > 1) count[k + 1] = 1;
  }
  // A stem or stern post (an end station whose section lies on the centre plane) gets no more girth
  // panels than its neighbour: where it had more, the strip's triangle below the top row joined the
  // neighbour's keel node to two nodes of the post, a panel lying in the centre plane whose collocation
  // point meets its mirror image's (a short wetted piece at the bow: fig16 at level 4, t = 34.7 s).
  const double on_plane = 1e-9 * std::max(1.0, max_girth);
  for (const std::size_t k : {std::size_t{0}, stations.size() - 1}) {
    if (stations.size() < 2 || count[k] == 0) continue;
    const std::size_t next = k == 0 ? 1 : k - 1;
    if (std::abs(mesher.body_point(stations[k].u, 0.5 * stations[k].v_top).y()) < on_plane) {
      count[k] = std::min(count[k], std::max(count[next], 1));
    }
  }
  // A to-deck mesh (Froude–Krylov and hydrostatics at levels 2–4) gets a node at the calm waterline
  // on every station, and its strips are zipped separately below and above it, so that the mesh
  // clipped at z = 0 has the mean wetted mesh's waterline (the same offsets at the same stations):
  // the levels' linear hydrostatics then differ by the girth resolution below z = 0 only, not by
  // chords across the waterline (docs/validation.md, the S175 at vanishing steepness).
  // v of the calm waterline per station (−1: none; the wetted meshes of every level skip this).
  std::vector<double> v_waterline(stations.size(), -1.0);
  if (mesher.to_deck()) {
    const SurfaceElevation calm = calm_water();
    const Pose rest{};
    const Mesher calm_mesher(hull, calm, rest, mesher.side(), false);
    for (std::size_t k = 0; k < stations.size(); ++k) {
      bool on_surface = true;
      const double v = calm_mesher.waterline_v(stations[k].u, &on_surface);
      if (on_surface) v_waterline[k] = v;
    }
  }
  for (std::size_t k = 0; k < stations.size(); ++k) {
    Station& s = stations[k];
    s.nodes = station_nodes(hull, mesher, s.u, s.v_top, count[k], v_waterline[k], &s.waterline_node);
    if (v_waterline[k] >= 0.0 && v_waterline[k] <= 1e-12) s.waterline_node = 0;  // keel on or above z = 0
  }
  // Vertex numbering: station by station.
  std::vector<int> first_vertex(stations.size());
  for (std::size_t k = 0; k < stations.size(); ++k) {
    first_vertex[k] = static_cast<int>(out.vertices.size());
    for (const Vec3& p : stations[k].nodes) out.vertices.push_back(p);
  }
  // Zip neighbouring stations into quadrilaterals, with triangles where the counts differ.
  for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
    const Station& A = stations[k];
    const Station& B = stations[k + 1];
    const int na = static_cast<int>(A.nodes.size()) - 1;
    const int nb = static_cast<int>(B.nodes.size()) - 1;
    const int a0 = first_vertex[k];
    const int b0 = first_vertex[k + 1];
    int last_panel = -1;
    std::vector<ZipStep> steps;
    if (A.waterline_node >= 0 && B.waterline_node >= 0) {
      steps = zip_strip(A.waterline_node, B.waterline_node);
      for (ZipStep step : zip_strip(na - A.waterline_node, nb - B.waterline_node)) {
        step.i += A.waterline_node;
        step.j += B.waterline_node;
        steps.push_back(step);
      }
    } else {
      steps = zip_strip(na, nb);
    }
    for (const ZipStep step : steps) {
      const int i = step.i;
      const int j = step.j;
      std::array<int, 4> panel{};
      if (step.kind == ZipStep::quad) {
        panel = {a0 + i, a0 + i + 1, b0 + j + 1, b0 + j};
        double lu = 0;
        double lv = 0;
        const double ar = aspect_ratio(A.nodes[static_cast<std::size_t>(i)], A.nodes[static_cast<std::size_t>(i) + 1],
                                       B.nodes[static_cast<std::size_t>(j) + 1], B.nodes[static_cast<std::size_t>(j)], &lu, &lv);
        if (ar > out.max_aspect_ratio) {
          out.max_aspect_ratio = ar;
          out.worst_length = lu;
          out.worst_girth = lv;
        }
      } else if (step.kind == ZipStep::advance_a) {
        panel = {a0 + i, a0 + i + 1, b0 + j, -1};
      } else {
        panel = {a0 + i, b0 + j + 1, b0 + j, -1};
      }
      if (side < 0.0) {  // the mirror half: reverse the corner order to keep normals outward
        if (panel[3] < 0) {
          std::swap(panel[1], panel[2]);
        } else {
          std::swap(panel[1], panel[3]);
        }
      }
      out.panels.push_back(panel);
      last_panel = static_cast<int>(out.panels.size()) - 1;
    }
    if (last_panel >= 0 && A.top_on_surface && B.top_on_surface) {
      WaterlineSegment seg{a0 + na, b0 + nb, last_panel};
      if (side < 0.0) std::swap(seg.vertex_a, seg.vertex_b);
      out.waterline.push_back(seg);
    }
  }
}

PanelMesh assemble(const std::vector<HalfMesh>& halves, const Pose& pose, bool half,
                   const std::string& source) {
  std::size_t nv = 0;
  std::size_t np = 0;
  for (const auto& h : halves) {
    nv += h.vertices.size();
    np += h.panels.size();
  }
  PanelMesh mesh;
  mesh.vertices.resize(static_cast<Index>(nv), 3);
  mesh.panels.resize(static_cast<Index>(np), 4);
  int v_offset = 0;
  int p_offset = 0;
  double extent = 1.0;
  for (const auto& h : halves) {
    for (std::size_t v = 0; v < h.vertices.size(); ++v) {
      const Vec3 e = pose.apply(h.vertices[v]);
      mesh.vertices.row(v_offset + static_cast<Index>(v)) = e.transpose();
      extent = std::max(extent, e.cwiseAbs().maxCoeff());
    }
    for (std::size_t p = 0; p < h.panels.size(); ++p) {
      for (int c = 0; c < 4; ++c) {
        const int idx = h.panels[p][static_cast<std::size_t>(c)];
        mesh.panels(p_offset + static_cast<Index>(p), c) = idx < 0 ? -1 : idx + v_offset;
      }
    }
    for (const auto& s : h.waterline) {
      mesh.waterline.push_back({s.vertex_a + v_offset, s.vertex_b + v_offset, s.panel + p_offset});
    }
    v_offset += static_cast<int>(h.vertices.size());
    p_offset += static_cast<int>(h.panels.size());
  }
  mesh.source = source;
  // Joins the halves on the centre plane and collapses panels at poles and collapsed stations.
  merge_coincident_vertices(mesh, 1e-10 * extent);
  mesh.symmetry = half ? Symmetry::port_starboard : Symmetry::none;
  return mesh;
}

bool symmetric_pose(const Pose& pose) {
  const Mat3& r = pose.rotation;
  return std::abs(r(0, 1)) < 1e-14 && std::abs(r(1, 0)) < 1e-14 && std::abs(r(1, 2)) < 1e-14 &&
         std::abs(r(2, 1)) < 1e-14 && std::abs(pose.translation.y()) < 1e-14;
}

PanelMesh panelise_impl(const HullSurface& hull, const SurfaceElevation& eta, const Pose& pose,
                        PanelisationOptions options, PanelisationInfo* info, bool to_deck) {
  SEAKEEP_VERIFY(!options.half || symmetric_pose(pose),
                 "panelisation: a half (port/starboard symmetric) mesh needs a pose without sway, "
                 "roll or yaw; ask for the whole hull (half = false)");
  SEAKEEP_VERIFY(options.max_aspect_ratio == 0.0 || options.max_aspect_ratio >= 1.0,
                 "panelisation: max_aspect_ratio must be 0 (no bound) or >= 1, got {}",
                 options.max_aspect_ratio);
  for (int attempt = 0;; ++attempt) {
    std::vector<HalfMesh> halves;
    const Mesher port(hull, eta, pose, 1.0, to_deck);
    const Mesher starboard(hull, eta, pose, -1.0, to_deck);
    std::vector<const Mesher*> sides = {&port};
    if (!options.half) sides.push_back(&starboard);
    double dropped = 0.0;
    const std::vector<KeelPiece> pieces = keel_pieces(hull, sides, options, &dropped);
    halves.push_back(mesh_half(hull, port, options, 1.0, pieces));
    if (!options.half) halves.push_back(mesh_half(hull, starboard, options, -1.0, pieces));
    double worst = 0.0;
    double lu = 0.0;
    double lv = 0.0;
    bool deck = false;
    for (const auto& h : halves) {
      deck = deck || h.deck_immersed;
      if (h.max_aspect_ratio > worst) {
        worst = h.max_aspect_ratio;
        lu = h.worst_length;
        lv = h.worst_girth;
      }
    }
    const bool refine = options.max_aspect_ratio > 0.0 && worst > options.max_aspect_ratio;
    if (refine && attempt < 8) {
      // Refine across the long side of the worst panel.
      const double factor = std::min(2.0, worst / options.max_aspect_ratio * 1.05);
      if (lu > lv) {
        options.panels_length = static_cast<int>(std::ceil(options.panels_length * factor));
      } else {
        options.panels_girth = static_cast<int>(std::ceil(options.panels_girth * factor));
      }
      continue;
    }
    PanelMesh mesh = assemble(halves, pose, options.half, hull.name());
    if (info != nullptr) {
      info->deck_immersed = deck && !to_deck;
      info->max_aspect_ratio = worst;
      info->dropped_keel_fraction = dropped;
      info->triangles = 0;
      for (Index p = 0; p < mesh.panel_count(); ++p) info->triangles += mesh.is_triangle(p) ? 1 : 0;
    }
    return mesh;
  }
}

}  // namespace

PanelMesh panelise_below(const HullSurface& hull, const SurfaceElevation& eta, const Pose& pose,
                         const PanelisationOptions& options, PanelisationInfo* info) {
  return panelise_impl(hull, eta, pose, options, info, false);
}

PanelMesh panelise_wetted(const HullSurface& hull, const PanelisationOptions& options) {
  return panelise_impl(hull, calm_water(), Pose{}, options, nullptr, false);
}

PanelMesh panelise_to_deck(const HullSurface& hull, const PanelisationOptions& options) {
  return panelise_impl(hull, calm_water(), Pose{}, options, nullptr, true);
}

}  // namespace seakeep::geometry
