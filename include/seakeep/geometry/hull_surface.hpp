// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Hulls as parametric surfaces that can be meshed below any plane or wave surface.
#include <memory>
#include <string>
#include <vector>

#include <seakeep/core/types.hpp>

namespace seakeep::geometry {

/// Main particulars of a hull at its design condition (hull frame: x from midship positive
/// forward, y positive to port, z from the design waterline positive up).
struct HullParticulars {
  double length = 0.0;  ///< length between perpendiculars L [m]
  double beam = 0.0;    ///< moulded breadth B [m]
  double draft = 0.0;   ///< design draft T [m] (keel at z = -T)
  double depth = 0.0;   ///< moulded depth D [m] (deck edge at z = D - T)
};

/// A hull surface symmetric about its centre plane y = 0, described by its y >= 0 half as a map
/// (u, v) ∈ [0,1]² → point. u runs from the after end to the forward end (or, for bodies of
/// revolution, around the half circumference); v runs from the bottom on the centre plane (v = 0)
/// up the girth to the deck edge (v = 1). The curves u = 0, u = 1 and v = 0 lie in the centre
/// plane y = 0 (or collapse to points); v = 1 is the deck edge. With u, v increasing along
/// +x and up, the outward normal is ∂P/∂v × ∂P/∂u.
///
/// Implementations should make v proportional to girth length (arc length from the keel) so that a
/// uniform v spacing gives panels of even size.
class HullSurface {
 public:
  virtual ~HullSurface() = default;
  /// Point on the y >= 0 half at (u, v) ∈ [0,1]², hull frame [m].
  [[nodiscard]] virtual Vec3 point(double u, double v) const = 0;
  /// Design particulars.
  [[nodiscard]] virtual HullParticulars particulars() const = 0;
  /// Values of v at station u where the surface has a knuckle (a sharp edge such as a chine or the
  /// bottom edge of a cylinder), increasing; panelisation puts a node on each. None by default.
  [[nodiscard]] virtual std::vector<double> knuckles(double /*u*/) const { return {}; }
  /// Short description for messages and output, e.g. "wigley (Singh & Sen 2007 eq. 22)".
  [[nodiscard]] virtual std::string name() const = 0;
};

/// Shared handle to an immutable hull surface, the form in which hulls are passed between layers.
using HullPtr = std::shared_ptr<const HullSurface>;

}  // namespace seakeep::geometry
