// SPDX-License-Identifier: Apache-2.0
// Irregular seas: discrete moments against the spectrum, H_s of a realised 3-hour record,
// reproducibility by seed, superposition, heading, and bad input.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include <seakeep/core/error.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/irregular_sea.hpp>
#include <seakeep/waves/spectrum.hpp>

namespace {

using seakeep::pi;
using seakeep::Vec3;
using seakeep::waves::FrequencyScheme;
using seakeep::waves::IrregularSea;
using seakeep::waves::IrregularSeaOptions;
using seakeep::waves::IttcSpectrum;
using seakeep::waves::JonswapSpectrum;

// 4 × standard deviation of η(0, 0, t) sampled every dt over [0, duration).
double realised_hs(const IrregularSea& sea, double duration, double dt) {
  double sum = 0.0, sum2 = 0.0;
  double n = 0.0;
  for (double t = 0.0; t < duration; t += dt, n += 1.0) {
    const double e = sea.elevation(0.0, 0.0, t);
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  return 4.0 * std::sqrt(sum2 / n - mean * mean);
}

std::vector<double> record(const IrregularSea& sea, int n, double dt) {
  std::vector<double> r;
  for (int i = 0; i < n; ++i) r.push_back(sea.elevation(10.0, -3.0, i * dt));
  return r;
}

}  // namespace

TEST_CASE("irregular sea: discrete m0 equals the spectrum's m0", "[waves][irregular]") {
  const IttcSpectrum ittc(4.0, 8.0);
  const JonswapSpectrum jonswap(6.0, 12.0, 3.3);
  for (const seakeep::waves::WaveSpectrum* s : {static_cast<const seakeep::waves::WaveSpectrum*>(&ittc),
                                                static_cast<const seakeep::waves::WaveSpectrum*>(&jonswap)})
    for (FrequencyScheme scheme : {FrequencyScheme::equal_energy, FrequencyScheme::random_offset,
                                   FrequencyScheme::uniform}) {
      IrregularSeaOptions o;
      o.scheme = scheme;
      const IrregularSea sea(*s, o);
      INFO(s->name() << " scheme " << static_cast<int>(scheme) << ": discrete m0 " << sea.discrete_moment(0)
                     << ", spectrum " << s->moment(0) << ", range " << sea.omega_min() << "-" << sea.omega_max());
      REQUIRE(sea.components().size() == 200);
      // The automatic range leaves out 0.1 % of m0 by construction.
      CHECK(sea.discrete_moment(0) == Approx(s->moment(0)).epsilon(0.005));
      CHECK(sea.discrete_moment(0) == Approx(0.999 * s->moment(0)).epsilon(1e-5));
      CHECK(sea.discrete_moment(1) == Approx(s->moment(1)).epsilon(0.01));
      CHECK(sea.omega_min() < s->peak_frequency());
      CHECK(sea.omega_max() > s->peak_frequency());
      if (scheme == FrequencyScheme::uniform)
        CHECK(sea.repeat_period() == Approx(2 * pi * 200 / (sea.omega_max() - sea.omega_min())));
      else
        CHECK(std::isinf(sea.repeat_period()));
    }
}

TEST_CASE("irregular sea: H_s of a 3-hour record within 3 %", "[waves][irregular]") {
  const IttcSpectrum ittc(4.0, 8.0);
  const JonswapSpectrum jonswap(6.0, 12.0, 3.3);
  IrregularSeaOptions o;
  o.seed = 20070101;
  o.wave.heading = pi;
  const IrregularSea a(ittc, o), b(jonswap, o);
  const double hs_a = realised_hs(a, 3 * 3600.0, 0.5), hs_b = realised_hs(b, 3 * 3600.0, 0.5);
  INFO("ITTC H_s 4 m: realised " << hs_a << "; JONSWAP H_s 6 m: realised " << hs_b);
  CHECK(hs_a == Approx(4.0).epsilon(0.03));
  CHECK(hs_b == Approx(6.0).epsilon(0.03));
}

TEST_CASE("irregular sea: the seed fixes the sea", "[waves][irregular]") {
  const IttcSpectrum s(3.0, 9.0);
  for (FrequencyScheme scheme : {FrequencyScheme::equal_energy, FrequencyScheme::random_offset}) {
    IrregularSeaOptions o;
    o.scheme = scheme;
    o.seed = 42;
    const IrregularSea a(s, o), b(s, o);
    o.seed = 43;
    const IrregularSea c(s, o);
    const auto ra = record(a, 500, 0.7), rb = record(b, 500, 0.7), rc = record(c, 500, 0.7);
    CHECK(ra == rb);  // bit-identical
    CHECK(ra != rc);
    double diff = 0.0;
    for (std::size_t i = 0; i < ra.size(); ++i) diff = std::max(diff, std::abs(ra[i] - rc[i]));
    CHECK(diff > 0.5);  // a different sea, not a rounding difference
    for (std::size_t i = 0; i < a.components().size(); ++i) {
      CHECK(a.components()[i].phase == b.components()[i].phase);
      CHECK(a.components()[i].angular_frequency == b.components()[i].angular_frequency);
    }
  }
}

TEST_CASE("irregular sea: superposition of Airy components, heading, stretching", "[waves][irregular]") {
  seakeep::waves::LinearWaveOptions wo;
  wo.depth = 40.0;
  wo.heading = 0.3;
  wo.stretching = seakeep::waves::Stretching::none;
  std::vector<seakeep::waves::WaveComponent> comps(2);
  comps[0].amplitude = 0.5;
  comps[0].angular_frequency = 0.6;
  comps[0].phase = 0.1;
  comps[1].amplitude = 0.3;
  comps[1].angular_frequency = 0.9;
  comps[1].phase = 2.0;
  const IrregularSea sea(comps, wo);
  const seakeep::waves::AiryWave a1(0.5, 0.6, 0.1, wo), a2(0.3, 0.9, 2.0, wo);
  const Vec3 p(12.0, -4.0, -2.5);
  const auto s = sea.evaluate(p, 3.0), s1 = a1.evaluate(p, 3.0), s2 = a2.evaluate(p, 3.0);
  CHECK(s.elevation == Approx(s1.elevation + s2.elevation));
  CHECK((s.velocity - s1.velocity - s2.velocity).norm() < 1e-12);
  CHECK((s.acceleration - s1.acceleration - s2.acceleration).norm() < 1e-12);
  CHECK(s.dynamic_pressure == Approx(s1.dynamic_pressure + s2.dynamic_pressure));
  CHECK(s.potential == Approx(s1.potential + s2.potential));
  CHECK(sea.components()[1].wavenumber == Approx(a2.wavenumber()));
  // Head seas: the record at (x, t) for β = π is the record at (−x, t) for β = 0.
  const IttcSpectrum spec(2.0, 7.0);
  IrregularSeaOptions o;
  o.wave.heading = pi;
  const IrregularSea head(spec, o);
  o.wave.heading = 0.0;
  const IrregularSea follow(spec, o);
  CHECK(head.elevation(35.0, 0.0, 12.0) == Approx(follow.elevation(-35.0, 0.0, 12.0)).margin(1e-12));
  // Wheeler by the total elevation: p = 0 on the irregular surface, dry above it.
  o.wave.stretching = seakeep::waves::Stretching::wheeler;
  const IrregularSea wh(spec, o);
  for (double t = 0.0; t < 60.0; t += 7.3) {
    const double eta = wh.elevation(3.0, 1.0, t);
    CHECK(wh.total_pressure(Vec3(3.0, 1.0, eta), t) == Approx(0.0).margin(1e-9));
    CHECK_FALSE(wh.evaluate(Vec3(3.0, 1.0, eta + 1e-6), t).wet);
  }
}

TEST_CASE("irregular sea rejects bad input with a named value", "[waves][irregular]") {
  const IttcSpectrum s(3.0, 9.0);
  const auto bad = [&](auto edit, const char* what) {
    IrregularSeaOptions o;
    edit(o);
    INFO(what);
    CHECK_THROWS_AS(IrregularSea(s, o), seakeep::ParameterError);
    CHECK_THROWS_WITH(IrregularSea(s, o), Catch::Contains(what));
  };
  bad([](IrregularSeaOptions& o) { o.components = 0; }, "components = 0");
  bad([](IrregularSeaOptions& o) { o.scheme = static_cast<FrequencyScheme>(5); }, "unknown frequency scheme");
  bad([](IrregularSeaOptions& o) { o.omega_min = 2.0; o.omega_max = 1.0; }, "frequency range");
  bad([](IrregularSeaOptions& o) { o.omega_min = -1.0; }, "omega_min = -1");
  bad([](IrregularSeaOptions& o) { o.omega_max = std::nan(""); }, "omega_max = nan");
  bad([](IrregularSeaOptions& o) { o.energy_cut = 0.7; }, "energy_cut = 0.7");
  bad([](IrregularSeaOptions& o) { o.wave.depth = 0.0; }, "depth = 0");
  bad([](IrregularSeaOptions& o) { o.wave.gravity = -9.81; }, "gravity = -9.81");
  std::vector<seakeep::waves::WaveComponent> comps(1);
  comps[0].amplitude = -1.0;
  comps[0].angular_frequency = 1.0;
  CHECK_THROWS_WITH(IrregularSea(comps, {}), Catch::Contains("amplitude = -1"));
  comps[0].amplitude = 1.0;
  comps[0].angular_frequency = 0.0;
  CHECK_THROWS_WITH(IrregularSea(comps, {}), Catch::Contains("angular frequency = 0"));
}

namespace {

// The component sums of linear_field.cpp in long double with the C library's scalar functions: the
// reference for the vectorised evaluation (glibc's libmvec where the CPU has AVX2).
struct ReferenceState {
  long double eta = 0, u_h = 0, w = 0, phi = 0, phi_t = 0, scale = 0;
};

ReferenceState reference_sum(const IrregularSea& sea, const Vec3& x, double t) {
  const double heading = sea.heading(), depth = sea.depth(), g = sea.gravity();
  const long double s = x.x() * std::cos(heading) + x.y() * std::sin(heading);
  ReferenceState r;
  for (const auto& c : sea.components()) {
    r.eta += c.amplitude * std::cos(static_cast<long double>(c.wavenumber * s - c.angular_frequency * t + c.phase));
  }
  const bool deep = std::isinf(depth);
  const long double ze = deep ? x.z() - r.eta : (x.z() - r.eta) * depth / (depth + r.eta);  // Wheeler
  for (const auto& c : sea.components()) {
    const long double theta = c.wavenumber * s - c.angular_frequency * t + c.phase;
    const long double e1 = std::exp(c.wavenumber * ze);
    const long double e2 = deep ? 0.0L : std::exp(-c.wavenumber * (ze + 2.0L * depth));
    const long double norm = deep ? 1.0L : 1.0L + std::exp(-2.0L * c.wavenumber * depth);
    const long double cz = (e1 + e2) / norm, sz = (e1 - e2) / norm;
    const long double ag = c.amplitude * g;
    r.u_h += ag * c.wavenumber / c.angular_frequency * cz * std::cos(theta);
    r.w += ag * c.wavenumber / c.angular_frequency * sz * std::sin(theta);
    r.phi += ag / c.angular_frequency * cz * std::sin(theta);
    r.phi_t -= ag * cz * std::cos(theta);
    r.scale += ag * cz * (1.0L + c.wavenumber / c.angular_frequency);
  }
  return r;
}

}  // namespace

TEST_CASE("irregular sea: the component sums equal a long-double scalar sum (the vectorised path)",
          "[waves][irregular]") {
  // 200 components (one block of the evaluation's buffers) and 300 (two blocks), deep and 40 m
  // water, points in the water, near the surface and above it (dry); Wheeler stretching.
  const IttcSpectrum ittc(5.0, 8.0);
  for (int n : {200, 300}) {
    for (double depth : {seakeep::waves::deep_water, 40.0}) {
      IrregularSeaOptions o;
      o.components = n;
      o.seed = 2007;
      o.wave.heading = pi;
      o.wave.depth = depth;
      const IrregularSea sea(ittc, o);
      double worst_eta = 0.0, worst_kin = 0.0;
      int wet = 0, dry = 0;
      for (int i = 0; i < 400; ++i) {
        const Vec3 x(-60.0 + 0.31 * i, 0.7 * std::sin(0.1 * i), -8.0 + 0.025 * i);
        const double t = 12.3 + 0.71 * i;
        const auto ref = reference_sum(sea, x, t);
        const auto got = sea.evaluate(x, t);
        const double amplitude_sum = [&] {
          double a = 0.0;
          for (const auto& c : sea.components()) a += c.amplitude;
          return a;
        }();
        worst_eta = std::max(worst_eta, std::abs(got.elevation - static_cast<double>(ref.eta)) / amplitude_sum);
        CHECK(std::abs(sea.elevation(x.x(), x.y(), t) - got.elevation) <= 1e-15 * amplitude_sum);
        REQUIRE(got.wet == (x.z() <= got.elevation));
        if (!got.wet) {
          ++dry;
          continue;
        }
        ++wet;
        const double scale = static_cast<double>(ref.scale);
        for (const auto& [a, b] : {std::pair{got.velocity.x(), -ref.u_h}, std::pair{got.velocity.z(), ref.w},
                                   std::pair{got.potential, ref.phi}, std::pair{got.dphi_dt, ref.phi_t}}) {
          worst_kin = std::max(worst_kin, std::abs(a - static_cast<double>(b)) / scale);
        }
      }
      INFO(n << " components, depth " << depth << ": " << wet << " wet, " << dry << " dry points; worst η error "
             << worst_eta << " of Σa, worst kinematics error " << worst_kin << " of Σ a g C (1 + k/ω)");
      CHECK(wet > 100);
      CHECK(dry > 20);
      CHECK(worst_eta < 1e-14);
      CHECK(worst_kin < 1e-14);
    }
  }
}
