// SPDX-License-Identifier: MIT
/// @file
/// @brief Reference ("master") surface of a contact: segments from shells, exterior solid faces
/// or segment sets, with their SOFT = 0 penalty stiffness, contact offset and free edges.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace pontoon::model { struct Model; struct Contact; }

namespace pontoon::contact {

/// One reference segment: a quadrilateral (n0 n1 n2 n3) or a triangle (n3 == n2), split for the
/// closest-point search into (n0 n1 n2) and (n0 n2 n3). Edge e joins nodes e and e+1 (mod 4);
/// a triangle has edges 0, 1 and 3 (n2-n0). In 2-D (IDIM = 2) a segment can also be a line
/// n0-n1 in the x-y plane (n2 = n3 = n1): an exterior edge of plane (plane-strain) elements;
/// its "edges" 0 and 1 are then its end points n0 and n1.
struct Segment {
  std::array<Index, 4> nodes{};
  bool triangle = false;
  bool line = false;
  bool shell = false;          ///< from a shell element (else a solid face or a bare segment)
  std::uint8_t free_edges = 0; ///< bit e: edge e belongs to no other segment of the surface
  Real k0 = 0;                 ///< SOFT = 0 stiffness, SLSFAC x SFS x SFM included
  Real offset = 0;             ///< half the reference contact thickness (shells), else 0
  Real area = 0;               ///< initial area (VC friction limit)
  Real m_min = 0;              ///< smallest positive nodal mass (0: none, i.e. rigid/massless)
  Id element = 0;              ///< owning element ID (0: not found)
  Index part = kInvalidIndex;  ///< owning element's dense part index
};

struct MasterSurface {
  std::vector<Segment> segments;
  std::vector<Index> nodes;    ///< distinct nodes of all segments, ascending
};

/// Bulk modulus used for the penalty stiffness of a part (0 when the material gives none):
/// E/PR of elastic, plastic, rigid (the *MAT_RIGID E/PR, as LS-DYNA) and composite materials;
/// YM/PR or the EOS (C1 or rho0 C^2) for *MAT_NULL.
Real part_bulk_modulus(const model::Model& m, Index part);

/// Closest point of p on a segment, with the quad's weights and the edges it lies on.
struct Probe {
  Vec3 q = Vec3::Zero();
  Real w[4] = {0, 0, 0, 0};
  Vec3 n = Vec3::UnitZ();  ///< unit normal of the triangle holding q (node-order orientation)
  Vec3 d = Vec3::Zero();   ///< p - q
  Real dist = 0;           ///< |p - q|
  Real sd = 0;             ///< (p - q) . n
  std::uint8_t edges = 0;  ///< bit e: q lies on segment edge e (0: interior)
};

/// Keeps the segments whose initial centre (mean of the four node entries) lies inside box
/// `box` (bounds included; SBBOXID / SABOXID) and recomputes the node list. box < 0: no-op.
void keep_segments_in_box(MasterSurface& s, const model::Model& m, Index box);

/// Side (+1 / -1) of a signed distance along a segment normal (0 counts as +1).
inline std::int8_t side_of(Real sd) { return sd < 0 ? std::int8_t(-1) : std::int8_t(1); }

/// Closest point of `p` on segment `s` with nodal coordinates `x` (quads: the nearer of the two
/// triangles). `two_d`: p is lifted to the segment's mid-z first (extruded 2-D shells).
Probe probe(const Segment& s, const std::vector<Vec3>& x, Vec3 p, bool two_d);

/// Whether the closest point of a probe over a shell segment lies on the quad's diagonal of a
/// folded segment (a fold hinge) rather than inside a triangle: p - q is off the triangle's
/// normal by more than round-off.
inline bool shell_on_fold(const Probe& pr, Real reach) {
  return pr.dist > std::abs(pr.sd) * (1 + 1e-9) + 1e-12 * reach;
}

/// The side of a node that a two-sided shell segment remembers, so that a node carried past
/// the mid-surface is pushed back: +1 / -1 of the segment normal, +2 / -2 when the pair was
/// within the reach at the last probe (shell_mark_side), 0 unknown. Taken afresh where the node
/// is free to be on either side: beside the segment (around an edge), when the pair is new, and
/// farther than the reach from the surface unless the pair touched at the last probe (a node
/// that did not pass through the contact zone has crossed nothing: the triangles of a folding
/// segment turn about it; at a fold hinge, shell_on_fold, also when it touched).
inline void shell_keep_side(const Probe& pr, bool interior, Real reach, std::int8_t& side) {
  const bool touched = side == 2 || side == -2;
  if ((!interior && pr.sd != 0) || side == 0 || (pr.dist > reach && (!touched || shell_on_fold(pr, reach))))
    side = side_of(pr.sd);
}

/// +1 / -1 of a remembered side (shell_keep_side).
inline Real shell_side_sign(std::int8_t side) { return side < 0 ? Real(-1) : Real(1); }

/// Records whether the pair touched (delta > 0) at this probe, keeping the side.
inline void shell_mark_side(std::int8_t& side, Real delta) {
  side = static_cast<std::int8_t>((side < 0 ? -1 : 1) * (delta > 0 ? 2 : 1));
}

/// Penetration and push direction of a node over a two-sided shell segment (the closest point
/// inside its outline), on the remembered side `s` (shell_keep_side), reach = the two half
/// thicknesses. Where the closest point lies inside a triangle, p - q is along its normal and
/// the gap is the signed distance s sd (delta = reach - s sd; a node carried past the
/// mid-surface, s sd < 0, is pushed back). At a fold hinge (shell_on_fold) the triangle's plane
/// no longer stands for the surface, and a node on its side is measured by the distance to the
/// surface (delta = reach - dist, along p - q), so that the push rises from zero as the node
/// comes within the reach (docs/contact.md, "Structural contact").
struct ShellGap {
  Real delta = 0;
  Vec3 dir = Vec3::UnitZ();
};
inline ShellGap shell_interior_gap(const Probe& pr, Real s, Real reach) {
  const Real ssd = s * pr.sd;
  ShellGap g{reach - ssd, s * pr.n};
  if (ssd >= 0 && shell_on_fold(pr, reach)) {
    g.delta = reach - pr.dist;
    g.dir = pr.d / pr.dist;
  }
  return g;
}

/// Builds the reference surface of contact `c` from the initial coordinates. `two_d`: the
/// particles are plane-strain (IDIM = 2); stiffness then uses in-plane lengths (docs/contact.md).
/// Throws pontoon::Error when the surface type is not supported.
MasterSurface build_master_surface(const model::Model& m, const model::Contact& c, bool two_d);

}  // namespace pontoon::contact
