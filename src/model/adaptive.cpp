// SPDX-License-Identifier: MIT
/// @file
/// @brief *DEFINE_ADAPTIVE_SOLID_TO_SPH with ICPL = 1, IOPT = 0: the SPH particles that are
/// bound to their parent solids from the start (the "hybrid elements" of docs/coupling.md) are
/// created here, as LS-DYNA creates them in its input phase: NQ^3 particles per parent hexahedron
/// at the centres of its isoparametric sub-cells, each with the parent's mass / NQ^3, in a new
/// part IPSPH with section ISSPH and the parent's material and EOS. Each particle gets a new node
/// (IDs after every node and element ID of the deck), as every *ELEMENT_SPH particle has one.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Dense>

#include "keyword/limits.hpp"
#include "model/binders/binder.hpp"

namespace pontoon::model::detail {
namespace {

constexpr const char* kKeyword = "*DEFINE_ADAPTIVE_SOLID_TO_SPH";

/// Natural coordinates of the hexahedron's corners, LS-DYNA order (face 1-2-3-4 at zeta = -1).
constexpr std::array<std::array<int, 3>, 8> kCorner = {{
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};

/// Volume of a trilinear hexahedron (2 x 2 x 2 Gauss points: exact for the trilinear map).
Real hex_volume(const std::array<Vec3, 8>& X) {
  const Real g = 1 / std::sqrt(Real(3));
  Real v = 0;
  for (int q = 0; q < 8; ++q) {
    const Real xi[3] = {kCorner[q][0] * g, kCorner[q][1] * g, kCorner[q][2] * g};
    Mat3 J = Mat3::Zero();
    for (int a = 0; a < 8; ++a) {
      Real dn[3];
      for (int d = 0; d < 3; ++d) {
        Real t = Real(0.125) * kCorner[a][d];
        for (int o = 0; o < 3; ++o)
          if (o != d) t *= 1 + kCorner[a][o] * xi[o];
        dn[d] = t;
      }
      for (int r = 0; r < 3; ++r)
        for (int d = 0; d < 3; ++d) J(r, d) += X[a][r] * dn[d];
    }
    v += J.determinant();
  }
  return v;
}

}  // namespace

void expand_adaptive_solid_to_sph(BuildContext& ctx) {
  Model& m = ctx.m;
  if (m.adaptive_solid_to_sph.empty()) return;
  // IDs after every node and element of the deck and after those of other generators.
  Id next_id = ctx.next_generated_id();
  for (auto& a : m.adaptive_solid_to_sph) {
    if (a.icpl != 1 || a.iopt != 0) {
      ctx.diag.ignored(a.loc, kKeyword, a.icpl != 1 ? "ICPL" : "IOPT",
                       fmt::format("ICPL = {}, IOPT = {}: only particles bound to their solids from the start "
                                   "(ICPL = 1, IOPT = 0) are simulated; the solids of IPID stay plain solids",
                                   a.icpl, a.iopt));
      continue;
    }
    if (a.target == kInvalidIndex || a.ipsph == 0) continue;  // reported by the binder
    const Index sec = m.section_index.find(a.issph);
    if (sec == kInvalidIndex || !std::holds_alternative<SphSection>(m.sections[sec].data)) continue;
    if (m.part_index.find(a.ipsph) != kInvalidIndex) continue;  // clash reported by the binder
    std::vector<Index> parts;
    if (a.is_part_set) parts = m.part_sets[a.target].parts;
    else parts.push_back(a.target);
    std::vector<std::uint8_t> is_parent(m.parts.size(), 0);
    Index mat = kInvalidIndex, eos = kInvalidIndex;
    for (Index p : parts) {
      if (p < 0 || p >= static_cast<Index>(m.parts.size())) continue;
      is_parent[p] = 1;
      if (mat == kInvalidIndex) { mat = m.parts[p].material; eos = m.parts[p].eos; }
      else if (m.parts[p].material != mat || m.parts[p].eos != eos)
        ctx.diag.ignored(a.loc, kKeyword, "IPID",
                         fmt::format("part {} has another material or EOS than the first part of IPID; the "
                                     "particles of part {} all use the first part's",
                                     m.parts[p].id, a.ipsph));
    }
    if (mat == kInvalidIndex) {
      ctx.diag.error(a.loc, kKeyword, "IPID", "the parts of IPID have no material");
      continue;
    }
    Real rho = m.materials[mat].density;
    if (const auto* np = std::get_if<kernels::material::NullParams>(&m.materials[mat].params); np && rho <= 0) rho = np->ro;
    std::vector<Index> parents;
    for (std::size_t e = 0; e < m.solids.size(); ++e) {
      const Index p = m.solids.part[e];
      if (p >= 0 && is_parent[p]) parents.push_back(static_cast<Index>(e));
    }
    if (parents.empty()) {
      ctx.diag.warning(a.loc, kKeyword, "IPID", "IPID has no solid elements: no particles are created");
      continue;
    }
    // The new part: section ISSPH, the parents' material and EOS.
    Part part;
    part.id = a.ipsph;
    part.title = fmt::format("SPH bound to the solids of {} {}", a.is_part_set ? "part set" : "part",
                             a.is_part_set ? m.part_sets[a.target].id : m.parts[a.target].id);
    part.section = sec;
    part.material = mat;
    part.eos = eos;
    part.loc = a.loc;
    const Index pi = static_cast<Index>(m.parts.size());
    m.parts.push_back(part);
    m.part_index.insert(a.ipsph, pi);
    ctx.part_eosid[pi] = eos != kInvalidIndex ? m.eos[eos].id : 0;

    const int nq = a.nq;
    const Real nq3 = Real(nq) * nq * nq;
    const std::uint64_t count = static_cast<std::uint64_t>(parents.size()) * static_cast<std::uint64_t>(nq) * nq * nq;
    if (count > 0 && count - 1 > keyword::id_span(next_id, std::numeric_limits<Id>::max())) {
      ctx.diag.error(a.loc, kKeyword, "IPSPH",
                     fmt::format("the {} generated particles need IDs from {} on, past the largest ID {}: lower the "
                                 "node and element IDs of the deck",
                                 count, next_id, std::numeric_limits<Id>::max()));
      continue;
    }
    a.sph_part = pi;
    a.first_particle = static_cast<Index>(m.sph.size());
    a.parents = parents;
    int bad = 0;
    for (Index e : parents) {
      std::array<Vec3, 8> X;
      for (int c = 0; c < 8; ++c) X[c] = m.nodes.x[m.solids.nodes[e][c]];
      const Real vol = hex_volume(X);
      if (!(vol > 0)) ++bad;
      const Real mass = rho * std::max(vol, Real(0)) / nq3;
      for (int k = 0; k < nq; ++k)
        for (int j = 0; j < nq; ++j)
          for (int i = 0; i < nq; ++i) {
            const Real xi[3] = {-1 + Real(2 * i + 1) / nq, -1 + Real(2 * j + 1) / nq, -1 + Real(2 * k + 1) / nq};
            Vec3 x = Vec3::Zero();
            for (int c = 0; c < 8; ++c)
              x += Real(0.125) * (1 + kCorner[c][0] * xi[0]) * (1 + kCorner[c][1] * xi[1]) * (1 + kCorner[c][2] * xi[2]) * X[c];
            const Id id = next_id++;
            const Index node = static_cast<Index>(m.nodes.id.size());
            m.nodes.id.push_back(id);
            m.nodes.x.push_back(x);
            m.nodes.tc.push_back(0);
            m.nodes.rc.push_back(0);
            m.nodes.index.insert(id, node);
            m.sph.index.insert(id, static_cast<Index>(m.sph.id.size()));
            m.sph.id.push_back(id);
            m.sph.node.push_back(node);
            m.sph.part.push_back(pi);
            m.sph.mass.push_back(mass > 0 ? mass : Real(1e-30));
          }
    }
    if (bad)
      ctx.diag.error(a.loc, kKeyword, "IPID", fmt::format("{} parent solids have a non-positive volume", bad));
  }
  ctx.generated_next = next_id;
}

}  // namespace pontoon::model::detail
