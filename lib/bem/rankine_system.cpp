// SPDX-License-Identifier: Apache-2.0
#include <seakeep/bem/rankine_system.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/green/rankine.hpp>

namespace seakeep::bem {

BemPanels prepare_panels(const geometry::PanelMesh& wetted) {
  BemPanels out;
  out.mesh = geometry::full_mesh(wetted);
  const geometry::PanelMesh& m = out.mesh;
  const Index n = m.panel_count();
  if (n == 0) throw MeshError(-1, fmt::format("BEM: the wetted mesh '{}' has no panels", m.source));
  double size = 0.0;
  for (Index p = 0; p < n; ++p) size = std::max(size, std::sqrt(m.areas[p]));
  out.collocation.resize(n, 3);
  out.normals = m.normals;
  out.areas = m.areas;
  for (Index p = 0; p < n; ++p) {
    Vec3 corners[4];
    const int k = m.corner_count(p);
    for (int c = 0; c < k; ++c) {
      corners[c] = m.corner(p, c);
      if (corners[c].z() > 1e-9 * std::max(size, 1.0)) {
        throw MeshError(p, fmt::format(
            "BEM: corner {} of the panel lies above the mean free surface (z = {:.6g} m); the linear "
            "problem is solved on the mean wetted surface, every panel below z = 0 (mesh '{}')",
            c, corners[c].z(), m.source));
      }
    }
    if (!(m.areas[p] > 0.0)) throw MeshError(p, fmt::format("BEM: panel has zero area (mesh '{}')", m.source));
    out.collocation.row(p) = green::panel_centroid(corners, k).transpose();
  }
  return out;
}

void add_interior_lid(BemPanels& panels, const LidOptions& options) {
  if (!options.enabled) return;
  const geometry::PanelMesh& m = panels.mesh;
  const Index n = m.panel_count();
  double extent = 0.0;
  for (int c = 0; c < 3; ++c) extent = std::max(extent, m.vertices.col(c).maxCoeff() - m.vertices.col(c).minCoeff());
  const double tol = 1e-9 * std::max(extent, 1.0);
  // The panel row at the waterline: panels with a corner on z = 0; their depth and size set the
  // lid's default depth and panel size.
  double row_depth = 0.0;
  double row_size = 0.0;
  int row_count = 0;
  for (Index p = 0; p < n; ++p) {
    double top = -1e300, bottom = 1e300;
    for (int c = 0; c < m.corner_count(p); ++c) {
      top = std::max(top, m.corner(p, c).z());
      bottom = std::min(bottom, m.corner(p, c).z());
    }
    if (top > -tol) {
      row_depth += -bottom;
      row_size += std::sqrt(m.areas[p]);
      ++row_count;
    }
  }
  if (row_count == 0) {
    throw MeshError(-1, fmt::format("BEM lid: the mesh '{}' has no panel at the waterline z = 0 (a submerged "
                                    "body has no irregular frequencies; disable the lid)", m.source));
  }
  row_depth /= row_count;
  row_size /= row_count;
  const double depth = options.depth > 0.0 ? options.depth : options.depth_fraction * row_depth;
  SEAKEEP_VERIFY(std::isfinite(depth) && depth > 0.0, "BEM lid: depth {} m must be positive", depth);
  SEAKEEP_VERIFY(options.rim_fraction > 0.0 && options.rim_fraction <= 1.0, "BEM lid: rim fraction {} must be in (0, 1]",
                 options.rim_fraction);
  const double zc = -depth;
  // Section of the flat-panel surface at z = −depth: one segment per panel crossing the plane.
  struct Segment { Vec3 a, b; };
  std::vector<Segment> segments;
  for (Index p = 0; p < n; ++p) {
    const int k = m.corner_count(p);
    std::vector<Vec3> cuts;
    for (int c = 0; c < k; ++c) {
      const Vec3 a = m.corner(p, c);
      const Vec3 b = m.corner(p, (c + 1) % k);
      const double fa = a.z() - zc, fb = b.z() - zc;
      if ((fa < 0.0 && fb >= 0.0) || (fa >= 0.0 && fb < 0.0)) {
        cuts.push_back(a + (b - a) * (fa / (fa - fb)));
      }
    }
    if (cuts.size() == 2) {
      segments.push_back({cuts[0], cuts[1]});
    } else if (!cuts.empty()) {
      throw MeshError(p, fmt::format("BEM lid: panel crosses the lid plane z = {:.6g} m {} times (mesh '{}')",
                                     zc, cuts.size(), m.source));
    }
  }
  if (segments.size() < 3) {
    throw MeshError(-1, fmt::format("BEM lid: the plane z = {:.6g} m cuts the mesh '{}' in {} segments; choose a "
                                    "smaller lid depth", zc, m.source, segments.size()));
  }
  // Polygon centroid (shoelace over the segments, orientation-free through |area|).
  double area2 = 0.0;
  double cx = 0.0, cy = 0.0;
  Vec3 mean = Vec3::Zero();
  for (const auto& s : segments) mean += 0.5 * (s.a + s.b);
  mean /= static_cast<double>(segments.size());
  for (auto& s : segments) {
    const double ax = s.a.x() - mean.x(), ay = s.a.y() - mean.y();
    const double bx = s.b.x() - mean.x(), by = s.b.y() - mean.y();
    double cr = ax * by - bx * ay;
    if (cr < 0.0) {
      std::swap(s.a, s.b);
      cr = -cr;
    }
    area2 += cr;
    cx += cr * (ax + bx) / 3.0;  // centroid of the triangle (mean, a, b)
    cy += cr * (ay + by) / 3.0;
  }
  const Vec3 centre(mean.x() + cx / area2, mean.y() + cy / area2, zc);
  // Corners of the section, by angle about the centre; every segment must join neighbours, i.e.
  // the section is one curve, star-shaped about its centroid.
  struct Corner { double angle; Vec3 p; };
  std::vector<Corner> corners;
  for (const auto& s : segments) {
    for (const Vec3* v : {&s.a, &s.b}) {
      corners.push_back({std::atan2(v->y() - centre.y(), v->x() - centre.x()), *v});
    }
  }
  std::sort(corners.begin(), corners.end(), [](const Corner& x, const Corner& y) { return x.angle < y.angle; });
  std::vector<Corner> ring;
  for (const auto& c : corners) {
    if (ring.empty() || (c.p - ring.back().p).norm() > 1e3 * tol) ring.push_back(c);
  }
  if (ring.size() > 1 && (ring.front().p - ring.back().p).norm() <= 1e3 * tol) ring.pop_back();
  const auto ns = ring.size();
  auto position = [&](const Vec3& v) {
    for (std::size_t i = 0; i < ns; ++i) if ((ring[i].p - v).norm() <= 1e3 * tol) return static_cast<long>(i);
    return -1L;
  };
  for (const auto& s : segments) {
    const long ia = position(s.a), ib = position(s.b);
    const bool neighbours = ia >= 0 && ib >= 0 && (ib == (ia + 1) % static_cast<long>(ns));
    if (!neighbours || ns != segments.size()) {
      throw MeshError(-1, fmt::format(
          "BEM lid: the section of mesh '{}' at z = {:.6g} m is not one closed curve star-shaped about its "
          "centroid; the ring lid needs such a waterplane (or disable the lid)", m.source, zc));
    }
  }
  double radius = 0.0;
  for (const auto& c : ring) radius += std::hypot(c.p.x() - centre.x(), c.p.y() - centre.y());
  radius /= static_cast<double>(ns);
  const int rings = options.rings > 0 ? options.rings : std::max(1, static_cast<int>(std::lround(radius / row_size)));
  // Vertices: the centre, then ring k = 1..rings at the fraction k/rings of the way to the rim.
  const auto nsi = static_cast<int>(ns);
  Points vertices(1 + rings * nsi, 3);
  vertices.row(0) = centre.transpose();
  for (int k = 1; k <= rings; ++k) {
    for (int s = 0; s < nsi; ++s) {
      const Vec3 v = centre + (options.rim_fraction * k / rings) * (ring[static_cast<std::size_t>(s)].p - centre);
      vertices.row(1 + (k - 1) * nsi + s) = Vec3(v.x(), v.y(), zc).transpose();
    }
  }
  auto vid = [&](int k, int s) { return 1 + (k - 1) * nsi + (s % nsi); };
  geometry::PanelIndices quads(rings * nsi, 4);
  int row = 0;
  for (int s = 0; s < nsi; ++s) quads.row(row++) << 0, vid(1, s), vid(1, s + 1), -1;
  for (int k = 1; k < rings; ++k) {
    for (int s = 0; s < nsi; ++s) quads.row(row++) << vid(k, s), vid(k + 1, s), vid(k + 1, s + 1), vid(k, s + 1);
  }
  panels.lid_mesh = geometry::make_mesh(std::move(vertices), std::move(quads), m.source + " (interior lid)");
  const geometry::PanelMesh& lid = panels.lid_mesh;
  panels.lid_depth = depth;
  panels.lid_areas = lid.areas;
  panels.lid_collocation.resize(lid.panel_count(), 3);
  for (Index p = 0; p < lid.panel_count(); ++p) {
    Vec3 c4[4];
    const int k = lid.corner_count(p);
    for (int c = 0; c < k; ++c) c4[c] = lid.corner(p, c);
    panels.lid_collocation.row(p) = green::panel_centroid(c4, k).transpose();
  }
}

Eigen::MatrixXd mode_normals(const BemPanels& panels, const Vec3& reference) {
  const Index n = panels.size();
  Eigen::MatrixXd modes(n, 6);
  for (Index i = 0; i < n; ++i) {
    const Vec3 nrm = panels.normals.row(i).transpose();
    const Vec3 r = panels.collocation.row(i).transpose() - reference;
    modes.block<1, 3>(i, 0) = nrm.transpose();
    modes.block<1, 3>(i, 3) = r.cross(nrm).transpose();
  }
  return modes;
}

Eigen::MatrixXd RankineSystem::solve(const Eigen::MatrixXd& v, const Eigen::MatrixXd& lid_rhs) const {
  const Index nl = lid_scale.size();
  const Index n = potential.rows();
  Eigen::MatrixXd rhs(n + nl, v.cols());
  rhs.topRows(n) = v;
  if (nl > 0) {
    if (lid_rhs.size() == 0) {
      rhs.bottomRows(nl).setZero();
    } else {
      rhs.bottomRows(nl) = lid_scale.asDiagonal() * lid_rhs;
    }
  }
  return lu.solve(rhs);
}

namespace {

/// A pair of panels that share their collocation point (a duplicated or overlapping panel): the
/// collocation scheme still gives an invertible matrix (only the diagonal carries the ½ jump) but
/// a meaningless one, two nearly equal rows and columns; found before the factorisation.
void check_duplicate_panels(const BemPanels& panels) {
  const Index n = panels.size();
  const geometry::PanelMesh& m = panels.mesh;
  // Within 1e-6 of the smaller panel's size: a copy displaced by 1e-8 m off a 10 m panel is
  // caught (the condition estimate stays at 0.35 for it), distinct slivers of a clipped hull are not.
  const Eigen::ArrayXd size = m.areas.array().sqrt();
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) {
      const double tolerance = 1e-6 * std::min(size[i], size[j]);
      if ((panels.collocation.row(i) - panels.collocation.row(j)).squaredNorm() > tolerance * tolerance) continue;
      const Vec3 c = panels.collocation.row(i).transpose();
      throw SingularSystemError(
          0.0, 0, static_cast<long>(j), 0.0,
          fmt::format("BEM: the influence matrix of mesh '{}' ({} panels) is singular in effect: panels {} and {} have "
                      "the same collocation point ({:.6g}, {:.6g}, {:.6g}) m, a duplicated or overlapping panel (two "
                      "nearly equal rows and columns, two strengths for one panel); remove the duplicate from the mesh "
                      "(or merge the overlapping surfaces) and run again",
                      m.source, n, i, j, c.x(), c.y(), c.z()));
    }
  }
}

/// The watchdog's diagnosis of a singular or ill-conditioned influence matrix: the source panel of
/// the smallest pivot of the LU factorisation (the column closest to the others' span).
SingularSystemError singular_system_error(const BemPanels& panels, const RankineSystem& sys) {
  const Index n = panels.size();
  const geometry::PanelMesh& m = panels.mesh;
  const auto& lu = sys.lu.matrixLU();
  Index worst = 0;
  for (Index k = 1; k < lu.rows(); ++k) {
    if (std::abs(lu(k, k)) < std::abs(lu(worst, worst))) worst = k;
  }
  const bool lid = worst >= n;
  const Index panel = lid ? worst - n : worst;
  const Vec3 c = lid ? Vec3(panels.lid_collocation.row(panel).transpose()) : Vec3(panels.collocation.row(panel).transpose());
  return SingularSystemError(
      0.0, 0, static_cast<long>(worst), sys.rcond,
      fmt::format("BEM: the influence matrix of mesh '{}' ({} panels{}) is singular or ill-conditioned (reciprocal "
                  "condition {:.3g}, the limit is 1e-12); the smallest pivot ({:.3g}) is at {} panel {} (collocation "
                  "point ({:.6g}, {:.6g}, {:.6g}) m): likely degenerate, folded or overlapping panels there; check the "
                  "mesh near that point (seakeep mesh ... --vtk) or use another panel count",
                  m.source, n, panels.lid_size() > 0 ? fmt::format(", {} on the lid", panels.lid_size()) : std::string(),
                  sys.rcond, lu(worst, worst), lid ? "lid" : "hull", panel, c.x(), c.y(), c.z()));
}

}  // namespace

RankineSystem assemble_rankine(const BemPanels& panels) { return assemble_rankine(panels, green::builtin_green_function()); }

std::vector<Index> surface_mirror_map(const Points& points, const Points* normals) {
  if (points.rows() == 0) return {};
  const double extent = std::max(1.0, points.cwiseAbs().maxCoeff());
  std::vector<Index> map = geometry::mirror_map(points, 1e-10 * extent);
  if (map.empty() || normals == nullptr) return map;
  const Points& nn = *normals;
  for (Index k = 0; k < points.rows(); ++k) {
    const Index j = map[static_cast<std::size_t>(k)];
    const Vec3 image(nn(k, 0), -nn(k, 1), nn(k, 2));
    if ((nn.row(j).transpose() - image).norm() > 1e-10) return {};
  }
  return map;
}

RankineSystem assemble_rankine(const BemPanels& panels, const green::PanelGreenFunction& green) {
  return assemble_rankine(panels, green, false);
}

RankineSystem assemble_rankine(const BemPanels& panels, const green::PanelGreenFunction& green, bool mirror) {
  const Index n = panels.size();
  const Index nl = panels.lid_size();
  const Index ns = n + nl;
  const geometry::PanelMesh& m = panels.mesh;
  RankineSystem sys;
  sys.potential.resize(n, ns);
  sys.normal_derivative.resize(ns, ns);
  sys.gradient_x.resize(n, ns);
  sys.gradient_y.resize(n, ns);
  sys.gradient_z.resize(n, ns);
  sys.lid_scale = (1.0 / panels.lid_areas.array().sqrt()).matrix();
  // Field points and source panels with one global index (body, then lid): point i is the
  // collocation point of panel i.
  Points fields(ns, 3);
  fields.topRows(n) = panels.collocation;
  if (nl > 0) fields.bottomRows(nl) = panels.lid_collocation;
  std::vector<green::SourcePanel> sources(static_cast<std::size_t>(ns));
  for (Index j = 0; j < ns; ++j) {
    const bool lid_source = j >= n;
    const geometry::PanelMesh& sm = lid_source ? panels.lid_mesh : m;
    const Index js = lid_source ? j - n : j;
    green::SourcePanel& s = sources[static_cast<std::size_t>(j)];
    s.corner_count = sm.corner_count(js);
    for (int c = 0; c < s.corner_count; ++c) s.corners[static_cast<std::size_t>(c)] = sm.corner(js, c);
  }
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  const Index blocks = (ns + green_block_sources - 1) / green_block_sources;
  // Mirror symmetry (no lid): column j is asked for when j is the first of its pair (im[j] ≥ j)
  // and fills its image column im[j] at the image rows; each column is written once.
  std::vector<Index> im;
  if (mirror && nl == 0 && green.mirror_symmetric()) im = surface_mirror_map(panels.collocation, &panels.normals);
  const bool mirrored = !im.empty();
  const auto first_of_pair = [&](Index j) { return !mirrored || im[static_cast<std::size_t>(j)] >= j; };
#pragma omp parallel
  {
    green::InfluenceValues values;
#pragma omp for schedule(dynamic, 1)
    for (Index b = 0; b < blocks; ++b) {
      bool wanted = false;
      for (Index j = b * green_block_sources; j < std::min(ns, (b + 1) * green_block_sources); ++j) wanted = wanted || first_of_pair(j);
      if (!wanted) continue;
      green::InfluenceBlock block;
      block.fields = &fields;
      block.sources = &sources;
      block.field_begin = 0;
      block.field_count = ns;
      block.source_begin = b * green_block_sources;
      block.source_count = std::min(green_block_sources, ns - block.source_begin);
      values.resize(block.field_count, block.source_count);
      green.influence(block, values);
      for (Index c = 0; c < block.source_count; ++c) {
        const Index j = block.source_begin + c;
        if (!first_of_pair(j)) continue;
        const Index j_image = mirrored ? im[static_cast<std::size_t>(j)] : j;
        for (Index i = 0; i < ns; ++i) {
          const double phi = -inv_4pi * values.potential(i, c);
          if (i >= n) {
            sys.normal_derivative(i, j) = sys.lid_scale[i - n] * phi;
          } else {
            const Vec3 ni = panels.normals.row(i).transpose();
            const Vec3 gradient(values.gradient_x(i, c), values.gradient_y(i, c), values.gradient_z(i, c));
            sys.potential(i, j) = phi;
            sys.normal_derivative(i, j) = (i == j ? 0.5 : 0.0) - inv_4pi * gradient.dot(ni);
            sys.gradient_x(i, j) = (i == j ? 0.5 * ni.x() : 0.0) - inv_4pi * gradient.x();
            sys.gradient_y(i, j) = (i == j ? 0.5 * ni.y() : 0.0) - inv_4pi * gradient.y();
            sys.gradient_z(i, j) = (i == j ? 0.5 * ni.z() : 0.0) - inv_4pi * gradient.z();
            if (j_image != j) {
              const Index i_image = im[static_cast<std::size_t>(i)];
              sys.potential(i_image, j_image) = sys.potential(i, j);
              sys.normal_derivative(i_image, j_image) = sys.normal_derivative(i, j);
              sys.gradient_x(i_image, j_image) = sys.gradient_x(i, j);
              sys.gradient_y(i_image, j_image) = -sys.gradient_y(i, j);  // ∂/∂y changes sign in the mirror
              sys.gradient_z(i_image, j_image) = sys.gradient_z(i, j);
            }
          }
        }
      }
    }
  }
  check_duplicate_panels(panels);
  SEAKEEP_VERIFY(sys.potential.allFinite() && sys.normal_derivative.allFinite(),
                 "BEM: the Green function '{}' returned influence values that are not finite (mesh '{}')", green.name(),
                 m.source);
  sys.lu.compute(sys.normal_derivative);
  sys.rcond = sys.lu.rcond();
  if (!(sys.rcond > 1e-12)) throw singular_system_error(panels, sys);
  return sys;
}

Eigen::VectorXd rankine_potential_at(const geometry::PanelMesh& mesh, const Eigen::VectorXd& sigma, const Points& points,
                                     bool mirror) {
  SEAKEEP_VERIFY(sigma.size() == mesh.panel_count(), "rankine_potential_at: {} source strengths for {} panels",
                 sigma.size(), mesh.panel_count());
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  // The panels' plane data once, not per point (green::RankinePanel: the same values).
  std::vector<green::RankinePanel> panels;
  panels.reserve(static_cast<std::size_t>(mesh.panel_count()));
  for (Index j = 0; j < mesh.panel_count(); ++j) {
    Vec3 corners[4];
    const int k = mesh.corner_count(j);
    for (int c = 0; c < k; ++c) corners[c] = mesh.corner(j, c);
    panels.emplace_back(corners, k);
  }
  // Mirror symmetry in y = 0 (the points and the panels both symmetric): the point i′ = m[i] sees
  // panel j′ = mm[j] as i sees j, so its sum is Σ_j σ_j′ P(i, j), from the same evaluations.
  std::vector<Index> m, mm;
  if (mirror) {
    m = surface_mirror_map(points, nullptr);
    if (!m.empty()) {
      Points centroids(mesh.panel_count(), 3);
      for (Index j = 0; j < mesh.panel_count(); ++j) centroids.row(j) = panels[static_cast<std::size_t>(j)].centroid().transpose();
      mm = surface_mirror_map(centroids, &mesh.normals);
    }
  }
  const bool mirrored = !m.empty() && !mm.empty();
  std::vector<Index> rows;  // the points evaluated: all, or one of each mirror pair
  for (Index i = 0; i < points.rows(); ++i) {
    if (!mirrored || m[static_cast<std::size_t>(i)] >= i) rows.push_back(i);
  }
  Eigen::VectorXd out(points.rows());
#pragma omp parallel for schedule(static)
  for (std::size_t row = 0; row < rows.size(); ++row) {
    const Index i = rows[row];
    const Index i_image = mirrored ? m[static_cast<std::size_t>(i)] : i;
    const Vec3 p = points.row(i).transpose();
    double sum = 0.0, sum_image = 0.0;
    for (Index j = 0; j < mesh.panel_count(); ++j) {
      const green::RankinePanel& panel = panels[static_cast<std::size_t>(j)];
      const double direct = panel.influence(p).potential;
      const double image = panel.image_influence(p).potential;
      sum += sigma[j] * (-inv_4pi * (direct - image));
      if (i_image != i) sum_image += sigma[mm[static_cast<std::size_t>(j)]] * (-inv_4pi * (direct - image));
    }
    out[i] = sum;
    if (i_image != i) out[i_image] = sum_image;
  }
  return out;
}

}  // namespace seakeep::bem
