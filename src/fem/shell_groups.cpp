// SPDX-License-Identifier: MIT
/// @file
/// @brief Grouping of deformable shells and resolution of section, layup and layer materials.
#include "fem/shell_groups.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "kernels/element/shell_bt.hpp"
#include "kernels/material/shell_plastic.hpp"
#include "model/builder.hpp"
#include "model/material_point.hpp"
#include "model/model.hpp"

namespace pontoon::fem {

namespace km = kernels::material;
using model::MaterialKind;

bool is_deformable_shell_part(const model::Model& m, Index p) {
  const auto& part = m.parts[p];
  if (part.composite) {
    for (const auto& ply : part.plies)
      if (ply.material >= 0 && m.materials[ply.material].kind != MaterialKind::Rigid) return true;
    return false;
  }
  return part.material >= 0 && m.materials[part.material].kind != MaterialKind::Rigid;
}

namespace {

constexpr Real kDeg = M_PI / 180;

/// Fills point p's material; false (with an error) if the material has no shell layer law.
bool resolve_point_material(const model::Model& m, Index mi, Id part_id, ShellPoint& p, std::vector<std::string>& errors) {
  if (mi < 0) {
    errors.push_back(fmt::format("part {}: a shell layer has no material", part_id));
    return false;
  }
  if (!model::resolve_material_point(m, mi, part_id, km::StressState::PlaneStress, "shell elements", p, errors))
    return false;
  if (p.law == km::Law::CompositeDamage) {
    const auto& cd = std::get<km::CompositeDamageParams>(m.materials[mi].params);
    p.aopt = cd.aopt;
    p.a = Vec3(cd.a[0], cd.a[1], cd.a[2]);
    p.v = Vec3(cd.v[0], cd.v[1], cd.v[2]);
    p.mangle = cd.mangle * kDeg;
    if (p.aopt != 0 && p.aopt != 2 && p.aopt != 3) {
      errors.push_back(fmt::format("part {}: AOPT = {} of material {} is not simulated on shells (0, 2, 3 are)", part_id,
                                   p.aopt, m.materials[mi].id));
      return false;
    }
  }
  return true;
}

/// Points of a layup of plies (one point per ply at its mid-thickness, weight = ply thickness).
bool ply_points(const model::Model& m, const std::vector<model::Ply>& plies, Id part_id, std::vector<ShellPoint>& pts,
                std::vector<std::string>& errors) {
  Real total = 0;
  for (const auto& ply : plies) total += ply.thickness;
  if (!(total > 0)) {
    errors.push_back(fmt::format("part {}: the plies have no thickness", part_id));
    return false;
  }
  Real z = -0.5;  // bottom surface, as a fraction of the thickness
  bool ok = true;
  for (const auto& ply : plies) {
    ShellPoint p;
    p.wf = ply.thickness / total;
    p.zf = z + 0.5 * p.wf;
    z += p.wf;
    p.angle = ply.beta * kDeg;
    ok = resolve_point_material(m, ply.material, part_id, p, errors) && ok;
    pts.push_back(p);
  }
  return ok;
}

}  // namespace

namespace {

/// Plane-stress modulus along the element's x (dir 0) or y (dir 1) axis and transverse shear
/// modulus in xz (dir 0) or yz (dir 1) of one point, from its ply angle.
std::pair<Real, Real> point_moduli(const ShellPoint& p, int dir) {
  const Real c = std::cos(p.angle), s = std::sin(p.angle);
  if (p.law == km::Law::CompositeDamage) {
    const auto& k = p.comp;
    const Real c2 = c * c, s2 = s * s;
    const Real mix = 2 * (k.q12 + 2 * k.q66) * s2 * c2;
    const Real ex = dir == 0 ? k.q11 * c2 * c2 + mix + k.q22 * s2 * s2 : k.q11 * s2 * s2 + mix + k.q22 * c2 * c2;
    // transverse shear: a-z (GCA) and b-z (GBC) moduli seen along x or y
    const Real gz = dir == 0 ? c2 * k.gca + s2 * k.gbc : s2 * k.gca + c2 * k.gbc;
    return {ex, gz};
  }
  const Real e = p.elastic.e, nu = p.elastic.pr;
  return {e / (1 - nu * nu), e / (2 * (1 + nu))};
}

/// True when the points differ in material or angle (a laminate).
bool layered(const std::vector<ShellPoint>& pts) {
  for (const auto& p : pts)
    if (p.material != pts.front().material || p.angle != pts.front().angle) return true;
  return false;
}

}  // namespace

/// The transverse shear correction factor of laminated plate theory: with the shear stress of
/// cylindrical bending from equilibrium, tau(z) = Q / D int_z^top E(zeta) (zeta - z0) dzeta, the
/// factor that gives the one-strain shear stiffness k int G dz the same shear energy,
/// k = Q^2 / (int G dz int tau^2 / G dz) (5/6 for a homogeneous section). Plies are the
/// points' thickness intervals; evaluated along x and y and averaged.
Real laminate_shear_factor(const std::vector<ShellPoint>& pts) {
  constexpr int kSub = 64;  // midpoint sub-intervals per ply
  Real sum = 0;
  for (int dir = 0; dir < 2; ++dir) {
    Real ez = 0, e0 = 0, gint = 0;
    for (const auto& p : pts) {
      const auto [e, g] = point_moduli(p, dir);
      e0 += e * p.wf;
      ez += e * p.wf * p.zf;
      gint += g * p.wf;
    }
    const Real z0 = ez / e0;
    Real d = 0;
    for (const auto& p : pts) {
      const Real e = point_moduli(p, dir).first;
      const Real a = p.zf - 0.5 * p.wf - z0, b = p.zf + 0.5 * p.wf - z0;
      d += e * (b * b * b - a * a * a) / 3;
    }
    // integrate tau^2 / G from the top down (points are bottom to top)
    Real first_moment = 0, energy = 0;
    for (auto it = pts.rbegin(); it != pts.rend(); ++it) {
      const auto [e, g] = point_moduli(*it, dir);
      const Real top = it->zf + 0.5 * it->wf - z0, h = it->wf / kSub;
      for (int k = 0; k < kSub; ++k) {
        const Real z = top - (k + 0.5) * h;
        // tau at z: the first moment about z0 of the section above z (plies above, then this one)
        const Real tau = (first_moment + e * (top * top - z * z) / 2) / d;
        energy += tau * tau / g * h;
      }
      first_moment += e * (top * top - (top - it->wf) * (top - it->wf)) / 2;
    }
    sum += 1 / (gint * energy);
  }
  return 0.5 * sum;
}

void build_shell_groups(const model::Model& m, std::vector<ShellGroup>& groups, ShellElementState& es,
                        std::vector<std::string>& errors, std::vector<std::string>* /*warnings*/) {
  const auto& sh = m.shells;
  std::vector<Index> layup_of(sh.size(), kInvalidIndex);
  for (std::size_t k = 0; k < m.shell_layups.size(); ++k)
    if (m.shell_layups[k].shell >= 0) layup_of[m.shell_layups[k].shell] = static_cast<Index>(k);
  // Group keys: (part, layup or -1, *ELEMENT_SHELL_OFFSET given, its OFFSET); element order
  // within a group is model order.
  std::map<std::tuple<Index, Index, bool, Real>, std::vector<Index>> by_key;
  for (std::size_t e = 0; e < sh.size(); ++e) {
    const Index p = sh.part[e];
    if (p < 0 || !is_deformable_shell_part(m, p)) continue;
    const bool off = e < sh.offset.size() && !std::isnan(sh.offset[e]);
    by_key[{p, layup_of[e], off, off ? sh.offset[e] : Real(0)}].push_back(static_cast<Index>(e));
  }
  for (const auto& [key4, elems] : by_key) {
    const std::pair<Index, Index> key{std::get<0>(key4), std::get<1>(key4)};
    // the element's OFFSET (*ELEMENT_SHELL_OFFSET or _OFFSET_COMPOSITE) replaces NLOC's offset,
    // as in LS-DYNA ("alternatively, the offset can be given by the OFFSET option")
    bool offset_given = std::get<2>(key4);
    const auto& part = m.parts[key.first];
    ShellGroup g;
    g.part = key.first;
    g.part_id = part.id;
    const model::ShellSection* sec = nullptr;
    if (part.section >= 0) sec = std::get_if<model::ShellSection>(&m.sections[part.section].data);
    if (!sec) {
      errors.push_back(fmt::format("part {}: shell elements need a *SECTION_SHELL", part.id));
      continue;
    }
    g.elform = sec->elform == 0 ? 2 : sec->elform;
    if (g.elform != 2 && g.elform != 10 && g.elform != 16) {
      errors.push_back(fmt::format("part {}: shell ELFORM {} is not simulated (ELFORM 2, Belytschko-Tsay, 10, "
                                   "Belytschko-Wong-Chiang, and 16, fully integrated, are)", part.id, g.elform));
      continue;
    }
    // ELFORM 16: 2 x 2 in-plane Gauss points, each with the section's points through the thickness
    g.gauss = g.elform == 16 ? 4 : 1;
    // ELFORM 10, and ELFORM 2 with *CONTROL_SHELL BWC = 1: the warping correction of
    // Belytschko, Wong & Chiang (kernels/element/shell_bwc.hpp, docs/shells.md)
    // and the edge-sampled transverse shear of ELFORM 10
    g.warping = g.elform == 10 || (g.elform == 2 && m.shell_control.bwc == 1);
    g.edge_shear = g.elform == 10;
    if (sec->qr != 0) {
      errors.push_back(fmt::format("part {}: *SECTION_SHELL QR/IRID = {} is not simulated (0, Gauss, is)", part.id, sec->qr));
      continue;
    }
    g.kappa = sec->shrf > 0 ? sec->shrf : 1;
    g.marea = sec->marea;
    bool ok = true;
    if (key.second >= 0) {
      const auto& lu = m.shell_layups[key.second];
      ok = ply_points(m, lu.plies, part.id, g.points, errors);
      g.offset = lu.offset;
      offset_given = offset_given || lu.offset_given;
    } else if (part.composite) {
      ok = ply_points(m, part.plies, part.id, g.points, errors);
    } else {
      const int nip = sec->nip == 0 ? 2 : sec->nip;
      if (nip < 1 || nip > 10) {
        errors.push_back(fmt::format("part {}: *SECTION_SHELL NIP = {} is not simulated (1 to 10 Gauss points are)", part.id, nip));
        continue;
      }
      Real xi[10], wt[10];
      kernels::element::gauss_legendre(nip, xi, wt);
      for (int k = 0; k < nip; ++k) {
        ShellPoint p;
        p.zf = 0.5 * xi[k];
        p.wf = 0.5 * wt[k];
        if (sec->icomp == 1) {
          if (static_cast<int>(sec->bi.size()) < nip) {
            errors.push_back(fmt::format("part {}: ICOMP = 1 needs {} angles BI, {} given", part.id, nip, sec->bi.size()));
            ok = false;
            break;
          }
          p.angle = sec->bi[k] * kDeg;
        }
        ok = resolve_point_material(m, part.material, part.id, p, errors) && ok;
        g.points.push_back(p);
      }
    }
    if (!ok) continue;
    // NLOC: the reference surface (the nodes) lies at the top (1), middle (0), bottom (-1) of
    // the shell; the mid-surface is then at z = -NLOC t / 2.
    // *CONTROL_SHELL LAMSHT = 1: the transverse shear factor of the laminate (replacing SHRF) for
    // sections whose points differ in material or angle (docs/shells.md, "LAMSHT").
    if (m.shell_control.lamsht == 1 && layered(g.points)) g.kappa = laminate_shear_factor(g.points);
    if (std::get<2>(key4)) g.offset = std::get<3>(key4);
    if (!offset_given)
      for (auto& p : g.points) p.zf -= 0.5 * sec->nloc;
    for (const auto& p : g.points) {
      g.rho_mean += p.wf * p.rho;
      g.wave_modulus = std::max(g.wave_modulus, km::wave_modulus(p, km::StressState::PlaneStress));
      g.e_mean += p.wf * p.elastic.e;
      g.g_mean += p.wf * (p.law == km::Law::CompositeDamage ? p.comp.gab
                                                                : p.elastic.e / (2 * (1 + p.elastic.pr)));
      if (p.angle != 0) g.any_angle = true;
    }
    for (auto& p : g.points) {
      p.hist = g.history;
      g.history += km::history_count(p.law, km::StressState::PlaneStress);
      if (p.law == km::Law::CompositeDamage) {
        const auto& cd = std::get<km::CompositeDamageParams>(m.materials[p.material].params);
        g.tfail = std::max(g.tfail, cd.tfail);
        if (std::abs(cd.pfl) < g.pfl) {
          g.pfl = std::abs(cd.pfl);
          g.pfl_all_inplane = cd.pfl < 0;
        }
      }
      if (km::can_fail(p)) g.can_fail = true;
    }
    if (!(g.rho_mean > 0)) {
      errors.push_back(fmt::format("part {}: shell density is not positive", part.id));
      continue;
    }
    const model::Hourglass& hg = part.hourglass >= 0 ? m.hourglass[part.hourglass] : m.hourglass_default;
    g.ihq = hg.ihq == 0 ? 1 : hg.ihq;
    g.qm = hg.qm;
    g.qb = hg.qb;
    g.qw = hg.qw;
    if (g.gauss == 1 && (g.ihq < 1 || g.ihq > 6)) {
      // ELFORM 16 has no hourglass modes and no hourglass control: IHQ 8 is its warping
      // stiffness (the full projection, shell_fi.hpp), other IHQ values act as nothing, as in LS-DYNA
      errors.push_back(fmt::format("part {}: hourglass IHQ {} is not simulated for shells (1-6 are)", part.id, g.ihq));
      continue;
    }
    g.first = static_cast<Index>(es.size());
    g.count = static_cast<Index>(elems.size());
    const Index gi = static_cast<Index>(groups.size());
    const Index npts = static_cast<Index>(g.points.size());
    for (Index e : elems) {
      const auto& c = sh.nodes[e];
      const bool tri = c[2] == c[3];
      std::array<Vec3, 4> X;
      for (int a = 0; a < 4; ++a) X[a] = m.nodes.x[c[a]];
      if (tri && g.gauss > 1) {
        errors.push_back(fmt::format("shell element {} (part {}): a triangle with ELFORM 16 is not simulated (the "
                                     "fully integrated element is a quadrilateral; ELFORM 2 and 10 take triangles)",
                                     sh.id[e], part.id));
        ok = false;
        continue;
      }
      const auto geo = kernels::element::shell_geometry(X);
      const Real area = geo.valid ? geo.area : 0;
      if (!(area > 0)) {
        errors.push_back(fmt::format("shell element {} (part {}) has zero area", sh.id[e], part.id));
        ok = false;
        continue;
      }
      // Thickness: the mean of the nodal thicknesses (*ELEMENT_SHELL_THICKNESS THIC1..4, or
      // the section's T1..T4 where those are 0).
      Real tsum = 0;
      const int nn = tri ? 3 : 4;
      for (int a = 0; a < nn; ++a) {
        Real ta = e < static_cast<Index>(sh.thickness.size()) ? sh.thickness[e][a] : 0;
        if (!(ta > 0)) ta = sec->t[a];
        if (!(ta > 0)) ta = sec->t[0];
        tsum += ta;
      }
      const Real t = tsum / nn;
      if (!(t > 0)) {
        errors.push_back(fmt::format("shell element {} (part {}) has no thickness (T1 on *SECTION_SHELL)", sh.id[e], part.id));
        ok = false;
        continue;
      }
      es.id.push_back(sh.id[e]);
      es.model_index.push_back(e);
      es.nodes.push_back(c);
      es.triangle.push_back(tri ? 1 : 0);
      es.group.push_back(gi);
      es.t.push_back(t);
      es.t0.push_back(t);
      es.area0.push_back(area);
      es.mass.push_back((g.rho_mean * t + g.marea) * area);
      const Real beta = e < static_cast<Index>(sh.beta.size()) ? sh.beta[e] * kDeg : 0;
      if (beta != 0) g.any_angle = true;
      es.point_offset.push_back(static_cast<Index>(es.sigma.size()));
      es.history_offset.push_back(static_cast<Index>(es.history.size()));
      es.history.resize(es.history.size() + g.gauss * g.history, 0.0);
      es.eroded.push_back(0);
      es.dt0.push_back(0);
      std::vector<Real> angles(static_cast<std::size_t>(npts));
      for (Index k = 0; k < npts; ++k) {
        // total material angle: the layer's axis (AOPT, on the initial geometry), then BETA of
        // the element (or MANGLE where the element gives none; AOPT 0 and 3), then the ply / BI angle
        const ShellPoint& pt = g.points[k];
        Real axis = 0, elem = beta;
        if (pt.aopt == 2 || pt.aopt == 3) {
          axis = kernels::element::shell_aopt_angle(pt.aopt, pt.a, pt.v, geo.r);
          if (!std::isfinite(axis)) {
            errors.push_back(fmt::format("shell element {} (part {}): AOPT {} axis is normal to the shell", sh.id[e],
                                         part.id, pt.aopt));
            axis = 0;
          }
        }
        if (elem == 0 && pt.aopt != 2) elem = pt.mangle;
        if (axis != 0 || elem != 0) g.any_angle = true;
        angles[k] = axis + elem + pt.angle;
      }
      // points of in-plane point q (ELFORM 16: 4, else 1) at [o + q npts, o + (q + 1) npts)
      for (int q = 0; q < g.gauss; ++q)
        for (Index k = 0; k < npts; ++k) {
          es.sigma.push_back({0, 0, 0, 0, 0});
          es.point_failed.push_back(0);
          es.pc.push_back(std::cos(angles[k]));
          es.ps.push_back(std::sin(angles[k]));
        }
      es.strain.push_back({0, 0, 0, 0, 0, 0});
      es.resultant.push_back({0, 0, 0, 0, 0, 0, 0, 0});
      es.q_hg.push_back({0, 0, 0, 0, 0});
      es.q_drill.push_back({0, 0, 0, 0});
      es.internal_energy.push_back(0);
      es.hourglass_energy.push_back(0);
    }
    g.count = static_cast<Index>(es.size()) - g.first;
    groups.push_back(std::move(g));
  }
  es.point_offset.push_back(static_cast<Index>(es.sigma.size()));
  es.history_offset.push_back(static_cast<Index>(es.history.size()));
}

}  // namespace pontoon::fem
