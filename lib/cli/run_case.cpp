// SPDX-License-Identifier: Apache-2.0
#include "run_case.hpp"

#include "probe_rate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <utility>

#include <sys/resource.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/core/progress.hpp>
#include <seakeep/core/state_archive.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/offsets_hull.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/io/case_file.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/post/analysis.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/fenton.hpp>
#include <seakeep/waves/irregular_sea.hpp>
#include <seakeep/waves/ramped_wave.hpp>
#include <seakeep/waves/spectrum.hpp>

#include "commands.hpp"
#include "hull_input.hpp"

namespace seakeep::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* columns[] = {"t", "surge", "sway", "heave", "roll", "pitch", "yaw", "rel_motion", "rw1", "rw2",
                                   "rw3", "rel_velocity", "rvel1", "rvel2", "rvel3", "slam_pressure"};
constexpr int n_columns = 16;

/// The progress of `seakeep run` on stderr: a bar with simulated time, steps per second and the
/// time left, redrawn at most four times a second, only when stderr is a terminal and not --quiet;
/// the final summary line is printed in every case (finish()).
class RunProgress {
 public:
  RunProgress(bool draw, int steps, double duration)
      : draw_(draw), steps_(steps), duration_(duration), start_(std::chrono::steady_clock::now()) {}

  void update(double fraction) {
    if (!draw_) return;
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    if (!started_) {  // the rate counts from the first step, after the model was built
      started_ = true;
      first_ = now;
      first_fraction_ = fraction;
    }
    const double stepping = std::chrono::duration<double>(now - first_).count();
    const double rate = stepping > 0.0 ? (fraction - first_fraction_) * steps_ / stepping : 0.0;
    const double left = rate > 0.0 ? (1.0 - fraction) * steps_ / rate : 0.0;
    constexpr int width = 30;
    const int filled = std::min(width, static_cast<int>(fraction * width));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %5.1f %%  t %.1f / %.1f s  %.1f steps/s  left %s   ", bar.c_str(), 100.0 * fraction,
                 fraction * duration_, duration_, rate, clock(left).c_str());
    std::fflush(stderr);
    drawn_ = true;
  }

  /// Ends the bar's line and prints the summary line.
  void finish(std::ostream& log, const std::string& written) {
    if (drawn_) std::fprintf(stderr, "\n");
    const double elapsed = seconds(std::chrono::steady_clock::now());
    fmt::print(log, "seakeep run: {} steps, {:.6g} s simulated in {:.3g} s ({:.3g} steps/s); wrote {}\n", steps_, duration_,
               elapsed, elapsed > 0.0 ? steps_ / elapsed : 0.0, written);
  }

  [[nodiscard]] double elapsed() const { return seconds(std::chrono::steady_clock::now()); }

 private:
  [[nodiscard]] double seconds(std::chrono::steady_clock::time_point t) const {
    return std::chrono::duration<double>(t - start_).count();
  }
  static std::string clock(double s) {
    const long total = std::lround(s);
    return fmt::format("{}:{:02d}:{:02d}", total / 3600, (total / 60) % 60, total % 60);
  }

  bool draw_;
  bool drawn_ = false;
  int steps_;
  double duration_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
  bool started_ = false;
  std::chrono::steady_clock::time_point first_{};
  double first_fraction_ = 0.0;
};

/// A named per-cell field of a VTK XML PolyData file.
using CellField = std::pair<std::string, Eigen::VectorXd>;

/// Writes vertices and panels (−1 in column 3 for a triangle) as an ASCII VTK XML PolyData file
/// (.vtp), the format ParaView's .pvd collections list, with per-cell fields.
void write_vtp(const fs::path& path, const Points& vertices, const geometry::PanelIndices& panels, const std::vector<CellField>& fields) {
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("cannot write {}", path.string()));
  fmt::print(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                  "<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
                  "NumberOfPolys=\"{}\">\n",
             vertices.rows(), panels.rows());
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Index v = 0; v < vertices.rows(); ++v) fmt::print(out, "{:.9g} {:.9g} {:.9g}\n", vertices(v, 0), vertices(v, 1), vertices(v, 2));
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Index p = 0; p < panels.rows(); ++p) {
    const int corners = panels(p, 3) < 0 ? 3 : 4;
    for (int k = 0; k < corners; ++k) fmt::print(out, "{}{}", k ? " " : "", panels(p, k));
    out << "\n";
  }
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  long offset = 0;
  for (Index p = 0; p < panels.rows(); ++p) {
    offset += panels(p, 3) < 0 ? 3 : 4;
    fmt::print(out, "{}\n", offset);
  }
  out << "</DataArray>\n</Polys>\n";
  if (!fields.empty()) fmt::print(out, "<CellData Scalars=\"{}\">\n", fields.front().first);
  for (const auto& [name, values] : fields) {
    if (values.size() != panels.rows()) throw Error(fmt::format("{}: field '{}' has {} values for {} cells", path.string(), name, values.size(), panels.rows()));
    fmt::print(out, "<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", name);
    for (Index p = 0; p < values.size(); ++p) fmt::print(out, "{:.9g}\n", values[p]);
    out << "</DataArray>\n";
  }
  if (!fields.empty()) out << "</CellData>\n";
  out << "</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw Error(fmt::format("error writing {}", path.string()));
}

/// One entry of the ParaView collection: a time, a part (0 hull, 1 wave) and a file relative to it.
struct CollectionEntry {
  double t;
  int part;
  std::string file;
};

/// Rewrites the .pvd collection (through a temporary file, so a reader never sees half of it).
void write_pvd(const fs::path& path, const std::vector<CollectionEntry>& entries) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw Error(fmt::format("cannot write {}", tmp.string()));
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto& e : entries) {
      fmt::print(out, "<DataSet timestep=\"{:.10g}\" group=\"\" part=\"{}\" name=\"{}\" file=\"{}\"/>\n", e.t, e.part,
                 e.part == 0 ? "hull" : "incident_wave", e.file);
    }
    out << "</Collection>\n</VTKFile>\n";
  }
  fs::rename(tmp, path);
}

/// The incident wave of a case (length scale L for λ/L), switched on over the case's ramp.
std::shared_ptr<const waves::IncidentWave> make_wave(const io::Case& c, double length, double* omega, double* k) {
  *omega = 0.0;
  *k = 0.0;
  if (c.wave.type == "none") return nullptr;
  waves::LinearWaveOptions opt;
  opt.heading = c.wave.heading_deg * pi / 180.0;
  opt.gravity = c.g;
  opt.density = c.rho;
  std::shared_ptr<const waves::IncidentWave> wave;
  if (c.wave.type == "regular" || c.wave.type == "fenton") {
    double lambda = 0.0;
    if (c.wave.length_ratio) lambda = *c.wave.length_ratio * length;
    if (c.wave.length) lambda = *c.wave.length;
    if (c.wave.period) {
      const double w = 2.0 * pi / *c.wave.period;
      lambda = 2.0 * pi * c.g / (w * w);  // deep water
    }
    *k = 2.0 * pi / lambda;
    *omega = std::sqrt(c.g * *k);
    const double amplitude = c.wave.amplitude ? *c.wave.amplitude : *c.wave.steepness / *k;
    SEAKEEP_VERIFY(amplitude >= 0.0, "{}: wave amplitude {} m must not be negative", c.source, amplitude);
    if (c.wave.type == "fenton") {
      // The steady nonlinear wave of height H = 2A (throws WaveConvergenceError when it does not converge).
      waves::FentonParameters f;
      f.height = 2.0 * amplitude;
      if (c.wave.period) {
        f.period = *c.wave.period;
      } else {
        f.length = lambda;
      }
      f.heading = opt.heading;
      f.gravity = c.g;
      f.density = c.rho;
      auto fenton = std::make_shared<waves::FentonWave>(f);
      *k = fenton->wavenumber();
      *omega = 2.0 * pi / fenton->period();
      wave = fenton;
    } else {
      wave = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(amplitude, lambda, 0.0, opt));
    }
  } else {
    const auto spectrum = waves::make_spectrum(
        c.wave.type, {c.wave.significant_height, c.wave.type == "ittc" ? c.wave.mean_period : c.wave.peak_period, c.wave.gamma});
    waves::IrregularSeaOptions sea;
    sea.components = c.wave.components;
    sea.seed = c.wave.seed;
    sea.wave = opt;
    wave = std::make_shared<waves::IrregularSea>(*spectrum, sea);
  }
  return c.ramp > 0.0 ? std::make_shared<waves::RampedWave>(wave, c.ramp) : wave;
}

/// Relative motion and velocity of a hull point (Singh & Sen 2007 eq. (26)).
struct Relative {
  double rw1 = 0, rw2 = 0, rw3 = 0, rvel1 = 0, rvel2 = 0, rvel3 = 0;
  [[nodiscard]] double motion() const { return rw1 - rw2 - rw3; }
  [[nodiscard]] double velocity() const { return rvel1 - rvel2 - rvel3; }
};

Vec3 point_position(const Vec6& xi, const Vec3& cog, const Vec3& probe) {
  Vec6 angles = Vec6::Zero();
  angles.tail<3>() = xi.tail<3>();
  const Pose rotation = Pose::from_displacements(angles);
  return cog + xi.head<3>() + rotation.rotation * (probe - cog);
}

/// Ctrl-C (SIGINT) or SIGTERM (what batch schedulers send at a time limit) while stepping: the first
/// one asks the run to stop after the step under way (it then writes its checkpoint) and is
/// remembered for the exit status (128 + its number, as a shell reports it); a second one ends the
/// process at once, as without the handler.
volatile std::sig_atomic_t interrupt_requested = 0;

void on_run_interrupt(int signal_number) {
  if (interrupt_requested != 0) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  interrupt_requested = signal_number;
}

/// The SIGINT and SIGTERM handlers for the lifetime of one run, the previous ones restored after it.
class InterruptGuard {
 public:
  explicit InterruptGuard(bool on) : on_(on) {
    interrupt_requested = 0;
    if (!on_) return;
    struct sigaction sa {};
    sa.sa_handler = on_run_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &previous_int_);
    sigaction(SIGTERM, &sa, &previous_term_);
  }
  ~InterruptGuard() {
    if (!on_) return;
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  bool on_;
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// Version of the checkpoint layout (the sections below and those of the layers). 2: the panel
/// source strengths σ of levels 1–2 and the state of levels 3–4. 3: the level-3 solver's far-history
/// coarsening (T_far, stride). 4: φ and ∂φ/∂z at the field points of every level (rvel2 = V_D), no
/// longer the previous rw2 sample.
constexpr std::int64_t checkpoint_format = 4;
constexpr std::int64_t byte_order_mark = 0x0102030405060708;

}  // namespace

std::string checkpoint_path(const std::string& out) { return (fs::path(out) / "checkpoint.skc").string(); }

const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> names(std::begin(columns), std::end(columns));
  return names;
}

// Keep in step with the --version flag in commands.cpp (tests/cli/test_cli_vtk.cpp checks it).
const char* seakeep_version() { return "0.1.0"; }

int run_case(const RunArgs& args, std::ostream& log) {
  const io::Case c = io::read_case(args.case_file, args.overrides);
  // A case file has no draft key, which an offsets table needs (its z is above the baseline): refuse it
  // here, naming the case, rather than with parse_hull's "needs --draft", an option `run` does not have.
  if (hull_file_extension(c.hull) == ".csv") {
    throw ParameterError(fmt::format("{}: hull '{}' is an offsets table, which `run` does not take yet (a case file has "
                                     "no draft for it); use a built-in hull: wigley, wigley-parabolic, s175, "
                                     "hemisphere:radius=R or cylinder:radius=R,draft=T", c.source, c.hull));
  }
  HullInput input = parse_hull(c.hull, data_directory());
  if (input.is_mesh()) {
    throw ParameterError(fmt::format("{}: hull '{}' is a mesh file; a simulation needs a hull surface: wigley, "
                                     "wigley-parabolic, s175, hemisphere:radius=R or cylinder:radius=R,draft=T", c.source, c.hull));
  }
  const geometry::HullParticulars p = input.surface->particulars();

  motion::SimulationSetup setup;
  setup.hull = input.surface;
  setup.mass = c.mass;
  setup.cog = c.cog;
  setup.radii_of_gyration = c.radii_of_gyration;
  if (c.hull == "s175") {
    // The S175 loading of data/s175_sections_shipx.csv (its header): LCG 84.95 m from AP, VCG 9.55 m,
    // r44 8.331 m, r55 = r66 = 42.0 m; the mass is the displaced mass of the mesh unless the case says.
    const geometry::S175LoadingData loading;
    if (!setup.cog) setup.cog = loading.cog();
    if (!setup.radii_of_gyration) setup.radii_of_gyration = Vec3(loading.r44, loading.r55, loading.r66);
  }
  const double froude_speed = c.froude ? *c.froude * std::sqrt(c.g * p.length) : 0.0;
  setup.speed = c.speed ? *c.speed : froude_speed;
  double omega = 0.0;
  double k = 0.0;
  setup.wave = make_wave(c, p.length, &omega, &k);
  setup.level = static_cast<forces::Level>(c.level);
  if (c.memory_length) setup.memory_length = *c.memory_length;
  if (c.far_history_lag) setup.far_history_lag = *c.far_history_lag;
  setup.far_history_stride = c.far_history_stride;
  if (c.reference_lag) setup.reference_lag = *c.reference_lag;
  setup.carry_neighbours = c.carry_neighbours;
  setup.dry_points = c.dry_points == "continued" ? forces::DryPointRule::continued : forces::DryPointRule::zero;
  setup.convective_term = c.convective_term;
  setup.quadratic_pressure = c.quadratic_pressure;
  setup.dt = c.dt;
  setup.duration = c.duration;
  setup.free_dofs = c.free;
  setup.integrator = c.integrator == "euler"                 ? motion::IntegratorKind::forward_euler
                     : c.integrator == "semi_implicit_euler" ? motion::IntegratorKind::semi_implicit_euler
                                                            : motion::IntegratorKind::rk4;
  setup.wetted_mesh = {c.panels_length, c.panels_girth};
  setup.fk_mesh = {c.panels_length, 2 * c.panels_girth};
  setup.fk_subdivision = c.fk_subdivision;
  setup.near_adaptive = c.near_pairs == "adaptive";
  setup.steady_disturbance = c.steady_disturbance;
  setup.g = c.g;
  setup.rho = c.rho;
  SEAKEEP_VERIFY(args.vtk_every >= 0, "--vtk-every {}: give a number of steps ≥ 1 (0: no VTK output)", args.vtk_every);

  SEAKEEP_VERIFY(args.checkpoint_every >= 0, "--checkpoint-every {}: give a number of steps ≥ 1 (0: none)", args.checkpoint_every);

  // The memory budget (issue 8): the run's history and matrices are sized against it in check_setup,
  // before the assembly and before any output; a refusal names the budget's source.
  const MemoryBudget budget = memory_budget(args.memory_limit);
  setup.memory_budget_bytes = budget.bytes;
  if (args.single_storage) setup.history_storage = bem::CoefficientStorage::single_precision;
  const motion::SimulationInfo info = [&] {
    try {
      return motion::check_setup(setup);
    } catch (const ResourceError& e) {
      throw ResourceError(fmt::format("{}: {} (the budget: {}; single-precision storage: --single-storage)", c.source, e.what(),
                                      budget.source));
    }
  }();
  if (c.level >= 3) {
    // Levels 3–4: the past wetted surfaces the run will store, against the same budget, before the
    // first step and before any output (the solver's own check stops a run only when it gets there).
    geometry::PanelisationOptions mean_options = setup.wetted_mesh;
    mean_options.half = false;
    const geometry::PanelMesh mean = geometry::panelise_wetted(*setup.hull, mean_options);
    const long segments = setup.speed != 0.0 ? static_cast<long>(mean.waterline.size()) : 0L;
    // Panels a step: the re-panelised meshes have at most panels_length strips of panels_girth panels
    // a side where neighbouring stations keep the full girth count (geometry/panelise.cpp; fewer at
    // collapsing stations), the mean mesh's count where it has more.
    const long panels = std::max(static_cast<long>(info.wetted_panels), 2L * c.panels_length * c.panels_girth);
    check_level3_memory(level3_memory(panels, segments, info.steps, c.reference_lag.has_value(),
                                      level3_reference_rows(mean, info.steps)),
                        budget, c.dt, c.source);
  }
  // The bar only where someone watches it: a terminal, and not --quiet.
  auto progress = std::make_shared<RunProgress>(args.progress && !args.quiet && isatty(STDERR_FILENO) == 1,
                                                info.steps, c.duration);
  setup.progress = [progress](std::string_view, double fraction) { progress->update(fraction); };
  if (!args.quiet) {
    setup.notice = [](std::string_view message) { fmt::print(stderr, "seakeep: note: {}\n", message); };
  }
  const Vec3 cog = info.mass_properties.cog;
  const Vec3 probe = c.probe ? *c.probe : Vec3(0.5 * p.length, 0.0, -p.draft);  // FP, keel
  const double probe_height = probe.z();
  const double probe_dx = 1e-4 * p.length;  // levels 3–4: the x step of rw2's ∂φ/∂x (below)
  {
    // The disturbance at one point fixed in the ship frame, the centroid of the mean wetted panel
    // nearest to the probe's waterline point (where levels 1–2 take rw2 from the panel), by eq. (12)
    // at the point: rvel2 = ∂φ/∂z there at every level (the paper's V_D, Singh & Sen 2007 below
    // eq. 26), and at levels 3–4 rw2's φ whether or not a wetted panel lies near it (probe_rate.hpp).
    geometry::PanelisationOptions mean_options = setup.wetted_mesh;
    mean_options.half = false;
    const geometry::PanelMesh mean = geometry::panelise_wetted(*setup.hull, mean_options);
    const Points& centroids = mean.centroids;
    Index best = 0;
    for (Index i = 1; i < centroids.rows(); ++i) {
      if ((centroids.row(i).transpose() - Vec3(probe.x(), probe.y(), 0.0)).norm() <
          (centroids.row(best).transpose() - Vec3(probe.x(), probe.y(), 0.0)).norm()) {
        best = i;
      }
    }
    // With the points a step h either side along x, for the −U ∂φ/∂x of the earth-frame ∂φ/∂t by a
    // central difference (relative error about (h/panel)² ≈ 1e-5). The three lie 2h off the mean hull
    // into the water, so that the difference takes the fluid side's ∂φ/∂x, as levels 1–2 do, and not the
    // mean of both sides of the source sheet (they differ by σ n_x / 2 where the normal has an x part).
    const Vec3 n = mean.normals.row(best).transpose();
    const Vec3 centre = centroids.row(best).transpose() + 2.0 * probe_dx * n;
    setup.field_points.resize(c.level >= 3 ? 3 : 1, 3);  // levels 1–2 take rw2 from the panel
    setup.field_points.row(0) = centre.transpose();
    if (c.level >= 3) {
      setup.field_points.row(1) = (centre + probe_dx * Vec3::UnitX()).transpose();
      setup.field_points.row(2) = (centre - probe_dx * Vec3::UnitX()).transpose();
    }
    setup.field_normals = n.transpose().replicate(setup.field_points.rows(), 1);
  }

  fs::create_directories(args.out);
  const fs::path series_path = fs::path(args.out) / "timeseries.csv";
  std::ofstream series;

  std::vector<std::vector<double>> data(n_columns);
  int nearest_panel = -1;
  ProbeRate probe_rate;  // levels 3–4: rw2's ∂φ/∂t (probe_rate.hpp)
  const double h = 1e-4;

  // VTK: the force model's own wetted mesh with its panel values (write_vtk_step), and the incident
  // wave on a patch of 2L × L around the hull.
  const fs::path vtk_dir = fs::path(args.out) / "vtk";
  const fs::path pvd_path = fs::path(args.out) / "run.pvd";
  std::vector<CollectionEntry> collection;
  Points patch_vertices;
  geometry::PanelIndices patch_panels;
  constexpr int patch_nx = 40;
  constexpr int patch_ny = 20;
  if (args.vtk_every > 0) {
    fs::create_directories(vtk_dir);
    patch_vertices.resize((patch_nx + 1) * (patch_ny + 1), 3);
    patch_panels.resize(patch_nx * patch_ny, 4);
    for (int j = 0; j <= patch_ny; ++j) {
      for (int i = 0; i <= patch_nx; ++i) {
        patch_vertices.row(j * (patch_nx + 1) + i) << p.length * (-1.0 + 2.0 * i / patch_nx),
            p.length * (-0.5 + 1.0 * j / patch_ny), 0.0;
      }
    }
    for (int j = 0; j < patch_ny; ++j) {
      for (int i = 0; i < patch_nx; ++i) {
        const int a = j * (patch_nx + 1) + i;
        patch_panels.row(j * patch_nx + i) << a, a + 1, a + patch_nx + 2, a + patch_nx + 1;  // counter-clockwise from above
      }
    }
  }
  int sample_index = 0;

  // Checkpoints (OUT/checkpoint.skc): a header that names the case and the version, this driver's
  // state (the time series' length, the columns kept for the summary, the VTK collection) and the
  // simulation's own archive (motion, then the force model, then the BEM history).
  const std::string ckpt_path = checkpoint_path(args.out);
  std::string case_identity = read_file_bytes(args.case_file);
  for (const std::string& o : args.overrides) case_identity += "\n--set " + o;
  if (args.single_storage) case_identity += "\n--single-storage";  // changes the memory sums' rounding
  const auto case_fingerprint = static_cast<std::int64_t>(fingerprint(case_identity));
  std::string case_label = args.case_file;
  for (const std::string& o : args.overrides) case_label += " --set " + o;
  if (args.single_storage) case_label += " --single-storage";
  int checkpoint_step = -1;
  auto write_checkpoint = [&](int step, double t, const std::string& simulation_state) {
    StateWriter w;
    w.section("seakeep.checkpoint");
    w.put(std::string_view("seakeep checkpoint"));
    w.put(checkpoint_format);
    w.put(byte_order_mark);
    w.put(std::string_view(seakeep_version()));
    w.put(case_fingerprint);
    w.put(std::string_view(case_label));
    w.section("cli.run_case");
    w.put(static_cast<std::int64_t>(step));
    w.put(t);
    w.put(static_cast<std::int64_t>(series.tellp()));
    w.put(static_cast<std::int64_t>(sample_index));
    w.put(static_cast<std::int64_t>(nearest_panel));
    probe_rate.save(w);
    for (const std::vector<double>& column : data) w.put(column);
    w.put(static_cast<std::int64_t>(collection.size()));
    for (const CollectionEntry& e : collection) {
      w.put(e.t);
      w.put(static_cast<std::int64_t>(e.part));
      w.put(std::string_view(e.file));
    }
    w.put(std::string_view(simulation_state));
    write_file_atomically(ckpt_path, w.bytes());
    checkpoint_step = step;
  };
  std::string resume_state;
  if (args.resume) {
    if (!fs::exists(ckpt_path)) {
      throw CheckpointError(fmt::format("--resume: there is no checkpoint {} (a run writes one with --checkpoint-every N "
                                        "or when stopped by Ctrl-C; --out must name the interrupted run's folder)",
                                        ckpt_path));
    }
    const std::string bytes = read_file_bytes(ckpt_path);
    StateReader in(bytes, ckpt_path);
    const auto refuse = [&](const std::string& why) {
      throw CheckpointError(fmt::format("{}: {}; run without --resume to start afresh", ckpt_path, why));
    };
    in.section("seakeep.checkpoint");
    if (in.get_string() != "seakeep checkpoint") refuse("not a seakeep checkpoint");
    const std::int64_t format = in.get_int();
    if (format != checkpoint_format) refuse(fmt::format("checkpoint format {}, this seakeep reads format {}", format, checkpoint_format));
    if (in.get_int() != byte_order_mark) refuse("written on a machine of another byte order");
    const std::string version = in.get_string();
    if (version != seakeep_version()) {
      refuse(fmt::format("written by seakeep {}, this is seakeep {} (a checkpoint is resumed by the version that wrote it)",
                         version, seakeep_version()));
    }
    const std::int64_t fp = in.get_int();
    const std::string label = in.get_string();
    if (fp != case_fingerprint) {
      refuse(fmt::format("written for the case '{}', this run is '{}' (the case file, the --set values or --single-storage differ)", label,
                         case_label));
    }
    in.section("cli.run_case");
    checkpoint_step = static_cast<int>(in.get_int());
    (void)in.get_double();
    const std::int64_t offset = in.get_int();
    sample_index = static_cast<int>(in.get_int());
    nearest_panel = static_cast<int>(in.get_int());
    probe_rate.restore(in);
    for (std::vector<double>& column : data) column = in.get_doubles();
    const std::int64_t entries = in.get_int();
    for (std::int64_t e = 0; e < entries; ++e) {
      CollectionEntry entry{};
      entry.t = in.get_double();
      entry.part = static_cast<int>(in.get_int());
      entry.file = in.get_string();
      collection.push_back(entry);
    }
    resume_state = in.get_string();
    std::error_code ec;
    const auto size = fs::file_size(series_path, ec);
    if (ec || size < static_cast<std::uintmax_t>(offset)) {
      refuse(fmt::format("{} has {} bytes, the checkpoint's step {} needs the first {}: the output folder is not the one "
                         "the checkpoint was written in",
                         series_path.string(), ec ? 0 : size, checkpoint_step, offset));
    }
    // The rows written after the checkpoint are written again by the resumed run.
    fs::resize_file(series_path, static_cast<std::uintmax_t>(offset));
    series.open(series_path, std::ios::app);
    if (!series) throw Error(fmt::format("cannot write {}", series_path.string()));
  } else {
    // A checkpoint left by an earlier run in OUT belongs to that run, not to this one.
    fs::remove(ckpt_path);
    fs::remove(ckpt_path + ".tmp");
    series.open(series_path);
    if (!series) throw Error(fmt::format("cannot write {}", series_path.string()));
    for (int i = 0; i < n_columns; ++i) series << (i ? "," : "") << columns[i];
    series << "\n";
  }
  // The hull file draws the force model's own mesh (forces::PanelPotential::mesh): at levels 1–2 the
  // mean wetted mesh φ is solved on, moved rigidly to the body's pose; at levels 3–4 the last
  // accepted step's wetted mesh, already at the pose (ship frame; level 4: the original panels below
  // η_I, not their map to z = 0). Its per-panel values are then the model's, panel for panel.
  auto write_vtk_step = [&](const motion::TimeSample& s) {
    const double shift = setup.speed * s.t;
    const forces::PanelPotential* pp = s.panel_potential;
    if (pp == nullptr || pp->mesh == nullptr) {
      throw Error(fmt::format("--vtk-every: at t = {:.6g} s the level-{} force model gives no wetted mesh for the VTK output",
                              s.t, c.level));
    }
    const geometry::PanelMesh& vtk_hull = *pp->mesh;
    // Levels 1–2 move the mean mesh rigidly to the pose; levels 3–4 mesh it there already.
    const Vec6 pose = c.level >= 3 ? Vec6::Zero() : s.displacement;
    const Index n = vtk_hull.panel_count();
    const Index collocation = pp->collocation == nullptr ? -1 : pp->collocation->rows();
    if (vtk_hull.symmetry != geometry::Symmetry::none || pp->potential.size() != n || pp->dphi_dt.size() != n ||
        pp->sigma.size() != n || collocation != n) {
      throw Error(fmt::format("--vtk-every: at t = {:.6g} s the force model's wetted mesh has {} panels{} but its panel "
                              "values {} potentials, {} dphi/dt, {} source strengths and {} collocation points",
                              s.t, n, vtk_hull.symmetry != geometry::Symmetry::none ? " (a half mesh)" : "",
                              pp->potential.size(), pp->dphi_dt.size(), pp->sigma.size(), collocation));
    }
    Points moved(vtk_hull.vertex_count(), 3);
    for (Index v = 0; v < moved.rows(); ++v) moved.row(v) = point_position(pose, cog, vtk_hull.vertex(v)).transpose();
    Eigen::VectorXd wet(n), p_incident(n), p_hydrostatic(n), p_disturbance = Eigen::VectorXd::Zero(n);
    for (Index i = 0; i < n; ++i) {
      const Vec3 x = point_position(pose, cog, vtk_hull.centroid(i));
      p_hydrostatic[i] = -c.rho * c.g * x.z();
      if (setup.wave) {
        const waves::WaveState w = setup.wave->evaluate(Vec3(x.x() + shift, x.y(), x.z()), s.t);
        wet[i] = w.wet ? 1.0 : 0.0;
        p_incident[i] = w.dynamic_pressure;
      } else {
        wet[i] = x.z() <= 0.0 ? 1.0 : 0.0;
        p_incident[i] = 0.0;
      }
      // Levels 3–4: the mesh is the wetted surface itself (below z = 0, level 4 below η_I): all wet.
      if (c.level >= 3) wet[i] = 1.0;
    }
    std::vector<CellField> fields;
    p_disturbance = -c.rho * pp->dphi_dt;
    fields.emplace_back("pressure", p_disturbance + p_incident + p_hydrostatic);
    fields.emplace_back("phi", pp->potential);
    fields.emplace_back("dphi_dt", pp->dphi_dt);
    fields.emplace_back("sigma", pp->sigma);
    fields.emplace_back("p_disturbance", p_disturbance);
    fields.emplace_back("p_incident", p_incident);
    fields.emplace_back("p_hydrostatic", p_hydrostatic);
    fields.emplace_back("wet", wet);
    const std::string stem = fmt::format("{:06d}.vtp", sample_index);
    write_vtp(vtk_dir / ("hull_" + stem), moved, vtk_hull.panels, fields);

    Points surface = patch_vertices;
    Eigen::VectorXd elevation(patch_panels.rows());
    for (Index v = 0; v < surface.rows(); ++v) {
      surface(v, 2) = setup.wave ? setup.wave->elevation(surface(v, 0) + shift, surface(v, 1), s.t) : 0.0;
    }
    for (Index q = 0; q < patch_panels.rows(); ++q) {
      double sum = 0.0;
      for (int corner = 0; corner < 4; ++corner) sum += surface(patch_panels(q, corner), 2);
      elevation[q] = 0.25 * sum;
    }
    write_vtp(vtk_dir / ("wave_" + stem), surface, patch_panels, {{"elevation", elevation}});
    collection.push_back({s.t, 0, "vtk/hull_" + stem});
    collection.push_back({s.t, 1, "vtk/wave_" + stem});
    write_pvd(pvd_path, collection);
  };

  auto on_sample = [&](const motion::TimeSample& s) {
    if (args.vtk_every > 0 && sample_index % args.vtk_every == 0) write_vtk_step(s);
    ++sample_index;
    Relative r;
    const double shift = setup.speed * s.t;  // the hull frame advances with the ship (x = x* + U t)
    const Vec3 x0 = point_position(Vec6::Zero(), cog, probe);
    const Vec3 x = point_position(s.displacement, cog, probe);
    r.rw1 = x.z() - x0.z();
    r.rvel1 = (point_position(s.displacement + h * s.velocity, cog, probe).z() -
               point_position(s.displacement - h * s.velocity, cog, probe).z()) / (2.0 * h);
    if (setup.wave) {
      r.rw3 = setup.wave->elevation(x.x() + shift, x.y(), s.t);
      r.rvel3 = (setup.wave->elevation(x.x() + shift, x.y(), s.t + h) - setup.wave->elevation(x.x() + shift, x.y(), s.t - h)) / (2.0 * h);
    }
    // Disturbance elevation Z_D = −(1/g) ∂φ/∂t (linear), taken at the centroid of the wetted panel
    // nearest to the probe's waterline point (an approximation: φ is known on the panels, not on the
    // free surface); V_D = ∂φ/∂z at the field point beside that panel (the paper's, Singh & Sen 2007
    // below eq. 26; not the ship-frame rate of Z_D, which differs from it at speed and off z = 0).
    if (s.panel_potential != nullptr && s.panel_potential->collocation != nullptr) {
      const Points& cp = *s.panel_potential->collocation;
      // At levels 1–2 the panels never change and the search runs once; at level 3 the hull is
      // re-panelised every step, so the nearest panel is found again for every sample.
      if (nearest_panel < 0 || c.level >= 3 || nearest_panel >= cp.rows()) {
        nearest_panel = -1;
        double best = 1e300;
        for (Index i = 0; i < cp.rows(); ++i) {
          const double d = (cp.row(i).transpose() - Vec3(probe.x(), probe.y(), 0.0)).norm();
          if (d < best) {
            best = d;
            nearest_panel = static_cast<int>(i);
          }
        }
      }
      double dphi_dt = s.panel_potential->dphi_dt[nearest_panel];
      if (c.level >= 3 && s.panel_potential->field_potential.size() == 3) {
        // Levels 3–4: φ at the fixed field point, differenced over the samples (probe_rate.hpp): the
        // rate at a point fixed in the ship frame; the earth-frame ∂φ/∂t of eq. (26) less U ∂φ/∂x, as
        // the panels' ∂φ/∂t of levels 1–2 (forces::PanelPotential::dphi_dt).
        const Eigen::VectorXd& f = s.panel_potential->field_potential;
        const double dphi_dx = (f[1] - f[2]) / (2.0 * probe_dx);
        dphi_dt = probe_rate.update(f[0], s.t, dphi_dt + setup.speed * dphi_dx) - setup.speed * dphi_dx;
      }
      r.rw2 = -dphi_dt / c.g;
      if (s.panel_potential->field_vertical_velocity.size() > 0) r.rvel2 = s.panel_potential->field_vertical_velocity[0];
    }
    const double slam = post::slam_pressure(r.velocity(), c.slam_coefficient, c.rho);
    const double row[n_columns] = {s.t, s.displacement[0], s.displacement[1], s.displacement[2], s.displacement[3],
                                   s.displacement[4], s.displacement[5], r.motion(), r.rw1, r.rw2, r.rw3,
                                   r.velocity(), r.rvel1, r.rvel2, r.rvel3, slam};
    for (int i = 0; i < n_columns; ++i) {
      fmt::print(series, "{}{:.10g}", i ? "," : "", row[i]);
      data[static_cast<std::size_t>(i)].push_back(row[i]);
    }
    series << "\n";
    series.flush();
  };
  if (!args.quiet) {
    fmt::print(log, "{}: level {}, {} wetted panels, dt {} s, {} steps, mass {:.6g} t\n", c.title.empty() ? c.source : c.title,
               c.level, info.wetted_panels, c.dt, info.steps, info.mass_properties.mass / 1000.0);
  }
  const InterruptGuard interrupt_guard(args.catch_interrupt);
  motion::RunControl control;
  control.checkpoint_every = args.checkpoint_every;
  control.on_checkpoint = write_checkpoint;
  SEAKEEP_VERIFY(args.stop_after >= 0 && (args.stop_after == 0 || args.stop_after > checkpoint_step),
                 "--stop-after {}: give a step after the checkpoint's step {} (0: run to the end)", args.stop_after,
                 checkpoint_step);
  control.stop_requested = [&] {
    return interrupt_requested != 0 || (args.stop_after > 0 && sample_index - 1 >= args.stop_after);
  };
  if (args.resume) control.resume = &resume_state;
  const motion::SimulationResult run = motion::simulate(setup, on_sample, control);
  const double wall_time = progress->elapsed();
  if (run.interrupted) {
    const double t_stop = data[0].empty() ? 0.0 : data[0].back();
    const std::string saved = fmt::format("wrote {} and {} up to it; continue with --resume (same case, --set values and --out)",
                                          ckpt_path, series_path.string());
    fmt::print(log, "\nseakeep run: interrupted at t = {:.6g} s (step {} of {}); {}\n", t_stop, sample_index - 1,
               info.steps, saved);
    return interrupt_requested == SIGTERM ? exit_terminated : exit_interrupted;
  }

  // Summary: harmonics of the encounter frequency after the transient (regular waves), statistics
  // otherwise, and Ochi's slam count at the probe.
  const double encounter = omega > 0.0 ? omega - k * setup.speed * std::cos(c.wave.heading_deg * pi / 180.0) : 0.0;
  const double t_start = c.transient >= 0.0 ? c.transient : 0.5 * c.duration;
  // summary.json is written under a temporary name and renamed when complete, so that it exists only
  // whole (`seakeep sweep --resume` takes a case with a summary.json as finished).
  const fs::path summary_path = fs::path(args.out) / "summary.json";
  const fs::path summary_tmp = fs::path(args.out) / "summary.json.tmp";
  std::ofstream summary(summary_tmp);
  fmt::print(summary, "{{\n  \"case\": \"{}\",\n  \"title\": \"{}\",\n  \"level\": {},\n  \"speed\": {:.10g},\n", c.source,
             c.title, c.level, setup.speed);
  fmt::print(summary, "  \"encounter_frequency\": {:.10g},\n  \"analysis_start\": {:.10g},\n  \"mass\": {:.10g},\n",
             encounter, t_start, info.mass_properties.mass);
  fmt::print(summary, "  \"wetted_panels\": {},\n  \"dt\": {:.10g},\n  \"steps\": {},\n", info.wetted_panels, c.dt, info.steps);
  // The mesh keys of the case as run (hull.*): two runs that differ only in them are told apart.
  fmt::print(summary, "  \"panels_length\": {},\n  \"panels_girth\": {},\n  \"fk_subdivision\": {},\n  \"near_pairs\": \"{}\",\n",
             c.panels_length, c.panels_girth, c.fk_subdivision, c.near_pairs);
  fmt::print(summary, "  \"steady_disturbance\": {},\n", c.steady_disturbance ? "true" : "false");
  fmt::print(summary, "  \"seakeep_version\": \"{}\",\n  \"hull\": \"{}\",\n  \"wave\": \"{}\",\n  \"integrator\": \"{}\",\n",
             seakeep_version(), c.hull, c.wave.type, c.integrator);
  fmt::print(summary, "  \"duration\": {:.10g},\n  \"displaced_mass\": {:.10g},\n  \"cog\": [{:.10g}, {:.10g}, {:.10g}],\n",
             c.duration, info.displaced_mass, cog.x(), cog.y(), cog.z());
  fmt::print(summary, "  \"probe\": [{:.10g}, {:.10g}, {:.10g}],\n  \"wall_time_s\": {:.4g},\n", probe.x(), probe.y(),
             probe.z(), wall_time);
  // The field point of rw2 and rvel2: it depends on the mesh (docs/validation.md, "rw2 and rvel2 against
  // the panel count"), so a run says where its disturbance terms were taken.
  fmt::print(summary, "  \"disturbance_point\": [{:.10g}, {:.10g}, {:.10g}],\n", setup.field_points(0, 0),
             setup.field_points(0, 1), setup.field_points(0, 2));
  // The process's peak resident memory so far (getrusage: kilobytes on Linux), the number to set a
  // --memory-limit against.
  struct rusage usage {};
  const double peak_mib = getrusage(RUSAGE_SELF, &usage) == 0 ? static_cast<double>(usage.ru_maxrss) / 1024.0 : 0.0;
  fmt::print(summary, "  \"peak_memory_mib\": {:.1f},\n", peak_mib);
  if (c.level >= 3) {
    // Levels 3–4: where the time went (forces::BodyNonlinearProfile; wall seconds summed over the run).
    const auto& pr = run.level3_profile;
    fmt::print(summary,
               "  \"level_profile\": {{\"meshing_s\": {:.4g}, \"rankine_s\": {:.4g}, \"coefficients_s\": {:.4g}, "
               "\"solve_s\": {:.4g}, \"carry_s\": {:.4g}, \"forces_s\": {:.4g}, \"accepted_steps\": {}, "
               "\"kernel_evaluations\": {}}},\n",
               pr.meshing, pr.rankine, pr.coefficients, pr.solve, pr.carry, pr.forces, pr.accepts, pr.kernel_evaluations);
    // The memory sums' approximations as run ([nonlinear]; null: off, the direct sums).
    const auto seconds_or_null = [](const std::optional<double>& v) {
      return v ? fmt::format("{:.10g}", *v) : std::string("null");
    };
    fmt::print(summary, "  \"memory_length\": {},\n  \"far_history_lag\": {},\n  \"far_history_stride\": {},\n",
               seconds_or_null(c.memory_length), seconds_or_null(c.far_history_lag), c.far_history_stride);
    fmt::print(summary, "  \"reference_lag\": {},\n", seconds_or_null(c.reference_lag));
    fmt::print(summary, "  \"carry_neighbours\": {},\n", c.carry_neighbours);
    fmt::print(summary, "  \"convective_term\": {},\n", c.convective_term ? "true" : "false");
    fmt::print(summary, "  \"quadratic_pressure\": {},\n", c.quadratic_pressure ? "true" : "false");
  }
  std::vector<double> height(data[0].size());
  for (std::size_t i = 0; i < height.size(); ++i) height[i] = probe_height + data[7][i];  // probe above the water when > 0
  if (!run.wetted_meshes.empty()) {
    // Levels 3–4: bounds of the re-panelised meshes over the run (level 4: and of its mapping to z = 0).
    const auto& meshes = run.wetted_meshes;
    Index lo = meshes.front().panels, hi = lo;
    double aspect = 0.0, smallest = 1e300, turn = 0.0, ratio = 1e300, eta_lo = 1e300, eta_hi = -1e300, dropped = 0.0;
    for (const auto& m : meshes) {
      lo = std::min(lo, m.panels);
      hi = std::max(hi, m.panels);
      aspect = std::max(aspect, m.max_aspect_ratio);
      smallest = std::min(smallest, m.min_area);
      turn = std::max(turn, m.mapping_max_turn_deg);
      ratio = std::min(ratio, m.mapping_min_area_ratio);
      eta_lo = std::min(eta_lo, m.elevation_min);
      eta_hi = std::max(eta_hi, m.elevation_max);
      dropped = std::max(dropped, m.dropped_keel_fraction);
    }
    fmt::print(summary,
               "  \"wetted_meshes\": {{\"panels\": [{}, {}], \"max_aspect_ratio\": {:.6g}, \"min_area\": {:.6g}, "
               "\"mapping_max_turn_deg\": {:.6g}, \"mapping_min_area_ratio\": {:.6g}, \"elevation_range\": [{:.6g}, {:.6g}], "
               "\"dropped_keel_fraction\": {:.6g}}},\n",
               lo, hi, aspect, smallest, turn, ratio, eta_lo, eta_hi, dropped);
  }
  fmt::print(summary, "  \"slams\": {},\n  \"responses\": {{\n",
             post::count_slams(data[0], height, data[11], c.g, p.length, t_start));
  for (int col = 1; col < n_columns; ++col) {
    fmt::print(summary, "    \"{}\": ", columns[col]);
    if (encounter > 0.0 && c.wave.type == "regular") {
      const post::HarmonicFit f = post::harmonic_fit(data[0], data[static_cast<std::size_t>(col)], encounter, t_start);
      fmt::print(summary, "{{\"mean\": {:.8g}, \"amplitude\": [{:.8g}, {:.8g}, {:.8g}], \"phase_deg\": [{:.6g}, {:.6g}, {:.6g}]}}",
                 f.mean, f.harmonics[0].amplitude, f.harmonics[1].amplitude, f.harmonics[2].amplitude,
                 f.harmonics[0].phase_deg, f.harmonics[1].phase_deg, f.harmonics[2].phase_deg);
    } else {
      const post::Statistics st = post::statistics(data[0], data[static_cast<std::size_t>(col)], t_start);
      fmt::print(summary, "{{\"mean\": {:.8g}, \"std\": {:.8g}, \"max\": {:.8g}, \"min\": {:.8g}}}", st.mean, st.std, st.max, st.min);
    }
    summary << (col + 1 < n_columns ? ",\n" : "\n");
  }
  summary << "  }\n}\n";
  summary.close();
  if (!summary) throw Error(fmt::format("cannot write {}", summary_tmp.string()));
  fs::rename(summary_tmp, summary_path);
  fs::remove(ckpt_path);  // the run is complete: nothing to restart (a long run's checkpoint is large)
  std::string written = series_path.string() + ", " + (fs::path(args.out) / "summary.json").string();
  if (args.vtk_every > 0) written += fmt::format(" and {} ({} VTK steps)", pvd_path.string(), collection.size() / 2);
  progress->finish(log, written);
  return 0;
}

}  // namespace seakeep::cli
