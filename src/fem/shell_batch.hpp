// SPDX-License-Identifier: MIT
/// @file
/// @brief Lane-major Belytschko-Tsay (ELFORM 2) batch kernel for quadrilateral shells whose
/// points are all *MAT_ELASTIC, or all *MAT_054/055 without ALPH (nonlinear shear) or EPSR, with or
/// without material angles, ISTUPD 0 and ISDO 0 or 2: the shell stage's common case. Material
/// angles: the strain increment is rotated into each point's material frame and the stress back
/// (to_material_frame, to_element_frame). *MAT_054/055: the plane-stress orthotropic update with
/// the degraded moduli of the modes failed so far, failed points carrying nothing, SOFT for
/// crashfront lanes; a lane where a mode or a point fails in this cycle (or where every point has
/// failed) is flagged not ok, and the stage runs that batch on the scalar path, which records the
/// failure (TFAIL deletion is the stage's test on dtc). ELFORM 10 (and BWC = 1) groups run it too: the edge-sampled
/// transverse shear of ELFORM 10 is in the kernel; a lane whose warping correction acts at
/// either geometry of the cycle (shell_warp()'s test, the same expressions) is flagged not ok,
/// and the stage runs that batch on the scalar path.
/// Each lane performs the operations of the scalar path (shell_stage.cpp, kernels/element/
/// shell_bt.hpp) in the same order, so both give the same bits; the stage falls back to the
/// scalar path for a batch where some lane is degenerate, inverted or folded.
#pragma once
#include "core/types.hpp"
#include "kernels/material/shell_composite.hpp"

namespace pontoon::fem {

constexpr int kShellLanes = 16;     ///< elements per batch
constexpr int kShellBatchMaxNip = 5;  ///< points through the thickness the batch kernel takes

/// Per-point constants of an elastic layer (the same expressions as shell_elastic_update).
struct ShellBatchPoint {
  Real zf = 0, wf = 0;
  Real c = 0;     ///< E / (1 - nu^2)
  Real pr = 0;
  Real g = 0;     ///< E / (2 (1 + nu))
  Real kg = 0;    ///< kappa * g
  kernels::material::CompositeDamageConstants comp;  ///< composite groups: the layer's constants
};

struct ShellBatchParams {
  Real dt = 0;          ///< dt^{n-1/2} (> 0)
  Real offset = 0;
  int np = 2;           ///< 1..kShellBatchMaxNip
  ShellBatchPoint pt[kShellBatchMaxNip];
  bool hg_stiffness = false;  ///< IHQ 4/5
  Real qm = 0.1, qb = 0.1, qw = 0.1;  ///< *HOURGLASS QM, QB, QW (shell_hourglass)
  Real e_mean = 0, g_mean = 0, kappa = 1;
  Real drilling = 0.1;  ///< kd = drilling G t A / 4
  Real wave_modulus = 0, rho_mean = 0, marea = 0;
  /// ELFORM 10 / BWC = 1 groups. warping: lanes where shell_warp() is active at the mid-step or
  /// the current geometry get ok = 0 (a flat element's correction is zero, docs/shells.md
  /// "ELFORM 10"); edge_shear: the edge-sampled transverse shear (shell_edge_shear_rates and
  /// _moments where shell_edge_shear() is active), as the scalar path.
  bool warping = false, edge_shear = false;
  /// angle: the points' material angles (ShellLanes::pc, ps; the shell group's any_angle);
  /// composite: every point *MAT_054/055 with ALPH <= 0, no EPSR (ShellBatchPoint::comp), else *MAT_ELASTIC
  bool angle = false, composite = false;
  /// angle: every element of the group has the same material angle at point k (no element BETA
  /// or AOPT axis that differs): pc0[k], ps0[k], not kept per element (fill_lane_angles)
  bool angle_uniform = false;
  Real pc0[kShellBatchMaxNip] = {}, ps0[kShellBatchMaxNip] = {};
};

struct alignas(64) ShellLanes {
  // inputs
  Real x[3][4][kShellLanes], v[3][4][kShellLanes], w[3][4][kShellLanes];
  Real t0[kShellLanes], mass[kShellLanes], area0[kShellLanes];
  // in/out
  Real t[kShellLanes];
  Real sig[kShellBatchMaxNip][5][kShellLanes];
  Real strain[6][kShellLanes];
  Real qhg[5][kShellLanes], qdrill[4][kShellLanes];
  Real ie[kShellLanes], he[kShellLanes];
  Real pc[kShellBatchMaxNip][kShellLanes], ps[kShellBatchMaxNip][kShellLanes];  ///< angle: cos, sin per point
  // composite groups: history (shell_composite.hpp layout), point failed (0/1), crashfront (0/1)
  Real hist[kShellBatchMaxNip][kernels::material::kShellCompositeHistory][kShellLanes];
  Real failed[kShellBatchMaxNip][kShellLanes];
  Real crash[kShellLanes];
  // outputs
  Real res[8][kShellLanes];
  Real f[24][kShellLanes];  ///< per corner: force (3), moment (3), global frame
  Real dte[kShellLanes];
  Real dtc[kShellLanes];     ///< the element step before the area bound (TFAIL's)
  Real ok[kShellLanes];      ///< 1 where both geometries are valid, the corners convex, (ELFORM 10,
                             ///< BWC = 1) the element flat at both geometries and (composite) no
                             ///< mode or point failed in this cycle and some point is intact
  Real finite[kShellLanes];  ///< 1 where every force and moment is finite
};

/// The element state of a batch in ShellLanes, as contiguous spans of whole lane rows
/// (kShellLanes Reals each): calls f(first Real, rows, input) for t, t0, mass, area0, ie, he
/// (one row each, in this order: rows kLaneRowIe and kLaneRowHe), strain, qhg, qdrill, res
/// (output only), sig, pc and ps (angle, unless angle_uniform), and per point the accumulated
/// strains of hist (slots kCompEpsAA..; composite), for p's np points. The shell stage keeps the
/// state of batched groups in this layout between cycles (one block of lane_state_rows(p) rows
/// per batch: these lane_span_rows(p) rows, copied with memcpy, then for composite groups the
/// np rows of the points' failure flags, pack_lane_flags).
template <class L, class F>
void for_each_lane_span(const ShellBatchParams& p, L& lanes, F&& f) {
  f(lanes.t, 1, true);
  f(lanes.t0, 1, true);
  f(lanes.mass, 1, true);
  f(lanes.area0, 1, true);
  f(lanes.ie, 1, true);
  f(lanes.he, 1, true);
  f(&lanes.strain[0][0], 6, true);
  f(&lanes.qhg[0][0], 5, true);
  f(&lanes.qdrill[0][0], 4, true);
  f(&lanes.res[0][0], 8, false);
  f(&lanes.sig[0][0][0], 5 * p.np, true);
  if (p.angle && !p.angle_uniform) {
    f(&lanes.pc[0][0], p.np, true);
    f(&lanes.ps[0][0], p.np, true);
  }
  if (p.composite)
    for (int k = 0; k < p.np; ++k)
      f(&lanes.hist[k][kernels::material::kCompEpsAA][0], kernels::material::kCompBatchStrains, true);
}
constexpr int kLaneRowIe = 4, kLaneRowHe = 5;  ///< rows of ie and he in for_each_lane_span's order

/// Lane rows of for_each_lane_span's spans.
inline int lane_span_rows(const ShellBatchParams& p) {
  namespace km = kernels::material;
  return 6 + 6 + 5 + 4 + 8 + 5 * p.np + (p.angle && !p.angle_uniform ? 2 * p.np : 0) +
         (p.composite ? km::kCompBatchStrains * p.np : 0);
}
/// Lane rows of a batch's state: the spans, then (composite) one row of flags per point.
inline int lane_state_rows(const ShellBatchParams& p) { return lane_span_rows(p) + (p.composite ? p.np : 0); }

/// Composite groups: the failure flags of each point (history slots 0 .. kCompFailed and failed,
/// each 0 or 1) as the bits of one Real per lane, row k for point k (np rows), and back.
inline void pack_lane_flags(const ShellBatchParams& p, const ShellLanes& L, Real* rows) {
  namespace km = kernels::material;
  for (int k = 0; k < p.np; ++k)
    for (int l = 0; l < kShellLanes; ++l) {
      unsigned b = L.failed[k][l] != 0 ? 1u << (km::kCompFailed + 1) : 0u;
      for (int i = 0; i <= km::kCompFailed; ++i)
        if (L.hist[k][i][l] != 0) b |= 1u << i;
      rows[k * kShellLanes + l] = static_cast<Real>(b);
    }
}
inline void unpack_lane_flags(const ShellBatchParams& p, const Real* rows, ShellLanes& L) {
  namespace km = kernels::material;
  for (int k = 0; k < p.np; ++k)
    for (int l = 0; l < kShellLanes; ++l) {
      const unsigned b = static_cast<unsigned>(rows[k * kShellLanes + l]);
      for (int i = 0; i <= km::kCompFailed; ++i) L.hist[k][i][l] = (b >> i) & 1u ? 1.0 : 0.0;
      L.failed[k][l] = (b >> (km::kCompFailed + 1)) & 1u ? 1.0 : 0.0;
    }
}
/// angle_uniform groups: the points' cosines and sines in every lane.
inline void fill_lane_angles(const ShellBatchParams& p, ShellLanes& L) {
  if (!p.angle || !p.angle_uniform) return;
  for (int k = 0; k < p.np; ++k)
    for (int l = 0; l < kShellLanes; ++l) {
      L.pc[k][l] = p.pc0[k];
      L.ps[k][l] = p.ps0[k];
    }
}

/// Advances lanes [0, n) by one cycle. Lanes [n, kShellLanes) are overwritten (copies of lane
/// n - 1: every lane loop runs all kShellLanes lanes).
void shell_elastic_batch(const ShellBatchParams& p, int n, ShellLanes& L);

/// Selects the batch kernel for the shell groups it takes (default on, off where the
/// environment sets PONTOON_SHELL_SCALAR to a non-empty value other than "0") or the scalar
/// element loop for all (reference path, used by tests to compare the two).
void set_shell_batch_path(bool on);
bool shell_batch_path();

}  // namespace pontoon::fem
