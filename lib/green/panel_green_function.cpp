// SPDX-License-Identifier: Apache-2.0
#include <seakeep/green/panel_green_function.hpp>

#include <seakeep/green/rankine.hpp>

namespace seakeep::green {

void InfluenceValues::resize(Index rows, Index cols) {
  potential.resize(rows, cols);
  gradient_x.resize(rows, cols);
  gradient_y.resize(rows, cols);
  gradient_z.resize(rows, cols);
}

void RankineImageGreenFunction::influence(const InfluenceBlock& block, InfluenceValues& out) const {
  for (Index c = 0; c < block.source_count; ++c) {
    const Index j = block.source_begin + c;
    const SourcePanel& s = block.source(j);
    const RankinePanel panel(s.corners.data(), s.corner_count);  // its plane data once per column
    for (Index r = 0; r < block.field_count; ++r) {
      const Index i = block.field_begin + r;
      const Vec3 p = block.field(i);
      const RankineInfluence direct = InfluenceBlock::is_self(i, j) ? panel.self_influence() : panel.influence(p);
      const RankineInfluence image = panel.image_influence(p);
      out.potential(r, c) = direct.potential - image.potential;
      const Vec3 g = direct.gradient - image.gradient;
      out.gradient_x(r, c) = g.x();
      out.gradient_y(r, c) = g.y();
      out.gradient_z(r, c) = g.z();
    }
  }
}

const PanelGreenFunction& builtin_green_function() noexcept {
  static const RankineImageGreenFunction kernel;
  return kernel;
}

}  // namespace seakeep::green
