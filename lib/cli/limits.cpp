// SPDX-License-Identifier: Apache-2.0
// The memory budget of `seakeep run` (issue 8, "limits are explicit"): --memory-limit, else 90 % of
// the memory the kernel says is available now; at levels 3–4 the history of past wetted surfaces,
// estimated before the run (levels 1–2: bem::ConvolutionHistory checks its own, in check_setup).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <seakeep/bem/body_nonlinear_solver.hpp>
#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/geometry/panel_mesh.hpp>
#include <seakeep/motion/simulation.hpp>

#include "run_case.hpp"

namespace seakeep::cli {

namespace {

/// MemAvailable of /proc/meminfo [bytes]; 0 when it cannot be read.
std::size_t available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    double kib = 0.0;
    if (fields >> kib && kib > 0.0) return static_cast<std::size_t>(kib * 1024.0);
  }
  return 0;
}

constexpr double mib = 1048576.0;

/// glibc malloc's cost of one small allocation beyond its bytes (its chunk header, rounded to 16).
constexpr std::size_t allocation_overhead = 16;

}  // namespace

Level3Memory level3_memory(long panels, long waterline_segments, int steps, bool reference, long reference_rows) {
  Level3Memory m;
  m.panels = std::max(0L, panels);
  m.waterline_segments = std::max(0L, waterline_segments);
  m.surfaces = std::max(0, steps) + 1;
  m.reference = reference;
  m.reference_rows = reference_rows < 0 ? m.panels : std::min(reference_rows, m.panels);
  const auto n = static_cast<std::size_t>(m.panels);
  const auto points = n + static_cast<std::size_t>(m.waterline_segments);
  // bem::PastSurface (body_nonlinear_solver.cpp, step()): points (K × 3) and strength (K) over the
  // K = panels + waterline segments sources; density, corners (4 × Vec3), near_distance2 and radius
  // per panel; six heap blocks.
  const std::size_t surface = (4 * points + (1 + 12 + 1 + 1) * n) * sizeof(double) + sizeof(bem::PastSurface) +
                              6 * allocation_overhead;
  // Per step beside it: the sample simulate() keeps, the model's mesh record and memory force, and the
  // driver's time-series columns (run_case.cpp, 16 doubles).
  const std::size_t others = sizeof(motion::TimeSample) + sizeof(forces::WettedMeshRecord) + sizeof(Vec6) + 16 * sizeof(double);
  // The reference far history (bem::BodyNonlinearSolver::reference_coefficients): the lumped strengths
  // a step, and one lag's coefficients, 4 R × K (R of the mean mesh's panels, K its source points).
  const auto rows = static_cast<std::size_t>(m.reference_rows);
  const std::size_t reference_bytes = reference ? (points + 4 * rows * points) * sizeof(double) + allocation_overhead : 0;
  m.per_step = surface + others + reference_bytes;
  m.history = static_cast<std::size_t>(m.surfaces) * m.per_step;
  m.matrices = 2 * 4 * n * n * sizeof(double);
  return m;
}

long level3_reference_rows(const geometry::PanelMesh& mean, int steps) {
  const forces::BodyNonlinearModelOptions defaults;  // what motion::simulate() gives the model
  const Index n = mean.panel_count();
  if (!defaults.mirror_symmetry || !forces::uses_kernel_table(defaults.kernel, n, steps)) return static_cast<long>(n);
  const std::vector<Index> image = bem::surface_mirror_map(mean.centroids, &mean.normals);
  if (image.empty()) return static_cast<long>(n);
  long rows = 0;  // bem::BodyNonlinearSolver::set_reference_surface: the points i with image i' ≥ i
  for (Index i = 0; i < n; ++i) rows += image[static_cast<std::size_t>(i)] >= i ? 1 : 0;
  return rows;
}

void check_level3_memory(const Level3Memory& memory, const MemoryBudget& budget, double dt, const std::string& source) {
  if (memory.total() <= budget.bytes) return;
  // What would fit: the steps at this mesh, and the panels at this run length (the largest N with
  // level3_memory(N, the same waterline share, steps) within the budget; bisection, monotone in N).
  const std::size_t room = budget.bytes > memory.matrices ? budget.bytes - memory.matrices : 0;
  const long steps_fit = std::max(0L, static_cast<long>(room / std::max<std::size_t>(memory.per_step, 1)) - 1);
  const double share = memory.panels > 0 ? static_cast<double>(memory.waterline_segments) / static_cast<double>(memory.panels) : 0.0;
  long lo = 0, hi = std::max(1L, memory.panels);
  const double row_share =
      memory.panels > 0 ? static_cast<double>(memory.reference_rows) / static_cast<double>(memory.panels) : 1.0;
  auto fits = [&](long n) {
    return level3_memory(n, std::lround(share * static_cast<double>(n)), memory.surfaces - 1, memory.reference,
                         std::lround(row_share * static_cast<double>(n)))
               .total() <= budget.bytes;
  };
  while (lo < hi) {
    const long mid = lo + (hi - lo + 1) / 2;
    if (fits(mid)) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  const std::string fit =
      steps_fit > 0
          ? fmt::format("at {} panels at most {} steps ({:.6g} s at dt = {} s) fit; for {} steps at most {} panels a step",
                        memory.panels, steps_fit, static_cast<double>(steps_fit) * dt, dt, memory.surfaces - 1, lo)
          : fmt::format("not even one step at {} panels fits; for {} steps at most {} panels a step", memory.panels,
                        memory.surfaces - 1, lo);
  throw ResourceError(fmt::format(
      "{}: level 3-4: the history of past wetted surfaces would take {:.1f} MiB ({} surfaces of {} panels{}, {} bytes "
      "each{}) and the Rankine systems {:.1f} MiB, {:.1f} MiB in all, over the budget of {:.1f} MiB ({}); {}: shorten "
      "the run (time.duration), use fewer panels (hull.panels_length, hull.panels_girth), or raise the budget",
      source, static_cast<double>(memory.history) / mib, memory.surfaces, memory.panels,
      memory.waterline_segments > 0 ? fmt::format(" and {} waterline segments", memory.waterline_segments) : std::string(),
      memory.per_step,
      memory.reference ? " with one lag of the reference far history's coefficients (nonlinear.reference_lag)" : "",
      static_cast<double>(memory.matrices) / mib, static_cast<double>(memory.total()) / mib,
      static_cast<double>(budget.bytes) / mib, budget.source, fit));
}

MemoryBudget memory_budget(const std::string& memory_limit) {
  if (memory_limit.empty()) {
    const std::size_t available = available_memory();
    if (available == 0) return {std::size_t{4} << 30, "the default of 4 GiB (/proc/meminfo unreadable); --memory-limit sets it"};
    const auto bytes = static_cast<std::size_t>(0.9 * static_cast<double>(available));
    return {bytes, fmt::format("90 % of the {:.1f} MiB MemAvailable in /proc/meminfo; --memory-limit sets it",
                               static_cast<double>(available) / mib)};
  }
  // A number with an optional binary unit: K, M, G, T (or KiB, MiB, GiB, TiB; also KB, MB, ...: 1024-based).
  std::size_t end = 0;
  double value = 0.0;
  try {
    value = std::stod(memory_limit, &end);
  } catch (const std::exception&) {
    end = 0;
  }
  std::string unit = memory_limit.substr(end);
  for (auto& ch : unit) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  double scale = 0.0;
  if (unit.empty() || unit == "B") scale = 1.0;
  for (const auto& [prefix, factor] : {std::pair<const char*, double>{"K", 1024.0}, {"M", mib}, {"G", 1024.0 * mib}, {"T", 1048576.0 * mib}}) {
    const std::string p(prefix);
    if (unit == p || unit == p + "B" || unit == p + "IB") scale = factor;
  }
  const double bytes = value * scale;
  if (end == 0 || scale == 0.0 || !std::isfinite(bytes) || bytes < 1.0 || bytes > 1.8e19) {
    throw ParameterError(fmt::format("--memory-limit '{}': give a positive size in bytes or with a unit K, M, G or T "
                                     "(1024-based), e.g. 8G or 512M",
                                     memory_limit));
  }
  return {static_cast<std::size_t>(bytes), fmt::format("--memory-limit {}", memory_limit)};
}

}  // namespace seakeep::cli
