// SPDX-License-Identifier: Apache-2.0
#include <seakeep/io/case_file.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include <seakeep/core/error.hpp>

namespace seakeep::io {

const std::vector<CaseKey>& case_keys() {
  // table, key, type, unit, default (TOML literal), default in words, valid, description
  static const std::vector<CaseKey> keys{
      {"", "title", "string", "", "\"\"", "", "any", "free text echoed in the log and in summary.json"},
      {"", "level", "integer", "", "1", "", "1, 2, 3, 4",
       "force level of Singh & Sen (2007) §2: 1 linear, 2 Froude–Krylov and hydrostatics on the exact wetted hull, 3 body nonlinear (φ on the hull re-panelised below z = 0 every step), 4 body exact (φ on the hull meshed below the incident wave and mapped to z = 0; stops with a diagnosis where the mapping breaks down)"},
      {"", "hull", "table", "", "", "", "", "[hull]: the hull and its panels"},
      {"", "loading", "table", "", "", "", "", "[loading]: mass properties (optional)"},
      {"", "speed", "table", "", "", "", "", "[speed]: forward speed (optional)"},
      {"", "wave", "table", "", "", "", "", "[wave]: the incident wave"},
      {"", "time", "table", "", "", "", "", "[time]: time stepping (required)"},
      {"", "dofs", "table", "", "", "", "", "[dofs]: free degrees of freedom"},
      {"", "output", "table", "", "", "", "", "[output]: the relative-motion probe and the analysis window"},
      {"", "environment", "table", "", "", "", "", "[environment]: water density and gravity"},
      {"", "nonlinear", "table", "", "", "", "", "[nonlinear]: options of levels 3 and 4 (optional; levels 1–2 ignore it)"},

      {"hull", "name", "string", "", "\"wigley\"", "",
       "wigley, wigley-parabolic, s175, hemisphere:radius=R, cylinder:radius=R,draft=T (checked by the run; a mesh "
       "file or an offsets table is refused by `run`, naming the valid hulls)",
       "the hull surface (the same names as the HULL argument of the other commands)"},
      {"hull", "panels_length", "integer", "", "40", "", "≥ 2", "panels along the length of the mean wetted hull (per side)"},
      {"hull", "panels_girth", "integer", "", "10", "", "≥ 1",
       "panels along the girth of the mean wetted hull (per side); the level-2 to-deck mesh uses twice this"},
      {"hull", "fk_subdivision", "integer", "", "4", "", "1 to 16",
       "each panel is split n × n for the Froude–Krylov and hydrostatic quadrature"},
      {"hull", "near_pairs", "string", "", "\"centroid\"", "", "centroid, adaptive",
       "quadrature of the memory coefficients of near panel pairs, at every level: centroid (one point) or adaptive (the source panel split until its cells are small against their distance from the field point's image; bem::HistoryOptions::near_adaptive; 1.9× the kernel evaluations on the S175's 160 panels; docs/validation.md, the S175 at zero speed). Recommended at levels 3–4: on the Wigley at 32 × 8 panels a level-3 run with centroid diverged at t = 101 s where adaptive converged (docs/validation.md, fig06 at level 3: the steady state)"},

      {"loading", "mass", "number", "kg", "", "ρ∇ of the mean wetted mesh (floating at rest)", "> 0", "body mass"},
      {"loading", "cog", "array of 3 numbers", "m", "", "(LCB, 0, 0) on the waterline; s175: its data file's LCG, VCG",
       "finite", "centre of gravity in the hull frame (x from midship forward, z up from the waterline)"},
      {"loading", "radii_of_gyration", "array of 3 numbers", "m", "",
       "(0.35 B, 0.25 L, 0.25 L); s175: r44, r55, r66 of its data file", "finite", "k_xx, k_yy, k_zz about G"},

      {"speed", "froude", "number", "", "", "zero speed", "finite",
       "Froude number Fn = U/√(gL), L the hull length; give this or m_per_s, not both (forward speed: see the note below)"},
      {"speed", "m_per_s", "number", "m/s", "", "zero speed", "finite",
       "forward speed U; give this or froude, not both (forward speed: see the note below)"},
      {"speed", "steady_disturbance", "boolean", "", "true", "", "true, false",
       "at speed: the steady disturbance of the uniform stream (the body condition U n_x, its sinkage and trim) at every level; false leaves it out, as the paper's levels 1–2 appear to (docs/validation.md, fig10), and keeps the m-terms"},

      {"wave", "type", "string", "", "\"regular\"", "", "regular, fenton, ittc, jonswap, none",
       "none: calm water (free decay); fenton: the steady nonlinear wave of height 2A (Rienecker & Fenton, 20 terms, deep water), given as a regular wave"},
      {"wave", "length_ratio", "number", "", "", "regular: one of length_ratio, length, period is required", "> 0",
       "regular: wave length over hull length λ/L"},
      {"wave", "length", "number", "m", "", "see length_ratio", "> 0", "regular: wave length λ"},
      {"wave", "period", "number", "s", "", "see length_ratio", "> 0", "regular: wave period (deep-water dispersion)"},
      {"wave", "steepness", "number", "", "", "regular: one of steepness, amplitude is required",
       "gives an amplitude ≥ 0 (checked by the run)", "regular: wave steepness kA"},
      {"wave", "amplitude", "number", "m", "", "see steepness", "≥ 0 (checked by the run)", "regular: wave amplitude A"},
      {"wave", "significant_height", "number", "m", "", "required for ittc and jonswap", "> 0", "irregular: H_s"},
      {"wave", "mean_period", "number", "s", "", "required for ittc", "> 0", "ITTC: mean period T1 = 2π m0/m1"},
      {"wave", "peak_period", "number", "s", "", "required for jonswap", "> 0", "JONSWAP: peak period T_p"},
      {"wave", "gamma", "number", "", "3.3", "", "> 0 (parser); 1 to 10 (JONSWAP spectrum)",
       "JONSWAP peak enhancement factor γ"},
      {"wave", "components", "integer", "", "200", "", "1 to 100000 (checked by the sea)",
       "irregular: number of components (equal-energy bins)"},
      {"wave", "seed", "integer", "", "1", "", "≥ 0", "irregular: seed of the random phases (same seed, same sea)"},
      {"wave", "heading_deg", "number", "deg", "180.0", "", "finite",
       "direction the waves travel, from +x; 180 = head seas"},

      {"time", "dt", "number", "s", "", "required", "> 0 and within the integrator's stability bound (checked by the run)",
       "time step Δt"},
      {"time", "duration", "number", "s", "", "required", "≥ dt", "simulated time"},
      {"time", "integrator", "string", "", "\"rk4\"", "", "rk4, euler, semi_implicit_euler",
       "time integrator; euler is the paper's forward Euler"},
      {"time", "ramp", "number", "s", "0.0", "", "finite; ≤ 0: no ramp", "the incident wave is switched on smoothly over this time"},

      {"dofs", "free", "array of strings", "", "[\"heave\", \"pitch\"]", "",
       "names from surge, sway, heave, roll, pitch, yaw", "free degrees of freedom; the others are held at 0"},

      {"output", "probe", "array of 3 numbers", "m", "", "(L/2, 0, −T): the forward perpendicular at the keel", "finite",
       "hull-frame point for relative motion, relative velocity and slamming"},
      {"output", "slam_coefficient", "number", "", "1.0", "", "> 0", "k_s of the slam pressure p_s = ½ k_s ρ V_R²"},
      {"output", "transient", "number", "s", "-1.0", "", "finite; < 0: half of time.duration",
       "summary.json analyses t ≥ this time (after the transient)"},

      {"environment", "rho", "number", "kg/m³", "1025.0", "", "> 0", "water density ρ"},
      {"environment", "g", "number", "m/s²", "9.81", "", "> 0", "gravitational acceleration g"},

      {"nonlinear", "memory_length", "number", "s", "", "the whole history", "≥ time.dt",
       "memory length T_mem: past wetted surfaces older than this are left out of the memory sums (an approximation; its measured errors are in benchmarks/README.md: within 0.05 % at Fn 0 for T_mem 20 s, over 0.5 % at Fn 0.2 for any saving)"},
      {"nonlinear", "far_history_lag", "number", "s", "", "off (the direct sums)", "≥ 3 time.dt",
       "far-history coarsening: past wetted surfaces at lags beyond this enter the memory sums in blocks of far_history_stride steps, each by its middle step (an approximation; measured errors and speed-ups in benchmarks/README.md, \"Far-history coarsening\")"},
      {"nonlinear", "far_history_stride", "integer", "", "3", "", "odd, 1 … 99",
       "steps per block of the far-history coarsening (used only with far_history_lag)"},
      {"nonlinear", "reference_lag", "number", "s", "", "off (every past surface where it was)", "≥ time.dt",
       "far history on the mean wetted surface: past wetted surfaces at lags beyond this enter the memory sums with their sources moved to the mean wetted surface and coefficients that depend on the lag alone (an approximation; measured errors and speed-ups in benchmarks/README.md, \"Far history on the reference surface\")"},
      {"nonlinear", "carry_neighbours", "integer", "", "6", "", "3 … 32",
       "least number of neighbours of the local linear fit that carries φ to the next step's body-fixed points for ∂φ/∂t (METHOD.md §5); the fit adds the next-nearest where these lie along one line, e.g. one station (docs/validation.md, \"the carry's spread rule\")"},
      {"nonlinear", "dry_points", "string", "", "\"zero\"", "", "zero, continued",
       "φ at a body point dry at an earlier step in ∂φ/∂t: zero (the paper's φ = 0, METHOD.md §5) or continued (that step's φ carried there; docs/validation.md, fig06 at levels 3–4)"},
      {"nonlinear", "convective_term", "boolean", "", "true", "", "true, false",
       "the convective term −V·∇φ of eq. (20) in ∂φ/∂t at a panel moving with the hull (METHOD.md §5); false leaves it out, as seakeep did before 2026-12-22 (docs/validation.md, \"The convective term\")"},
      {"nonlinear", "quadratic_pressure", "boolean", "", "false", "", "true, false",
       "the disturbance's share of the quadratic Bernoulli term of eq. (15), ∇φ_I·∇φ + ½ ∇φ·∇φ, at levels 3–4 (METHOD.md §5: the paper keeps it); false: the linearised pressure (docs/validation.md, \"The convective term\")"},
  };
  return keys;
}

std::string dotted_name(const CaseKey& key) {
  return key.table.empty() ? std::string(key.key) : std::string(key.table) + "." + std::string(key.key);
}

namespace {

/// Keys allowed in each table ("" is the top level), from case_keys(); a key naming a table is
/// listed with its table.
const std::map<std::string, std::set<std::string>>& schema() {
  static const std::map<std::string, std::set<std::string>> keys = [] {
    std::map<std::string, std::set<std::string>> m;
    for (const CaseKey& k : case_keys()) m[std::string(k.table)].insert(std::string(k.key));
    return m;
  }();
  return keys;
}

std::string join(const std::set<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

class Reader {
 public:
  Reader(toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& what) const {
    const long line = node != nullptr ? static_cast<long>(node->source().begin.line) : 0;
    throw InputError(source_, line, what);
  }

  void check_keys() const {
    for (auto&& [key, node] : root_) {
      const std::string k(key.str());
      if (schema().at("").count(k) == 0) {
        throw InputError(source_, static_cast<long>(key.source().begin.line),
                         fmt::format("unknown key '{}'; valid top-level keys: {}", k, join(schema().at(""))));
      }
      if (schema().count(k) != 0) {
        const toml::table* t = node.as_table();
        if (t == nullptr) fail(&node, fmt::format("'{}' must be a table ([{}]) with keys {}", k, k, join(schema().at(k))));
        for (auto&& [sub, value] : *t) {
          const std::string s(sub.str());
          if (schema().at(k).count(s) == 0) {
            throw InputError(source_, static_cast<long>(sub.source().begin.line),
                             fmt::format("unknown key '{}.{}'; valid keys in [{}]: {}", k, s, k, join(schema().at(k))));
          }
          (void)value;
        }
      }
    }
  }

  [[nodiscard]] const toml::node* find(const std::string& table, const std::string& key) const {
    if (table.empty()) return root_.get(key);
    const toml::table* t = root_[table].as_table();
    return t != nullptr ? t->get(key) : nullptr;
  }

  static std::string name(const std::string& table, const std::string& key) {
    return table.empty() ? key : table + "." + key;
  }

  std::optional<double> number(const std::string& table, const std::string& key, bool positive = false) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    const std::optional<double> v = n->value<double>();
    if (!v || !(n->is_integer() || n->is_floating_point())) {
      fail(n, fmt::format("{} must be a number, got {}", name(table, key), type_name(*n)));
    }
    if (!std::isfinite(*v)) fail(n, fmt::format("{} must be finite, got {}", name(table, key), *v));
    if (positive && !(*v > 0.0)) fail(n, fmt::format("{} must be positive, got {}", name(table, key), *v));
    return v;
  }

  std::optional<long long> integer(const std::string& table, const std::string& key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_integer()) fail(n, fmt::format("{} must be an integer, got {}", name(table, key), type_name(*n)));
    return n->value<long long>();
  }

  /// An integer key that must lie in [lo, hi] (and be odd when `odd`); the error names the key, the
  /// value, the valid range and `why`.
  std::optional<long long> integer_in(const std::string& table, const std::string& key, long long lo, long long hi,
                                      const std::string& why, bool odd = false) const {
    const std::optional<long long> v = integer(table, key);
    if (v && (*v < lo || *v > hi || (odd && *v % 2 == 0))) {
      fail(find(table, key), fmt::format("{} = {} is not valid; valid: {}{} … {}{}", name(table, key), *v,
                                         odd ? "an odd number, " : "", lo, hi, why));
    }
    return v;
  }

  std::optional<std::string> string(const std::string& table, const std::string& key,
                                    const std::set<std::string>& valid = {}) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_string()) fail(n, fmt::format("{} must be a string, got {}", name(table, key), type_name(*n)));
    std::string v = *n->value<std::string>();
    if (!valid.empty() && valid.count(v) == 0) {
      fail(n, fmt::format("{} = '{}' is not valid; valid values: {}", name(table, key), v, join(valid)));
    }
    return v;
  }

  std::optional<bool> boolean(const std::string& table, const std::string& key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_boolean()) fail(n, fmt::format("{} must be true or false, got {}", name(table, key), type_name(*n)));
    return n->value<bool>();
  }

  std::optional<Vec3> vec3(const std::string& table, const std::string& key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != 3) fail(n, fmt::format("{} must be an array of three numbers [x, y, z]", name(table, key)));
    Vec3 v;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto x = (*a)[i].value<double>();
      if (!x || !std::isfinite(*x)) fail(n, fmt::format("{} must be an array of three finite numbers", name(table, key)));
      v[static_cast<Index>(i)] = *x;
    }
    return v;
  }

  [[nodiscard]] const toml::node* node(const std::string& table, const std::string& key) const { return find(table, key); }

  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date/time";
    }
  }

 private:
  toml::table& root_;
  std::string source_;
};

void apply_override(toml::table& root, const std::string& text, const std::string& source) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(source, 0, fmt::format("--set '{}': expected key=value, e.g. level=2 or wave.length_ratio=1.5", text));
  }
  const std::string key = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  // The value is TOML; a bare word is taken as a string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};
  }
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (parts.size() > 2 || (parts.size() == 2 && schema().count(parts[0]) == 0)) {
    throw InputError(source, 0, fmt::format("--set '{}': unknown key '{}'; keys are top-level ({}) or table.key", text, key, join(schema().at(""))));
  }
  toml::table* target = &root;
  if (parts.size() == 2) {
    if (!root.contains(parts[0])) root.insert(parts[0], toml::table{});
    target = root[parts[0]].as_table();
    if (target == nullptr) throw InputError(source, 0, fmt::format("--set '{}': '{}' is not a table", text, parts[0]));
  }
  target->insert_or_assign(parts.back(), *parsed.get("v"));
}

Case interpret(toml::table& root, const std::string& source, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(root, o, source);
  Reader r(root, source);
  r.check_keys();
  Case c;
  c.source = source;
  if (auto v = r.string("", "title")) c.title = *v;
  if (auto v = r.integer_in("", "level", 1, 4, " (1 linear, 2 Froude–Krylov, 3 body nonlinear, 4 body exact)")) {
    c.level = static_cast<int>(*v);
  }
  if (auto v = r.string("hull", "name")) c.hull = *v;
  if (auto v = r.integer("hull", "panels_length")) c.panels_length = static_cast<int>(*v);
  if (auto v = r.integer("hull", "panels_girth")) c.panels_girth = static_cast<int>(*v);
  if (auto v = r.integer("hull", "fk_subdivision")) c.fk_subdivision = static_cast<int>(*v);
  if (auto v = r.string("hull", "near_pairs", {"centroid", "adaptive"})) c.near_pairs = *v;
  if (c.panels_length < 2 || c.panels_girth < 1 || c.fk_subdivision < 1 || c.fk_subdivision > 16) {
    r.fail(r.node("hull", "name"), "hull: panels_length ≥ 2, panels_girth ≥ 1 and 1 ≤ fk_subdivision ≤ 16 are valid");
  }
  c.mass = r.number("loading", "mass", true);
  c.cog = r.vec3("loading", "cog");
  c.radii_of_gyration = r.vec3("loading", "radii_of_gyration");
  c.froude = r.number("speed", "froude");
  c.speed = r.number("speed", "m_per_s");
  if (auto v = r.boolean("speed", "steady_disturbance")) c.steady_disturbance = *v;
  if (c.froude && c.speed) r.fail(r.node("speed", "m_per_s"), "give speed.froude or speed.m_per_s, not both");
  WaveSpec& w = c.wave;
  if (auto v = r.string("wave", "type", {"regular", "fenton", "ittc", "jonswap", "none"})) w.type = *v;
  w.length_ratio = r.number("wave", "length_ratio", true);
  w.length = r.number("wave", "length", true);
  w.period = r.number("wave", "period", true);
  w.steepness = r.number("wave", "steepness");
  w.amplitude = r.number("wave", "amplitude");
  if (auto v = r.number("wave", "significant_height", true)) w.significant_height = *v;
  if (auto v = r.number("wave", "mean_period", true)) w.mean_period = *v;
  if (auto v = r.number("wave", "peak_period", true)) w.peak_period = *v;
  if (auto v = r.number("wave", "gamma", true)) w.gamma = *v;
  if (auto v = r.integer("wave", "components")) w.components = static_cast<int>(*v);
  if (auto v = r.integer("wave", "seed")) w.seed = static_cast<unsigned long long>(*v);
  if (auto v = r.number("wave", "heading_deg")) w.heading_deg = *v;
  if (w.type == "regular" || w.type == "fenton") {
    const int given = (w.length_ratio ? 1 : 0) + (w.length ? 1 : 0) + (w.period ? 1 : 0);
    if (given != 1) r.fail(root.get("wave"), "a regular wave needs exactly one of wave.length_ratio (λ/L), wave.length [m], wave.period [s]");
    if ((w.steepness ? 1 : 0) + (w.amplitude ? 1 : 0) != 1) r.fail(root.get("wave"), "a regular wave needs exactly one of wave.steepness (kA) or wave.amplitude [m]");
  }
  if (w.type == "ittc" && (w.significant_height <= 0 || w.mean_period <= 0)) r.fail(root.get("wave"), "an ITTC sea needs wave.significant_height and wave.mean_period");
  if (w.type == "jonswap" && (w.significant_height <= 0 || w.peak_period <= 0)) r.fail(root.get("wave"), "a JONSWAP sea needs wave.significant_height and wave.peak_period");
  const auto dt = r.number("time", "dt", true);
  const auto duration = r.number("time", "duration", true);
  if (!dt || !duration) r.fail(root.get("time"), "[time] needs dt [s] and duration [s]");
  c.dt = *dt;
  c.duration = *duration;
  if (c.duration < c.dt) r.fail(r.node("time", "duration"), fmt::format("time.duration {} s is shorter than one step of {} s", c.duration, c.dt));
  if (auto v = r.string("time", "integrator", {"rk4", "euler", "semi_implicit_euler"})) c.integrator = *v;
  if (auto v = r.number("time", "ramp")) c.ramp = *v;
  if (const toml::node* n = r.node("dofs", "free")) {
    const toml::array* a = n->as_array();
    if (a == nullptr) r.fail(n, "dofs.free must be an array of names, e.g. [\"heave\", \"pitch\"]");
    static const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    c.free.fill(false);
    for (const auto& item : *a) {
      const auto s = item.value<std::string>();
      int found = -1;
      for (int k = 0; k < 6; ++k) {
        if (s && *s == names[k]) found = k;
      }
      if (found < 0) r.fail(n, fmt::format("dofs.free: '{}' is not a degree of freedom; valid: surge, sway, heave, roll, pitch, yaw", s.value_or("?")));
      c.free[static_cast<std::size_t>(found)] = true;
    }
  }
  c.probe = r.vec3("output", "probe");
  if (auto v = r.number("output", "slam_coefficient", true)) c.slam_coefficient = *v;
  if (auto v = r.number("output", "transient")) c.transient = *v;
  if (auto v = r.number("environment", "rho", true)) c.rho = *v;
  if (auto v = r.number("environment", "g", true)) c.g = *v;
  c.memory_length = r.number("nonlinear", "memory_length");
  if (c.memory_length && !(*c.memory_length >= c.dt)) {
    r.fail(r.node("nonlinear", "memory_length"),
           fmt::format("nonlinear.memory_length = {} s is shorter than one step (time.dt = {} s); give at least dt, or leave it "
                       "out for the whole history",
                       *c.memory_length, c.dt));
  }
  c.far_history_lag = r.number("nonlinear", "far_history_lag");
  if (c.far_history_lag && !(*c.far_history_lag >= 3.0 * c.dt * (1.0 - 1e-12))) {
    r.fail(r.node("nonlinear", "far_history_lag"),
           fmt::format("nonlinear.far_history_lag = {} s is shorter than three steps (3 time.dt = {:.6g} s); give at least "
                       "that, or leave it out for the direct sums",
                       *c.far_history_lag, 3.0 * c.dt));
  }
  c.reference_lag = r.number("nonlinear", "reference_lag");
  if (c.reference_lag && !(*c.reference_lag >= c.dt * (1.0 - 1e-12))) {
    r.fail(r.node("nonlinear", "reference_lag"),
           fmt::format("nonlinear.reference_lag = {} s is shorter than one step (time.dt = {} s); give at least dt, or "
                       "leave it out for every past surface where it was",
                       *c.reference_lag, c.dt));
  }
  if (auto v = r.integer_in("nonlinear", "far_history_stride", 1, 99,
                            " steps (the middle step of each block stands for it)", true)) {
    c.far_history_stride = static_cast<int>(*v);
  }
  if (auto v = r.integer_in("nonlinear", "carry_neighbours", 3, 32, " (a linear fit needs 3 points)")) {
    c.carry_neighbours = static_cast<int>(*v);
  }
  if (auto v = r.string("nonlinear", "dry_points", {"zero", "continued"})) c.dry_points = *v;
  if (auto v = r.boolean("nonlinear", "convective_term")) c.convective_term = *v;
  if (auto v = r.boolean("nonlinear", "quadratic_pressure")) c.quadratic_pressure = *v;
  return c;
}

}  // namespace

Case parse_case(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, static_cast<long>(e.source().begin.line), fmt::format("TOML syntax: {}", e.description()));
  }
  return interpret(root, source, overrides);
}

Case read_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_case(buffer.str(), path, overrides);
}

}  // namespace seakeep::io
