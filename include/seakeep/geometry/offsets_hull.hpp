// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Hulls from an offsets table (transverse sections as (y, z) polylines), interpolated into a
/// smooth parametric surface, and the built-in S175 container ship.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <seakeep/core/types.hpp>
#include <seakeep/geometry/hull_surface.hpp>

namespace seakeep::geometry {

/// One transverse section of an offsets table, in the hull frame (x from midship positive forward,
/// z from the design waterline positive up).
struct OffsetsStation {
  double x = 0.0;  ///< longitudinal position [m]
  /// Section points (y = half-breadth >= 0, z) ordered from the keel on the centre plane
  /// (points.front().x() == 0) up the girth to the top of the section [m].
  std::vector<Eigen::Vector2d> points;
  std::string label;  ///< the section's id in its source (for messages)
  long line = 0;      ///< 1-based line of the section's first row in its source file (0: none)
};

/// A body plan: sections ordered by strictly increasing x (after end to forward end).
struct OffsetsTable {
  std::vector<OffsetsStation> stations;  ///< sections, aft to fore
  HullParticulars particulars;           ///< design particulars the table belongs to
  std::string source;                    ///< file name or description, for messages
};

/// How to turn a section CSV file into hull-frame offsets.
struct OffsetsCsvOptions {
  /// x_hull = −x_file, for files whose x runs from the bow aft (e.g. the ShipX S175 sections).
  bool flip_x = false;
  /// Height of the design waterline above the file's z datum: z_hull = z_file − this. For a
  /// file whose z is measured above the baseline this is the design draft T [m].
  double baseline_to_waterline = 0.0;
  /// Particulars copied into the table (the file format does not carry them).
  HullParticulars particulars;
};

/// Reads a section CSV with the columns section_id, x, point_index, half_breadth_y,
/// z_above_baseline (lines starting with '#' and blank lines are skipped; one non-numeric header
/// row is allowed before the first data row). Rows of one section must be contiguous, share one
/// x and have consecutive point indices; points may run keel → deck or deck → keel, and the
/// lowest end must lie on the centre plane y = 0. Station x must be strictly monotone along the
/// file (either way). Throws seakeep::InputError naming the file and line on any violation.
OffsetsTable read_offsets_csv(const std::string& path, const OffsetsCsvOptions& options = {});

/// Checks the invariants that OffsetsHull relies on (the ones read_offsets_csv enforces) for a
/// table built in code; throws seakeep::ParameterError naming the station and point.
void validate_offsets(const OffsetsTable& table);

/// How an OffsetsHull closes its ends and reaches the deck.
struct OffsetsHullOptions {
  /// Distance beyond the forward-most section at which a zero-width station closes the bow [m].
  double bow_closure_length = 1.0;
  /// Distance beyond the after-most section at which a zero-width station closes the stern [m].
  double stern_closure_length = 1.0;
  /// Deck edge height in the hull frame [m]; NaN: particulars.depth − particulars.draft when the
  /// depth is given, else the highest section top. Sections ending below it are extended
  /// straight along their top segment's slope (never inward), with y capped at
  /// max_half_breadth, up to this height.
  double deck_z = std::numeric_limits<double>::quiet_NaN();
  /// Cap on the half-breadth of the deck extension [m]; NaN: particulars.beam / 2 (no cap when
  /// the beam is not given).
  double max_half_breadth = std::numeric_limits<double>::quiet_NaN();
  /// Hull name for messages; empty: "offsets (<table source>)".
  std::string name;
};

/// A smooth hull surface through the stations of an offsets table.
///
/// Along each section, v is the normalised girth arc length from the keel (v = 0) to the deck
/// edge (v = 1), and (y, z) are monotone piecewise-cubic (PCHIP, Fritsch–Carlson/Butland) functions
/// of v through the section points, so every given point lies on the surface and y stays within
/// the range of its neighbours (never negative). Across the stations, y and z at fixed v are PCHIP
/// functions of x (the same shape-preserving scheme, non-uniform station spacing allowed); u is
/// linear in x from the stern closure (u = 0) to the bow closure (u = 1). The surface is C¹ in u
/// and in v. The ends are closed by zero-width stations a closure length beyond the end sections
/// that keep the end section's z(v), so u = 0 and u = 1 lie in the centre plane.
class OffsetsHull final : public HullSurface {
 public:
  /// Builds the surface; throws seakeep::ParameterError on an invalid table or options.
  explicit OffsetsHull(OffsetsTable table, OffsetsHullOptions options = {});

  [[nodiscard]] Vec3 point(double u, double v) const override;
  [[nodiscard]] HullParticulars particulars() const override { return table_.particulars; }
  [[nodiscard]] std::string name() const override { return name_; }

  /// The table the surface interpolates (hull frame, before the deck extension).
  [[nodiscard]] const OffsetsTable& table() const noexcept { return table_; }
  /// x of the stern (u = 0) and bow (u = 1) closure stations [m].
  [[nodiscard]] double x_aft() const noexcept { return x_aft_; }
  /// x of the bow closure station (u = 1) [m].
  [[nodiscard]] double x_fore() const noexcept { return x_fore_; }
  /// Height of the deck edge v = 1 [m].
  [[nodiscard]] double deck_z() const noexcept { return deck_z_; }
  /// u of an x position.
  [[nodiscard]] double u_at(double x) const noexcept { return (x - x_aft_) / (x_fore_ - x_aft_); }
  /// v at which point `point` of table station `station` lies on the surface.
  [[nodiscard]] double point_v(std::size_t station, std::size_t point) const;

  /// One section curve (y(v), z(v)) sampled at its nodes; detail of the implementation, public
  /// for tests and diagnostics.
  struct SectionCurve {
    std::vector<double> v;      ///< nodes, 0 … 1, strictly increasing
    std::vector<double> y, /**< half-breadths y [m] at the nodes */ z;   ///< values at the nodes
    std::vector<double> dy, /**< PCHIP slopes dy/dv [m] at the nodes */ dz; ///< PCHIP slopes d/dv at the nodes
    /// (y, z) [m] at `v` (clamped to [0, 1]) by the piecewise-cubic Hermite interpolant, y ≥ 0.
    [[nodiscard]] Eigen::Vector2d evaluate(double v) const;
  };

 private:
  OffsetsTable table_;
  std::string name_;
  double deck_z_ = 0.0;
  double x_aft_ = 0.0, x_fore_ = 0.0;
  std::vector<double> x_;               ///< station x including the two closures
  std::vector<SectionCurve> sections_;  ///< curves including the two closures
  std::vector<std::vector<double>> point_v_;  ///< v of each table point
};

/// Mass properties and published particulars of the S175 loading condition, from the header of
/// data/s175_sections_shipx.csv (ShipX/VERES run of the ITTC S-175, MSS commit 736a3d1) and, for
/// the displacement, Singh & Sen (2007) Table 1 / METHOD.md §9.
struct S175LoadingData {
  double displacement_paper_t = 24750.0;  ///< Singh & Sen (2007), METHOD.md §9 [t]
  double displacement_spec_t = 24589.0;   ///< ShipX specified (file header) [t]
  double displacement_calc_t = 24609.62;  ///< ShipX calculated from the sections (file header) [t]
  double cb = 0.569;                      ///< block coefficient, ShipX calculated
  double cw = 0.709;                      ///< waterplane coefficient, ShipX calculated
  double cm = 0.967;                      ///< midship section coefficient, ShipX specified
  double lcb_from_ap = 84.95;             ///< LCB = LCG from the AP [m]
  double lcg_from_ap = 84.95;             ///< [m]
  double kb = 5.207;                      ///< VCB above the baseline [m]
  double vcg_above_base = 9.55;           ///< KG [m]
  double gm_t = 0.996;                    ///< transverse metacentric height [m]
  double gm_l = 204.436;                  ///< longitudinal metacentric height [m]
  double r44 = 8.331;                     ///< roll radius of gyration [m]
  double r55 = 42.0;                      ///< pitch radius of gyration, 0.24 L [m]
  double r66 = 42.0;                      ///< yaw radius of gyration [m]
  double density = 1.025;                 ///< sea water [t/m³] (METHOD.md §9, ITTC)

  /// Centre of gravity in the hull frame (AP at x = −L/2, waterline at z = 0) [m].
  [[nodiscard]] Vec3 cog() const;
  /// LCB in the hull frame [m].
  [[nodiscard]] double lcb_x() const;
  /// VCB in the hull frame (KB − T) [m].
  [[nodiscard]] double vcb_z() const;
};

/// The S175 particulars used by the built-in hull: L 175 m, B 25.4 m, T 9.5 m, D 15.4 m
/// (ITTC S-175; Singh & Sen 2007; METHOD.md §9).
HullParticulars s175_particulars();

/// Reads data_dir + "/s175_sections_shipx.csv" into a hull-frame table (x flipped: the file's
/// x = −87.5 m is the bow; z_hull = z_above_base − 9.5 m).
OffsetsTable read_s175_table(const std::string& data_dir);

/// The S175 container ship: the 24 ShipX sections, closed 1 m beyond each end section, extended
/// from their 11 m top to the 15.4 m deck along each section's top slope (capped at B/2).
HullPtr make_s175_hull(const std::string& data_dir);

}  // namespace seakeep::geometry
