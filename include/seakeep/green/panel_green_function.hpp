// SPDX-License-Identifier: Apache-2.0
#pragma once
/// A user-supplied Green function for the impulsive (Rankine) part of the source formulation,
/// called per block of field points × source panels (one virtual call per block, never per pair:
/// ARCHITECTURE.md, Interfaces). The BEM assembler (bem::assemble_rankine) asks for its influence
/// matrices block by block; the default is the built-in G0 = 1/r − 1/r' (RankineImageGreenFunction),
/// bit for bit the kernel the assembler inlined before. A user kernel may be, e.g., the pure Rankine
/// source 1/r of an unbounded fluid, or the double-body 1/r + 1/r' (examples/900_user_green_function.cpp).
#include <array>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include <seakeep/core/types.hpp>

namespace seakeep::green {

/// One flat source panel: 3 or 4 corners, counter-clockwise seen from the side its normal points to
/// (green/rankine.hpp; the BEM's normals point out of the body, into the fluid).
struct SourcePanel {
  /// Corner positions [m], in the frame of the field points (the BEM's: earth-fixed); corners[3]
  /// is unused for a triangle.
  std::array<Vec3, 4> corners{};
  int corner_count = 4;  ///< 3 or 4
};

/// One block of the influence matrices: the field points `fields` rows field_begin … field_begin +
/// field_count − 1 against the source panels `sources` source_begin … source_begin + source_count − 1.
/// Indices are global: field point i is the collocation point (area centroid) of source panel i, so
/// a pair with equal global indices is a panel's influence on its own centroid (is_self).
struct InfluenceBlock {
  const Points* fields = nullptr;                    ///< all field points (rows), earth frame [m]
  const std::vector<SourcePanel>* sources = nullptr;  ///< all source panels
  Index field_begin = 0;   ///< global index of the block's first field point
  Index field_count = 0;   ///< field points in the block (rows of InfluenceValues)
  Index source_begin = 0;  ///< global index of the block's first source panel
  Index source_count = 0;  ///< source panels in the block (columns of InfluenceValues)
  /// Whether the pair (global field i, global source j) is a panel on its own centroid.
  [[nodiscard]] static constexpr bool is_self(Index i, Index j) noexcept { return i == j; }
  /// Field point of global index i.
  [[nodiscard]] Vec3 field(Index i) const { return fields->row(i).transpose(); }
  /// Source panel of global index j.
  [[nodiscard]] const SourcePanel& source(Index j) const { return (*sources)[static_cast<std::size_t>(j)]; }
};

/// What a Green function returns for a block, per field point (row r = i − field_begin) and source
/// (column c = j − source_begin), for a unit source density on the panel:
///   potential(r, c) = ∬_j G(p_i, q) dS_q [m],  gradient_x/y/z(r, c) = ∂/∂p of it [-].
/// On a panel's own centroid (InfluenceBlock::is_self) the gradient is the principal value (the
/// in-plane limit without the jump): the assembler adds the jump ½ σ of the fluid side itself.
struct InfluenceValues {
  Eigen::MatrixXd potential;   ///< ∬ G dS [m]
  Eigen::MatrixXd gradient_x;  ///< ∂/∂x_p ∬ G dS [-]
  Eigen::MatrixXd gradient_y;  ///< ∂/∂y_p ∬ G dS [-]
  Eigen::MatrixXd gradient_z;  ///< ∂/∂z_p ∬ G dS [-]
  /// Sizes every matrix rows × cols (contents unspecified).
  void resize(Index rows, Index cols);
};

/// The block interface a user implements. influence() is called concurrently from several threads
/// on disjoint blocks, with `out` already sized field_count × source_count: it must not modify
/// shared state. The assembler forms φ = −(1/4π) Σ_j σ_j potential and ∂φ/∂n = ½ σ_i − (1/4π)
/// Σ_j σ_j gradient·n_i, so the kernel must carry the 1/r singularity of a source (its own-panel jump
/// is the ½ σ_i the assembler adds); the rest of G (images, a free-surface part) is the user's.
class PanelGreenFunction {
 public:
  virtual ~PanelGreenFunction() = default;
  /// A short name for messages and reports (e.g. "rankine-image").
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  /// Fills `out` for the block (see InfluenceValues).
  virtual void influence(const InfluenceBlock& block, InfluenceValues& out) const = 0;
  /// Whether G is unchanged when p and q are both mirrored in y = 0 (true of every kernel of the
  /// horizontal distance and the depths, as G0 and the free-surface kernels): the assembler may then
  /// take the mirror image of a panel's column from the panel's own (assemble_rankine, mirror).
  /// Default false: every column is asked for.
  [[nodiscard]] virtual bool mirror_symmetric() const noexcept { return false; }

 protected:
  PanelGreenFunction() = default;
  /// Copyable by derived kernels only (protected: no slicing through the interface).
  PanelGreenFunction(const PanelGreenFunction&) = default;
  /// Copy-assignable by derived kernels only (protected: no slicing through the interface).
  PanelGreenFunction& operator=(const PanelGreenFunction&) = default;
};

/// The built-in kernel G0 = 1/r − 1/r' (r' to the image of q in z = 0: φ = 0 on the mean free
/// surface, the impulsive limit of Singh & Sen 2007 eq. (12)), by the exact flat-panel integrals of
/// green/rankine.hpp; the default of bem::assemble_rankine.
class RankineImageGreenFunction final : public PanelGreenFunction {
 public:
  /// "rankine-image".
  [[nodiscard]] std::string_view name() const noexcept override { return "rankine-image"; }
  /// G0 = 1/r − 1/r' over the block, rankine_panel_self on a panel's own centroid.
  void influence(const InfluenceBlock& block, InfluenceValues& out) const override;
  /// true: G0 depends on the horizontal distance and the depths only.
  [[nodiscard]] bool mirror_symmetric() const noexcept override { return true; }
};

/// The shared instance of the built-in kernel (stateless).
const PanelGreenFunction& builtin_green_function() noexcept;

}  // namespace seakeep::green
