// SPDX-License-Identifier: Apache-2.0
// The block Green-function interface of the BEM assembler (green/panel_green_function.hpp): the
// default path equals the per-pair assembly it replaced bit for bit (body only and with the interior
// lid), a user kernel that forwards to the built-in one reproduces it exactly while being called once
// per block (never per pair), and a user kernel that is not finite is refused by name.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <limits>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/panel_green_function.hpp>
#include <seakeep/green/rankine.hpp>

using namespace seakeep;

namespace {

/// The assembler's former inner loop, per pair with the inline kernels (the reference).
struct Reference {
  Eigen::MatrixXd potential, normal_derivative, gradient_x;
};

Reference per_pair(const bem::BemPanels& panels) {
  const Index n = panels.size(), nl = panels.lid_size(), ns = n + nl;
  Reference r;
  r.potential.resize(n, ns);
  r.normal_derivative.resize(ns, ns);
  r.gradient_x.resize(n, ns);
  const Eigen::VectorXd lid_scale = (1.0 / panels.lid_areas.array().sqrt()).matrix();
  constexpr double inv_4pi = 1.0 / (4.0 * pi);
  for (Index j = 0; j < ns; ++j) {
    const geometry::PanelMesh& sm = j >= n ? panels.lid_mesh : panels.mesh;
    const Index js = j >= n ? j - n : j;
    Vec3 corners[4];
    const int k = sm.corner_count(js);
    for (int c = 0; c < k; ++c) corners[c] = sm.corner(js, c);
    for (Index i = 0; i < ns; ++i) {
      const Vec3 p = i >= n ? Vec3(panels.lid_collocation.row(i - n).transpose()) : Vec3(panels.collocation.row(i).transpose());
      const green::RankineInfluence direct = i == j ? green::rankine_panel_self(corners, k) : green::rankine_panel(corners, k, p);
      const green::RankineInfluence image = green::rankine_panel_image(corners, k, p);
      const double phi = -inv_4pi * (direct.potential - image.potential);
      if (i >= n) {
        r.normal_derivative(i, j) = lid_scale[i - n] * phi;
      } else {
        const Vec3 ni = panels.normals.row(i).transpose();
        r.potential(i, j) = phi;
        r.normal_derivative(i, j) = (i == j ? 0.5 : 0.0) - inv_4pi * (direct.gradient - image.gradient).dot(ni);
        r.gradient_x(i, j) = (i == j ? 0.5 * ni.x() : 0.0) - inv_4pi * (direct.gradient.x() - image.gradient.x());
      }
    }
  }
  return r;
}

/// A user kernel that forwards to the built-in one and counts its calls.
class Counting final : public green::PanelGreenFunction {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "counting"; }
  void influence(const green::InfluenceBlock& block, green::InfluenceValues& out) const override {
    ++calls;
    pairs += block.field_count * block.source_count;
    inner.influence(block, out);
  }
  mutable std::atomic<long> calls{0};
  mutable std::atomic<long> pairs{0};
  green::RankineImageGreenFunction inner;
};

/// A broken user kernel: NaN everywhere.
class Broken final : public green::PanelGreenFunction {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "broken"; }
  void influence(const green::InfluenceBlock&, green::InfluenceValues& out) const override {
    out.potential.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.gradient_x.setZero();
    out.gradient_y.setZero();
    out.gradient_z.setZero();
  }
};

bool equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

}  // namespace

TEST_CASE("block Green interface: the default assembly equals the per-pair kernel loop bit for bit", "[bem][green][block]") {
  const geometry::PanelMesh wetted = geometry::panelise_wetted(geometry::Hemisphere(1.0), {12, 6});
  for (const bool lid : {false, true}) {
    bem::BemPanels panels = bem::prepare_panels(wetted);
    bem::LidOptions lo;
    lo.enabled = lid;
    bem::add_interior_lid(panels, lo);
    INFO("lid " << lid << ", " << panels.source_count() << " sources");
    const Reference ref = per_pair(panels);
    const bem::RankineSystem sys = bem::assemble_rankine(panels);
    CHECK(equal(sys.potential, ref.potential));
    CHECK(equal(sys.normal_derivative, ref.normal_derivative));
    CHECK(equal(sys.gradient_x, ref.gradient_x));

    // A user kernel through the interface (forwarding to the built-in one): the same system, one call per block.
    const Counting counting;
    const bem::RankineSystem user = bem::assemble_rankine(panels, counting);
    CHECK(equal(user.potential, sys.potential));
    CHECK(equal(user.normal_derivative, sys.normal_derivative));
    CHECK(equal(user.gradient_x, sys.gradient_x));
    CHECK(user.rcond == sys.rcond);
    const Index ns = panels.source_count();
    CHECK(counting.calls == (ns + bem::green_block_sources - 1) / bem::green_block_sources);
    CHECK(counting.pairs == ns * ns);
  }
}

TEST_CASE("block Green interface: a user kernel returning NaN is refused by name", "[bem][green][block]") {
  const bem::BemPanels panels = bem::prepare_panels(geometry::panelise_wetted(geometry::Hemisphere(1.0), {6, 3}));
  CHECK_THROWS_WITH(bem::assemble_rankine(panels, Broken()), Catch::Contains("'broken'") && Catch::Contains("not finite"));
}
