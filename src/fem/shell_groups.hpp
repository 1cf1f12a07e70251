// SPDX-License-Identifier: MIT
/// @file
/// @brief Deformable shell element groups (one per part, or per element with its own
/// *ELEMENT_SHELL_*COMPOSITE layup) with their through-thickness points and SoA element state.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "kernels/material/params.hpp"
#include "kernels/material/point.hpp"

namespace pontoon::model { struct Model; }

namespace pontoon::fem {

/// One integration point through the thickness: z = t zf + offset from the reference surface
/// (the nodes' surface), weight t wf (sum wf = 1), its own material (the material point of
/// kernels/material/point.hpp, plane stress) and material angle.
struct ShellPoint : kernels::material::PointMaterial {
  Real zf = 0, wf = 1;
  Real angle = 0;  ///< ply / BI angle (radians), added to the element's BETA
  Index hist = 0;  ///< first history Real of this point within the element's span
  /// Material axes of orthotropic layers (*MAT_054/055: AOPT, A, V, MANGLE); 0 = element axes.
  int aopt = 0;
  Vec3 a = Vec3::Zero(), v = Vec3::Zero();
  Real mangle = 0;  ///< radians
};

struct ShellGroup {
  Index part = kInvalidIndex;
  Id part_id = 0;
  int elform = 2;
  bool warping = false;     ///< warping correction of the curvature (ELFORM 10, or BWC = 1): shell_bwc.hpp
  bool edge_shear = false;  ///< edge-sampled transverse shear (ELFORM 10): shell_bwc.hpp
  int gauss = 1;            ///< in-plane points: 4 for ELFORM 16 (shell_fi.hpp), else 1
  Real kappa = 1;        ///< SHRF
  Real offset = 0;       ///< absolute reference-surface offset (OFFSET of _OFFSET_COMPOSITE), length
  std::vector<ShellPoint> points;  ///< bottom to top
  bool any_angle = false;          ///< some point (or element BETA) has a nonzero material angle
  Real rho_mean = 0;     ///< sum wf rho
  Real marea = 0;        ///< MAREA: non-structural mass per area
  Real wave_modulus = 0; ///< max over points of the kinds' plane-stress wave moduli
  Index history = 0;     ///< history Reals per element (sum of history_count over the points)
  bool can_fail = false; ///< some point can fail (element deletion when all have failed)
  Real tfail = 0;        ///< *MAT_054/055 TFAIL (largest over the plies; 0 = none)
  /// *MAT_054 PFL: percent of the layers whose failure starts the crashfront around the element
  /// (smallest |PFL| over the plies; 100 = when deleted); pfl_all_inplane: PFL < 0 (ELFORM 16:
  /// a layer fails when all its in-plane points have, else when one has)
  Real pfl = 100;
  bool pfl_all_inplane = false;
  Real e_mean = 0, g_mean = 0;  ///< thickness-weighted moduli (hourglass control)
  int ihq = 1;
  Real qm = 0.1, qb = 0.1, qw = 0.1;  ///< *HOURGLASS QM, QB (bending modes), QW (the w mode)
  Index first = 0, count = 0;  ///< elements [first, first + count) of the stage arrays
};

/// Per-element state (element index of the stage), as build_shell_groups makes it. The shell stage
/// then keeps the connectivity, IDs, groups, deletion flags and dt0 here, the state of the groups
/// that the batch kernel takes lane-major in its batches' blocks, and that of the other groups in
/// a second ShellElementState of their elements only (shell_stage.cpp, set_up_lane_state); the
/// scalar path and the readers see a batch's state as a ShellElementState of its elements.
struct ShellElementState {
  std::vector<Id> id;
  std::vector<Index> model_index;           ///< dense index in model::ShellElements
  std::vector<std::array<Index, 4>> nodes;
  std::vector<std::uint8_t> triangle;
  std::vector<Index> group;
  std::vector<Real> t, t0, area0, mass;     ///< current / initial thickness, initial area, mass
  std::vector<Index> point_offset;          ///< first point of the element (size + 1 entries); ELFORM 16:
                                            ///< in-plane point q's layers at o + q np (np through the thickness)
  std::vector<kernels::material::ShellStress> sigma;  ///< per point (material frame where angle != 0)
  std::vector<Real> history;                ///< per element history_count spans (ShellGroup::history)
  std::vector<Index> history_offset;        ///< first history Real of the element (size + 1 entries); ELFORM 16:
                                            ///< in-plane point q's span at q ShellGroup::history
  std::vector<std::uint8_t> point_failed;   ///< per point: failed (layer failure / FAIL reached)
  std::vector<std::uint8_t> eroded;         ///< element deleted
  std::vector<Real> dt0;                    ///< element step of the first cycle (TFAIL > 0.1)
  std::vector<Real> pc, ps;                 ///< per point cos / sin of the total material angle (the
                                            ///< shell stage's scalar-group state: empty where no such
                                            ///< group has material angles)
  std::vector<std::array<Real, 6>> strain;  ///< membrane strain (xx yy 2xy) and curvature, local frame
  std::vector<std::array<Real, 8>> resultant;  ///< N xx yy xy, M xx yy xy, Q yz zx of the last cycle
  std::vector<std::array<Real, 5>> q_hg;
  std::vector<std::array<Real, 4>> q_drill;  ///< drilling moments per corner (shell_drilling)
  std::vector<Real> internal_energy, hourglass_energy;
  std::size_t size() const { return id.size(); }
};

/// Whether part p has deformable shell elements that the shell stage takes.
bool is_deformable_shell_part(const model::Model& m, Index p);

/// *CONTROL_SHELL LAMSHT = 1: the transverse shear correction factor of a laminate (points bottom
/// to top with their thickness fractions, materials and ply angles) from the equilibrium shear
/// stress of laminated plate theory, averaged over the x and y directions (5/6 for one material).
Real laminate_shear_factor(const std::vector<ShellPoint>& pts);

/// Builds the groups of all deformable shells. Unsupported input goes to `errors`, notes on
/// what is simulated in place of the input to `warnings` (none at present).
void build_shell_groups(const model::Model& m, std::vector<ShellGroup>& groups, ShellElementState& es,
                        std::vector<std::string>& errors, std::vector<std::string>* warnings = nullptr);

}  // namespace pontoon::fem
