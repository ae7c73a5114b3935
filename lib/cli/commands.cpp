// SPDX-License-Identifier: Apache-2.0
#include "commands.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <seakeep/bem/excitation.hpp>
#include <seakeep/bem/irregular_frequency.hpp>
#include <seakeep/bem/radiation.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/core/progress.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/geometry/clip.hpp>
#include <seakeep/geometry/mesh_io.hpp>
#include <seakeep/io/wamit.hpp>

#include "green_eval.hpp"
#include "hull_input.hpp"
#if SEAKEEP_CLI_HAS_RUN
#include "run_case.hpp"
#include "sweep.hpp"
#endif

namespace seakeep::cli {

namespace fs = std::filesystem;
using namespace seakeep::geometry;

std::string data_directory() {
  if (const char* env = std::getenv("SEAKEEP_DATA_DIR"); env != nullptr && *env != '\0') return env;
  if (fs::exists(fs::path(SEAKEEP_SOURCE_DATA_DIR) / "s175_sections_shipx.csv")) return SEAKEEP_SOURCE_DATA_DIR;
  return SEAKEEP_INSTALLED_DATA_DIR;
}

PanelisationOptions options_for_panel_count(const HullSurface& hull, int total) {
  if (total <= 0) total = 1000;
  SEAKEEP_VERIFY(total >= 8, "--panels must be at least 8, got {}", total);
  // Measure the wetted hull's extent along u and along the girth on a trial mesh, then split the
  // panels so that they come out roughly square.
  const PanelMesh trial = panelise_wetted(hull, {16, 16, StationSpacing::uniform, 0.0, true});
  double along_u = 0.0;
  double along_v = 0.0;
  int quads = 0;
  for (Index p = 0; p < trial.panel_count(); ++p) {
    if (trial.is_triangle(p)) continue;
    along_v += (trial.corner(p, 1) - trial.corner(p, 0)).norm();
    along_u += (trial.corner(p, 3) - trial.corner(p, 0)).norm();
    ++quads;
  }
  const double ratio = quads > 0 && along_v > 0.0 ? along_u / along_v : 4.0;
  // nl/ng = √(L_u/G): panels longer along the hull than round the girth by √(L_u/G), between
  // square panels and the girth's larger curvature (for the Wigley this is close to the split that
  // minimises the volume error at a given count: 44 × 23 for 2000 panels).
  const double split = std::sqrt(ratio);
  const double per_side = 0.5 * total;
  const int ng = std::max(1, static_cast<int>(std::lround(std::sqrt(per_side / split))));
  const int nl = std::max(2, static_cast<int>(std::lround(per_side / ng)));
  return {nl, ng};
}

namespace {

struct Evaluated {
  PanelMesh wetted;
  Hydrostatics h;
  double draft = 0.0;
  std::optional<double> kg;
};

Evaluated evaluate(const HydrostaticsArgs& args) {
  SEAKEEP_VERIFY(std::isfinite(args.rho) && args.rho > 0, "--rho must be a positive density in kg/m³, got {}", args.rho);
  SEAKEEP_VERIFY(std::isfinite(args.g) && args.g > 0, "--g must be positive (m/s²), got {}", args.g);
  HullInput input = parse_hull(args.hull, data_directory(), args.draft);
  Evaluated e;
  e.kg = input.default_kg;
  if (args.kg >= 0.0) e.kg = args.kg;
  Vec6 xi = Vec6::Zero();
  if (input.is_mesh()) {
    PanelMesh body = input.mesh;
    const double keel = body.vertices.col(2).minCoeff();
    e.draft = -keel;
    if (args.draft >= 0.0) {
      SEAKEEP_VERIFY(args.draft > 0.0, "--draft must be positive, got {}", args.draft);
      xi[2] = -(args.draft - e.draft);
      e.draft = args.draft;
    }
    e.wetted = clip_below(body, calm_water(), Pose::from_displacements(xi));
  } else {
    const HullParticulars p = input.surface->particulars();
    e.draft = p.draft;
    if (args.draft >= 0.0 && !input.draft_applied) {
      SEAKEEP_VERIFY(args.draft > 0.0 && args.draft < p.depth,
                     "--draft {} m is outside the hull: a draft between 0 and the depth {} m is valid",
                     args.draft, p.depth);
      xi[2] = -(args.draft - p.draft);
      e.draft = args.draft;
    }
    const PanelisationOptions opts = options_for_panel_count(*input.surface, args.panels);
    e.wetted = panelise_below(*input.surface, calm_water(), Pose::from_displacements(xi), opts);
  }
  e.h = compute_hydrostatics(e.wetted);
  return e;
}

void write_matrix_json(std::ostream& out, const Mat6& c) {
  out << "[";
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      fmt::print(out, "{}{:.12g}", (i + j) > 0 ? ", " : "", c(i, j));
    }
  }
  out << "]";
}

}  // namespace

int run_hydrostatics(const HydrostaticsArgs& args, std::ostream& out) {
  const Evaluated e = evaluate(args);
  const Hydrostatics& h = e.h;
  const double mass = args.rho * h.volume;
  // Centre of gravity for the restoring matrix: above the centre of buoyancy (free floating at
  // rest); at KG when known, otherwise on the waterline (stated in the output).
  const double vcg = e.kg ? *e.kg - e.draft : 0.0;
  const Vec3 cog(h.centre_of_buoyancy.x(), h.centre_of_buoyancy.y(), vcg);
  const Mat6 c = restoring_matrix(h, mass, cog, args.rho, args.g);
  if (args.json) {
    out << "{";
    fmt::print(out, "\"hull\": \"{}\", \"panels\": {}, \"draft\": {:.12g}, \"rho\": {:.12g}, \"g\": {:.12g}, ",
               e.wetted.source, e.wetted.panel_count(), e.draft, args.rho, args.g);
    fmt::print(out, "\"volume\": {:.12g}, \"displacement_t\": {:.12g}, \"wetted_area\": {:.12g}, ",
               h.volume, mass / 1000.0, h.wetted_area);
    fmt::print(out, "\"waterplane_area\": {:.12g}, \"lcb\": {:.12g}, \"vcb\": {:.12g}, \"lcf\": {:.12g}, ",
               h.waterplane_area, h.centre_of_buoyancy.x(), h.centre_of_buoyancy.z(), h.centre_of_flotation.x());
    fmt::print(out, "\"bm_t\": {:.12g}, \"bm_l\": {:.12g}, ", h.bm_t, h.bm_l);
    if (e.kg) {
      fmt::print(out, "\"kg\": {:.12g}, \"gm_t\": {:.12g}, \"gm_l\": {:.12g}, ", *e.kg, gm_t(h, vcg), gm_l(h, vcg));
    }
    fmt::print(out, "\"restoring_cog\": [{:.12g}, {:.12g}, {:.12g}], \"restoring\": ", cog.x(), cog.y(), cog.z());
    write_matrix_json(out, c);
    out << "}\n";
    return 0;
  }
  fmt::print(out, "Hydrostatics of {} ({} panels)\n", e.wetted.source, e.wetted.panel_count());
  fmt::print(out, "  frame: x from midship positive forward, z from the waterline positive up; rho = {} kg/m3\n", args.rho);
  fmt::print(out, "  draft                  T     {:12.4f} m\n", e.draft);
  fmt::print(out, "  displaced volume       V     {:12.3f} m3\n", h.volume);
  fmt::print(out, "  displacement                 {:12.3f} t\n", mass / 1000.0);
  fmt::print(out, "  wetted area            S     {:12.3f} m2\n", h.wetted_area);
  fmt::print(out, "  waterplane area        A_WP  {:12.3f} m2\n", h.waterplane_area);
  fmt::print(out, "  centre of buoyancy     LCB   {:12.4f} m\n", h.centre_of_buoyancy.x());
  fmt::print(out, "                         VCB   {:12.4f} m   (KB {:.4f} m)\n", h.centre_of_buoyancy.z(),
             h.centre_of_buoyancy.z() + e.draft);
  fmt::print(out, "  centre of flotation    LCF   {:12.4f} m\n", h.centre_of_flotation.x());
  fmt::print(out, "  metacentric radii      BM_T  {:12.4f} m\n", h.bm_t);
  fmt::print(out, "                         BM_L  {:12.4f} m\n", h.bm_l);
  if (e.kg) {
    fmt::print(out, "  metacentric heights    GM_T  {:12.4f} m   (KG {:.4f} m)\n", gm_t(h, vcg), *e.kg);
    fmt::print(out, "                         GM_L  {:12.4f} m\n", gm_l(h, vcg));
  } else {
    fmt::print(out, "  metacentric heights    (give --kg)\n");
  }
  fmt::print(out, "  restoring matrix C about the origin (N/m, N, N m/rad), CG at ({:.4g}, {:.4g}, {:.4g}) m:\n",
             cog.x(), cog.y(), cog.z());
  for (int i = 0; i < 6; ++i) {
    out << "   ";
    for (int j = 0; j < 6; ++j) fmt::print(out, " {:13.5e}", c(i, j));
    out << "\n";
  }
  return 0;
}

// Output files named on the command line get their folder made first, as `run --out` does
// (`seakeep mesh wigley --vtk out/wigley.vtk` in a fresh checkout); a folder that cannot be made is
// an error naming it and the option.
namespace {
void make_parent_folder(const std::string& file, const char* option) {
  const fs::path parent = fs::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(fmt::format("{} {}: cannot create the folder {}: {}", option, file, parent.string(), ec.message()));
}
}  // namespace

int run_mesh(const MeshArgs& args, std::ostream& out) {
  HullInput input = parse_hull(args.hull, data_directory());
  PanelMesh mesh;
  if (input.is_mesh()) {
    mesh = args.to_deck ? input.mesh : clip_below(input.mesh, calm_water(), Pose{});
  } else {
    PanelisationOptions opts = options_for_panel_count(*input.surface, args.panels);
    mesh = args.to_deck ? panelise_to_deck(*input.surface, opts) : panelise_wetted(*input.surface, opts);
  }
  SEAKEEP_VERIFY(!args.vtk.empty(), "seakeep mesh: --vtk FILE is required");
  make_parent_folder(args.vtk, "--vtk");
  write_vtk(args.vtk, mesh, {{"area", mesh.areas}}, {{"normal", mesh.normals}});
  fmt::print(out, "wrote {} ({} panels, {} vertices, {} triangles) to {}\n", mesh.source, mesh.panel_count(),
             mesh.vertex_count(), [&] {
               int t = 0;
               for (Index p = 0; p < mesh.panel_count(); ++p) t += mesh.is_triangle(p) ? 1 : 0;
               return t;
             }(),
             args.vtk);
  return 0;
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    char* stop = nullptr;
    const double v = std::strtod(item.c_str(), &stop);
    if (item.empty() || *stop != '\0' || !std::isfinite(v) || v <= 0.0) {
      throw ParameterError(fmt::format("{}: '{}' is not a positive number (expected a comma-separated list such as 0.5,1,1.5)", option, item));
    }
    values.push_back(v);
    start = end + 1;
  }
  return values;
}

int run_radiation(const RadiationArgs& args, std::ostream& out) {
  const std::vector<double> omega = parse_list(args.omega, "--omega");
  SEAKEEP_VERIFY(args.wamit.empty() || (std::isfinite(args.wamit_length) && args.wamit_length > 0.0),
                 "--wamit-ulen {}: must be a positive length in metres", args.wamit_length);
  SEAKEEP_VERIFY(std::isfinite(args.speed), "--speed {}: must be a finite speed in m/s", args.speed);
  HullInput input = parse_hull(args.hull, data_directory());
  PanelMesh wetted;
  if (input.is_mesh()) {
    wetted = clip_below(input.mesh, calm_water(), Pose{});
  } else {
    wetted = panelise_wetted(*input.surface, options_for_panel_count(*input.surface, args.panels > 0 ? args.panels : 1000));
  }
  const Hydrostatics h = compute_hydrostatics(wetted);
  // Time scale from the waterplane: ℓ = √(A_WP/π) (the radius for a hemisphere).
  const double scale = std::sqrt(std::max(h.waterplane_area, 1e-6) / pi) ;
  const double tau = std::sqrt(scale / args.g);
  bem::RadiationOptions opt;
  // Defaults as in tests/bem/test_hemisphere_range.cpp, where heave and surge A, B of the hemisphere
  // hold 3 % of the peaks over 0.1 ≤ ka ≤ 3 (1024 panels, Δt = 0.15 √(ℓ/g), 40 √(ℓ/g), single
  // storage, rings removed).
  opt.dt = args.dt > 0.0 ? args.dt : 0.15 * tau;
  opt.duration = args.duration > 0.0 ? args.duration : 40.0 * tau;
  opt.storage = args.double_storage ? bem::CoefficientStorage::double_precision : bem::CoefficientStorage::single_precision;
  opt.g = args.g;
  opt.rho = args.rho;
  opt.speed = args.speed;
  if (args.speed_pressure == "tuck") {
    opt.speed_pressure = bem::SpeedPressure::tuck;
  } else if (args.speed_pressure != "bernoulli") {
    throw ParameterError(fmt::format("--speed-pressure '{}': expected 'bernoulli' (the default) or 'tuck'", args.speed_pressure));
  }
  if (args.progress) opt.progress = stderr_progress_reporter();
  bem::RadiationIrf irf = bem::radiation_irf(wetted, opt);
  if (!args.keep_rings) {
    for (const bem::InteriorRing& r : bem::remove_interior_rings(irf)) {
      if (!r.removed) continue;
      fmt::print(stderr, "radiation: removed an interior (irregular-frequency) ring from K{}{} at {:.4g} rad/s, amplitude {:.3g} of max |K{}{}| (--keep-rings keeps it)\n",
                 r.i + 1, r.j + 1, r.omega, r.amplitude, r.i + 1, r.j + 1);
    }
  }
  bem::FrequencyCoefficients fc = bem::frequency_coefficients(irf, omega);
  if (args.speed != 0.0 && !args.velocity_only) fc = bem::add_m_terms(fc, args.speed);
  out << "omega,i,j,added_mass,damping\n";
  for (std::size_t k = 0; k < omega.size(); ++k) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        fmt::print(out, "{:.15g},{},{},{:.15g},{:.15g}\n", omega[k], i + 1, j + 1, fc.added_mass[k](i, j), fc.damping[k](i, j));
      }
    }
  }
  if (!args.wamit.empty()) {
    io::WamitRadiation w;
    w.omega = omega;
    w.added_mass = fc.added_mass;
    w.damping = fc.damping;
    w.added_mass_zero = bem::zero_frequency_added_mass(irf);
    w.added_mass_infinite = irf.added_mass_infinite;
    make_parent_folder(args.wamit + ".1", "--wamit");
    io::write_wamit_1(args.wamit + ".1", w, {args.rho, args.g, args.wamit_length});
  }
  return 0;
}

namespace {

/// The mean wetted mesh of a hull argument, and the time scale √(ℓ/g), ℓ = √(A_WP/π).
struct WettedHull {
  PanelMesh mesh;
  double tau = 0.0;
};

WettedHull wetted_hull(const std::string& hull, int panels, double g) {
  HullInput input = parse_hull(hull, data_directory());
  WettedHull w;
  if (input.is_mesh()) {
    w.mesh = clip_below(input.mesh, calm_water(), Pose{});
  } else {
    w.mesh = panelise_wetted(*input.surface, options_for_panel_count(*input.surface, panels > 0 ? panels : 400));
  }
  const Hydrostatics h = compute_hydrostatics(w.mesh);
  w.tau = std::sqrt(std::sqrt(std::max(h.waterplane_area, 1e-6) / pi) / g);
  return w;
}

}  // namespace

double packet_peak_for(const std::vector<double>& omega) {
  SEAKEEP_VERIFY(!omega.empty(), "--omega: no frequency given");
  const double lo = *std::min_element(omega.begin(), omega.end());
  const double hi = *std::max_element(omega.begin(), omega.end());
  const double ratio = hi / lo;
  // One packet is ≥ 10 % of its peak over 0.2 ≤ ω/ω_p ≤ 2.2; leave a margin.
  constexpr double max_ratio = 10.0;
  if (ratio > max_ratio) {
    throw ParameterError(fmt::format(
        "--omega spans {} to {} rad/s, a ratio of {:.3g}; one wave packet covers at most {}:1 with accuracy: "
        "split the list into runs of at most that span",
        lo, hi, ratio, max_ratio));
  }
  // a(ν) = ν² e^{1−ν²} equal at ν_lo and r ν_lo: ν_lo² (r² − 1) = 2 ln r.
  const double nu_lo = ratio > 1.0 + 1e-9 ? std::sqrt(2.0 * std::log(ratio) / (ratio * ratio - 1.0)) : 1.0;
  return lo / nu_lo;
}

int run_excitation(const ExcitationArgs& args, std::ostream& out) {
  const std::vector<double> omega = parse_list(args.omega, "--omega");
  SEAKEEP_VERIFY(std::isfinite(args.heading), "--heading {}: must be a finite angle in degrees", args.heading);
  SEAKEEP_VERIFY(std::isfinite(args.rho) && args.rho > 0, "--rho must be a positive density in kg/m³, got {}", args.rho);
  SEAKEEP_VERIFY(std::isfinite(args.g) && args.g > 0, "--g must be positive (m/s²), got {}", args.g);
  SEAKEEP_VERIFY(args.dt >= 0.0 && std::isfinite(args.dt), "--dt {}: must be a positive time step in seconds", args.dt);
  SEAKEEP_VERIFY(args.duration >= 0.0 && std::isfinite(args.duration), "--duration {}: must be positive (seconds)",
                 args.duration);
  SEAKEEP_VERIFY(args.wamit.empty() || (std::isfinite(args.wamit_length) && args.wamit_length > 0.0),
                 "--wamit-ulen {}: must be a positive length in metres", args.wamit_length);
  const double peak = packet_peak_for(omega);
  const WettedHull hull = wetted_hull(args.hull, args.panels, args.g);
  bem::DiffractionOptions opt;
  opt.dt = args.dt > 0.0 ? args.dt : 0.1 * hull.tau;
  const double top = *std::max_element(omega.begin(), omega.end());
  SEAKEEP_VERIFY(top * opt.dt <= 0.5,
                 "--dt {} s is too coarse for --omega up to {} rad/s: use at most {:.4g} s (about 12 steps a period)",
                 opt.dt, top, 0.5 / top);
  opt.heading_deg = args.heading;
  opt.peak_frequency = peak;
  opt.g = args.g;
  opt.rho = args.rho;
  const double t0 = bem::packet_focus_time(hull.mesh, args.heading, peak, args.g);
  opt.duration = args.duration > 0.0 ? args.duration : bem::packet_passage_end(t0, peak) + 40.0 * hull.tau;
  if (args.progress) opt.progress = stderr_progress_reporter();
  const bem::DiffractionRecord record = bem::diffraction_run(hull.mesh, opt);
  const bem::ExcitationCoefficients x = bem::excitation_from_diffraction(record, omega);
  out << "omega,heading_deg,mode,re,im,abs,phase_deg\n";
  for (std::size_t k = 0; k < omega.size(); ++k) {
    for (int j = 0; j < 6; ++j) {
      const std::complex<double> v = x.total[k](j);
      fmt::print(out, "{:.15g},{:.15g},{},{:.15g},{:.15g},{:.15g},{:.15g}\n", omega[k], args.heading, j + 1, v.real(),
                 v.imag(), std::abs(v), std::arg(v) * 180.0 / pi);
    }
  }
  if (!args.wamit.empty()) {
    io::WamitExcitation w;
    w.omega = omega;
    w.heading_deg = {args.heading};
    w.force.emplace_back(x.total.begin(), x.total.end());
    make_parent_folder(args.wamit + ".3", "--wamit");
    io::write_wamit_3(args.wamit + ".3", w, {args.rho, args.g, args.wamit_length});
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"seakeep: 3-D time-domain seakeeping with a transient free-surface Green function"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "seakeep 0.1.0");

  const std::string hull_help =
      "hull: wigley | wigley-parabolic | s175 | hemisphere:radius=R | cylinder:radius=R,draft=T | "
      "a mesh file (.gdf, .stl, .dat) | an offsets table (.csv)";
  HydrostaticsArgs hs;
  auto* hydro = app.add_subcommand("hydrostatics", "hydrostatic particulars and the 6x6 restoring matrix");
  hydro->add_option("HULL", hs.hull, hull_help)->required();
  hydro->add_option("--draft", hs.draft, "draft T [m] (default: the hull's design draft)");
  hydro->add_option("--kg", hs.kg, "height of the centre of gravity above the keel [m]");
  hydro->add_option("--panels", hs.panels, "approximate number of panels on the wetted hull (default 1000)");
  hydro->add_option("--rho", hs.rho, "water density [kg/m3] (default 1025)");
  hydro->add_option("--g", hs.g, "gravitational acceleration [m/s2] (default 9.81)");
  hydro->add_flag("--json", hs.json, "print one JSON object instead of a table");

  MeshArgs ms;
  auto* mesh = app.add_subcommand("mesh", "panelise a hull and write the mesh as a VTK file for ParaView");
  mesh->add_option("HULL", ms.hull, hull_help)->required();
  mesh->add_option("--panels", ms.panels, "approximate number of panels on the wetted hull (default 1000)");
  mesh->add_option("--vtk", ms.vtk, "output file (legacy VTK polydata)")->required();
  mesh->add_flag("--to-deck", ms.to_deck, "mesh the whole hull up to the deck instead of the wetted part");

  RadiationArgs rs;
  auto* radiation = app.add_subcommand(
      "radiation", "added mass and damping A(w), B(w) from the time-domain radiation impulse response (zero or forward speed); "
                   "CSV omega,i,j,added_mass,damping, moments about the hull-frame origin (midship, waterline)");
  radiation->add_option("HULL", rs.hull, hull_help)->required();
  radiation->add_option("--omega", rs.omega, "comma-separated frequencies [rad/s]")->required();
  radiation->add_option("--panels", rs.panels, "approximate number of wetted panels (default 1000)");
  radiation->add_option("--speed", rs.speed,
                        "forward speed U [m/s] along +x (default 0); A, B then include the Neumann-Kelvin m-terms "
                        "(A_j5 -= U B_j3/w^2, B_j5 += U A_j3, A_j6 += U B_j2/w^2, B_j6 -= U A_j2)");
  radiation->add_flag("--velocity-only", rs.velocity_only, "at speed: the velocity-impulse coefficients without the m-terms");
  radiation->add_option("--speed-pressure", rs.speed_pressure,
                        "at speed, the -U dphi/dx force: bernoulli (direct, the default) or tuck (Tuck's theorem, as strip "
                        "theory; satisfies Timman-Newman)");
  radiation->add_flag("--keep-rings", rs.keep_rings,
                      "keep interior (irregular-frequency) rings in K(t) instead of removing them (bem/irregular_frequency.hpp)");
  radiation->add_option("--dt", rs.dt, "time step [s] (default 0.15 sqrt(l/g), l = sqrt(A_WP/pi))");
  radiation->add_flag("--double-storage", rs.double_storage,
                      "keep the memory coefficients in double precision (default single: half the memory, error ~1e-7)");
  radiation->add_option("--duration", rs.duration, "impulse-response length [s] (default 40 sqrt(l/g))");
  radiation->add_option("--rho", rs.rho, "water density [kg/m3] (default 1025)");
  radiation->add_option("--g", rs.g, "gravitational acceleration [m/s2] (default 9.81)");
  radiation->add_option("--wamit", rs.wamit, "also write WAMIT's PREFIX.1 (nondimensional; PER = -1 and 0: A(0), A-infinity)");
  radiation->add_option("--wamit-ulen", rs.wamit_length, "WAMIT length scale ULEN [m] (default 1)");

  ExcitationArgs xs;
  auto* excitation = app.add_subcommand(
      "excitation", "wave excitation force X(w) per unit amplitude from a time-domain diffraction run (zero speed, "
                    "transient wave packet); CSV omega,heading_deg,mode,re,im,abs,phase_deg, F = Re(X A e^(iwt)) for "
                    "the crest Re(A e^(iwt)) at the origin, moments about the hull-frame origin");
  excitation->add_option("HULL", xs.hull, hull_help)->required();
  excitation->add_option("--omega", xs.omega, "comma-separated frequencies [rad/s], spanning at most 10:1")->required();
  excitation->add_option("--heading", xs.heading,
                         "wave heading [deg]: the direction the waves travel to, from +x towards +y (180: head seas)")
      ->required();
  excitation->add_option("--panels", xs.panels, "approximate number of wetted panels (default 400)");
  excitation->add_option("--dt", xs.dt, "time step [s] (default 0.1 sqrt(l/g), l = sqrt(A_WP/pi))");
  excitation->add_option("--duration", xs.duration, "record length [s] (default: the packet's passage + 40 sqrt(l/g))");
  excitation->add_option("--rho", xs.rho, "water density [kg/m3] (default 1025)");
  excitation->add_option("--g", xs.g, "gravitational acceleration [m/s2] (default 9.81)");
  excitation->add_option("--wamit", xs.wamit, "also write WAMIT's PREFIX.3 (nondimensional excitation)");
  excitation->add_option("--wamit-ulen", xs.wamit_length, "WAMIT length scale ULEN [m] (default 1)");

#if SEAKEEP_CLI_HAS_RUN
  RunArgs run_args;
  auto* run_cmd = app.add_subcommand(
      "run", "run a simulation case file: writes OUT/timeseries.csv as it goes and OUT/summary.json at the end");
  run_cmd->add_option("CASE", run_args.case_file, "case file (TOML), e.g. examples/cases/fig06_wigley_fn020_wl12_ka008.toml")->required();
  run_cmd->add_option("--set", run_args.overrides, "override a case key, e.g. --set level=2 --set wave.length_ratio=1.5");
  run_cmd->add_option("--out", run_args.out, "output folder (default: out)");
  run_cmd->add_option("--vtk-every", run_args.vtk_every,
                      "every N steps (and at t = 0) write the wetted hull (pressure, phi, wet/dry) and the incident "
                      "wave patch as .vtp files under OUT/vtk/, listed in the ParaView collection OUT/run.pvd")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--memory-limit", run_args.memory_limit,
                      "memory the run may take, e.g. 8G or 512M (default: 90 % of MemAvailable); a run that would not fit "
                      "is refused before it starts, with the numbers (exit status 9)");
  run_cmd->add_flag("--single-storage", run_args.single_storage,
                    "keep the memory coefficients in single precision: half the history's memory, memory sums to ~1e-6");
  run_cmd->add_flag("--quiet", run_args.quiet, "no progress bar and no opening line: only the final summary line on stderr");
  run_cmd->add_option("--checkpoint-every", run_args.checkpoint_every,
                      "every N steps write the restartable state of the run to OUT/checkpoint.skc (atomically; "
                      "every level); Ctrl-C writes one in any case and exits with status 130 (SIGTERM: 143)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--resume", run_args.resume,
                    "continue the run from OUT/checkpoint.skc (same CASE, --set values and --out): the result is that "
                    "of the uninterrupted run");
  run_cmd->add_option("--stop-after", run_args.stop_after,
                      "stop after step N (counted from t = 0) as Ctrl-C does: checkpoint, time series so far, exit "
                      "status 130 (a batch job inside a time limit)")
      ->check(CLI::NonNegativeNumber);
  run_args.catch_interrupt = true;

  SweepArgs sweep_args;
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "run a case matrix (docs/sweep.md): each case a `seakeep run` into OUT/cases/<id>/, locally in --jobs "
               "processes or under `mpirun -n K` across the ranks; merged into OUT/sweep.csv");
  sweep_cmd->add_option("SWEEP", sweep_args.file, "sweep file (TOML), e.g. examples/sweeps/wigley_heading_wavelength.toml")->required();
  sweep_cmd->add_option("--out", sweep_args.out, "output folder (default: sweep)");
  sweep_cmd->add_option("--jobs", sweep_args.jobs, "cases run at a time on this machine (default: one per hardware thread)")
      ->check(CLI::PositiveNumber);
  sweep_cmd->add_option("--threads", sweep_args.threads, "OpenMP threads of every case (default 1)")->check(CLI::PositiveNumber);
  sweep_cmd->add_flag("--resume", sweep_args.resume, "continue a sweep in OUT: skip the cases that finished (their summary.json)");
  sweep_cmd->add_flag("--in-process", sweep_args.in_process, "run the cases one after another in this process (no worker processes)");
  sweep_cmd->add_flag("--quiet", sweep_args.quiet, "no line per finished case");
  sweep_cmd->add_option("--memory-limit", sweep_args.memory_limit,
                        "memory the sweep may take on this machine, e.g. 16G (default: 90 % of MemAvailable); the cases "
                        "running at once share it, each refused over its part (exit status 9, status error)");
#endif

  double green_g = 9.81;
  auto* green = app.add_subcommand(
      "green-eval",
      "evaluate the transient free-surface Green function: reads lines 'R Z t' (m, m, s) from stdin, "
      "writes CSV R,Z,t,Gf,Gf_t,dGft_dR,dGft_dZ to stdout");
  green->add_option("--g", green_g, "gravitational acceleration [m/s2] (default 9.81)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*hydro) return run_hydrostatics(hs, std::cout);
    if (*mesh) return run_mesh(ms, std::cout);
    if (*radiation) return run_radiation(rs, std::cout);
    if (*excitation) return run_excitation(xs, std::cout);
#if SEAKEEP_CLI_HAS_RUN
    if (*run_cmd) return run_case(run_args, std::cerr);
    if (*sweep_cmd) return run_sweep(sweep_args, std::cerr);
#endif
    if (*green) return run_green_eval(std::cin, std::cout, std::cerr, green_g);
  } catch (const seakeep::DivergenceError& e) {
    // The watchdog: 4, or 6 (singular influence matrix), 7 (wetted surface lost); docs/robustness.md.
    std::cerr << "seakeep: stopped: " << e.what() << "\n";
    return seakeep::exit_status(e);
  } catch (const seakeep::Error& e) {
    // 2, or 8 (a wave that did not converge), 9 (over the memory budget).
    std::cerr << "seakeep: error: " << e.what() << "\n";
    return seakeep::exit_status(e);
  } catch (const std::exception& e) {
    std::cerr << "seakeep: internal error: " << e.what() << "\n";
    return 3;
  }
  return 1;
}

}  // namespace seakeep::cli
