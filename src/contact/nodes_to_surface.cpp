// SPDX-License-Identifier: MIT
/// @file
/// @brief SPH particles against shell / solid segments: pair search, penalty, friction, rcforc.
#include "contact/nodes_to_surface.hpp"
#include "contact/surface_to_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "contact/stage_checks.hpp"
#include "core/diagnostics.hpp"
#include "kernels/contact/penalty.hpp"
#include "model/model.hpp"
#include "state/particles.hpp"
#include "state/state.hpp"

namespace pontoon::contact {

namespace kc = kernels::contact;

namespace {

/// Loops shorter than this run serially (a parallel region costs more than the work).
std::int64_t kParallelMin = 4096;

}  // namespace

struct NodesToSurfaceStage::Impl {
  // candidate particles, ascending dense particle index (orig)
  std::vector<Index> cand_orig, cand_storage, off;
  std::vector<std::int32_t> seg;   ///< pair -> segment
  std::vector<std::int8_t> side;   ///< pair -> remembered side (+1 / -1 of the segment normal, 0 unknown)
  std::vector<Vec3> ft;            ///< candidate -> tangential (friction) force
  struct Result {
    Index seg = -1;
    Real w[4] = {0, 0, 0, 0};
    Vec3 f = Vec3::Zero();
    Vec3 fd = Vec3::Zero();    ///< the viscous (VDC) part of f: its work is counted next cycle
    Vec3 vrel = Vec3::Zero();  ///< relative velocity v^{n-1/2} the force was computed with
    Real stored = 0, dissipated = 0, penetration = 0, mass = 0;
    /// Time-step terms: omega_p^2 = k / m_particle over the segments within reach (the
    /// particle's side of the spring), and the segment (near_seg, weights near_w, stiffness
    /// near_k) that loads the nodes now or within the skin: its k w goes into the nodes' sums.
    Real omega2 = 0, near_k = 0;
    Real near_w[4] = {0, 0, 0, 0};
    Index near_seg = -1;
    bool crossed = false;
  };
  std::vector<Result> res;
  std::vector<Index> inv;          ///< orig -> storage (rebuilt when the SPH stages re-sort)
  std::vector<std::int32_t> count; ///< scratch: candidate count per storage index
  std::vector<std::uint8_t> mark;  ///< scratch: master node marks for the rcforc mass
  std::vector<Index> touched;      ///< scratch: marked nodes
  std::vector<Real> node_k;        ///< scratch: sum of k w of the springs on a node (time step)
  std::vector<Index> loaded;       ///< scratch: nodes with node_k > 0
  std::vector<Vec3> centre;        ///< segment -> centre of its nodes (this cycle)
  std::vector<Real> radius;        ///< segment -> largest node distance from the centre
};

void NodesToSurfaceStage::set_parallel_min(std::int64_t n) { kParallelMin = std::max<std::int64_t>(n, 0); }

bool supported(const model::Model& m, const model::Contact& c) {
  using model::SetType;
  if (c.kind != model::ContactKind::AutomaticNodesToSurface || m.sph.size() == 0) return false;
  auto sph_part = [&](Index p) { return p >= 0 && p < static_cast<Index>(m.parts.size()) && m.parts[p].element_kind == 3; };
  switch (c.sstyp) {
    case SetType::Part: return sph_part(c.ssid);
    case SetType::PartSet:
      if (c.ssid < 0) return false;
      for (Index p : m.part_sets[c.ssid].parts)
        if (sph_part(p)) return true;
      return false;
    case SetType::PartSetExempt:
    case SetType::All:
      for (std::size_t p = 0; p < m.parts.size(); ++p)
        if (sph_part(static_cast<Index>(p))) {
          if (c.sstyp == SetType::PartSetExempt && c.ssid >= 0) {
            const auto& ps = m.part_sets[c.ssid].parts;
            if (std::find(ps.begin(), ps.end(), static_cast<Index>(p)) != ps.end()) continue;
          }
          return true;
        }
      return false;
    case SetType::NodeSet: {
      if (c.ssid < 0) return false;
      std::vector<std::uint8_t> is_sph(m.nodes.size(), 0);
      for (Index nd : m.sph.node) is_sph[nd] = 1;
      for (Index nd : m.node_sets[c.ssid].nodes)
        if (is_sph[nd]) return true;
      return false;
    }
    case SetType::SegmentSet:
    case SetType::ShellSet:
      return false;
  }
  return false;
}

NodesToSurfaceStage::NodesToSurfaceStage(const model::Model& m, state::State& s, Index contact)
    : m_(m), s_(s), contact_(contact), impl_(std::make_unique<Impl>()) {
  const auto& c = m.contacts[contact];
  const Id cid = c.id != 0 ? c.id : static_cast<Id>(contact + 1);
  name_ = fmt::format("contact.nodes_to_surface.{}", cid);
  summary_.contact = cid;
  two_d_ = m.sph_control.idim == 2;
  surf_ = build_master_surface(m, c, two_d_);
  // tracked particles
  using model::SetType;
  const std::size_t np = m.sph.size();
  slave_.assign(np, 0);
  std::vector<std::uint8_t> part_mask(m.parts.size(), 0);
  switch (c.sstyp) {
    case SetType::Part: if (c.ssid >= 0) part_mask[c.ssid] = 1; break;
    case SetType::PartSet: if (c.ssid >= 0) for (Index p : m.part_sets[c.ssid].parts) part_mask[p] = 1; break;
    case SetType::PartSetExempt:
    case SetType::All:
      for (std::size_t p = 0; p < m.parts.size(); ++p) part_mask[p] = 1;
      if (c.sstyp == SetType::PartSetExempt && c.ssid >= 0)
        for (Index p : m.part_sets[c.ssid].parts) part_mask[p] = 0;
      break;
    default: break;
  }
  if (c.sstyp == SetType::NodeSet && c.ssid >= 0) {
    std::vector<std::uint8_t> in_set(m.nodes.size(), 0);
    for (Index nd : m.node_sets[c.ssid].nodes) in_set[nd] = 1;
    for (std::size_t i = 0; i < np; ++i) slave_[i] = in_set[m.sph.node[i]];
  } else {
    for (std::size_t i = 0; i < np; ++i) slave_[i] = part_mask[m.sph.part[i]];
  }
  if (c.sboxid >= 0) {
    const auto& b = m.boxes[c.sboxid];
    for (std::size_t i = 0; i < np; ++i) {
      const Vec3& x = m.nodes.x[m.sph.node[i]];
      if ((x.array() < b.min.array()).any() || (x.array() > b.max.array()).any()) slave_[i] = 0;
    }
  }
  keep_segments_in_box(surf_, m, c.mboxid);
  if (surf_.segments.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(fmt::format("contact {}: too many reference segments", cid));
}

NodesToSurfaceStage::~NodesToSurfaceStage() = default;

void NodesToSurfaceStage::initialize(state::StepContext&) {
  const auto& c = m_.contacts[contact_];
  radius_.assign(m_.sph.size(), 0);
  r_max_ = 0;
  if (s_.particles) {
    const auto& ps = *s_.particles;
    const Real sfst = c.sfst > 0 ? c.sfst : Real(1);
    for (std::size_t k = 0; k < ps.size(); ++k) {
      const Index o = ps.orig[k];
      if (!slave_[o]) continue;
      Real thick = std::abs(c.sst);
      if (thick <= 0) {
        // half the particle spacing: spacing = (volume)^(1/dim)
        Real vol = 0;
        if (ps.mass[k] > 0 && ps.rho[k] > 0) vol = ps.mass[k] / ps.rho[k];
        else if (m_.sph.mass[o] < 0) vol = -m_.sph.mass[o];
        else {
          const Index mi = m_.parts[m_.sph.part[o]].material;
          const Real rho0 = mi >= 0 ? m_.materials[mi].density : 0;
          if (rho0 > 0) vol = std::abs(m_.sph.mass[o]) / rho0;
        }
        thick = vol > 0 ? std::pow(vol, Real(1) / (ps.dim == 2 ? 2 : 3)) : 0;
      }
      radius_[o] = 0.5 * thick * sfst;
      r_max_ = std::max(r_max_, radius_[o]);
    }
  }
  Real off_max = 0, size_mean = 0;
  const auto& nm = s_.nodes.mass;
  for (auto& sg : surf_.segments) {
    off_max = std::max(off_max, sg.offset);
    Real mmin = 0;
    for (Index nd : sg.nodes)
      if (static_cast<std::size_t>(nd) < nm.size() && nm[nd] > 0 && !(s_.nodes.flags[nd] & state::kNodeRigid))
        mmin = mmin > 0 ? std::min(mmin, nm[nd]) : nm[nd];
    sg.m_min = mmin;
    size_mean += std::sqrt(std::max(sg.area, Real(0)));
  }
  if (!surf_.segments.empty()) size_mean /= static_cast<Real>(surf_.segments.size());
  skin_ = r_max_ + off_max;
  if (skin_ <= 0) skin_ = 0.1 * size_mean;
  if (skin_ <= 0) skin_ = 1e-6;
  built_ = false;
  disp_ = 0;
  dt_c_ = 0;
  stored_ = dissipated_ = 0;
  dtp_last_ = 0;
}

Real NodesToSurfaceStage::stiffness(Index seg, Real m_particle, Real dt_c) const {
  const auto& c = m_.contacts[contact_];
  const Segment& s = surf_.segments[seg];
  const Real m_star = s.m_min > 0 ? std::min(m_particle, s.m_min) : m_particle;
  const Real slsfac = m_.contact_control.slsfac > 0 ? m_.contact_control.slsfac : Real(0.1);
  switch (c.soft) {
    case 1: return std::max(s.k0, kc::soft_constraint(c.sofscl, m_star, dt_c));
    case 2: return kc::segment_based(slsfac * c.sfs * c.sfm, m_particle, s.m_min, dt_c);
    default: return s.k0 > 0 ? s.k0 : kc::soft_constraint(c.sofscl, m_star, dt_c);
  }
}

void NodesToSurfaceStage::rebuild() {
  auto& I = *impl_;
  const auto& ps = *s_.particles;
  const auto& x = s_.nodes.x;
  const std::size_t ns = surf_.segments.size();
  std::vector<Aabb> boxes(ns);
  for (std::size_t g = 0; g < ns; ++g) {
    const auto& sg = surf_.segments[g];
    for (Index nd : sg.nodes) boxes[g].add(x[nd]);
    boxes[g].inflate(sg.offset + r_max_ + skin_);
  }
  grid_.build(boxes, two_d_);
  const auto n = static_cast<std::int64_t>(ps.size());
  I.count.assign(static_cast<std::size_t>(n), 0);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::int64_t k = 0; k < n; ++k) {
    if (ps.active[k] == state::kParticleInactive || !slave_[ps.orig[k]]) continue;
    std::int32_t cnt = 0;
    grid_.query(ps.x[k], [&](Index) { ++cnt; });
    I.count[k] = cnt;
  }
  std::vector<std::pair<Index, Index>> cand;  // (orig, storage)
  for (std::int64_t k = 0; k < n; ++k)
    if (I.count[k] > 0) cand.emplace_back(ps.orig[k], k);
  std::sort(cand.begin(), cand.end());
  const auto nc = static_cast<std::int64_t>(cand.size());
  std::vector<Index> orig(cand.size()), stor(cand.size()), off(cand.size() + 1, 0);
  for (std::int64_t j = 0; j < nc; ++j) {
    orig[j] = cand[j].first;
    stor[j] = cand[j].second;
    off[j + 1] = off[j] + I.count[stor[j]];
  }
  std::vector<std::int32_t> seg(static_cast<std::size_t>(off[nc]));
  std::vector<std::int8_t> side(seg.size(), 1);
  std::vector<Vec3> ft(cand.size(), Vec3::Zero());
  std::vector<Impl::Result> res(cand.size());
#pragma omp parallel for schedule(static) if (nc > kParallelMin / 8)
  for (std::int64_t j = 0; j < nc; ++j) {
    const Vec3 p = ps.x[stor[j]];
    Index q = off[j];
    grid_.query(p, [&](Index g) { seg[q++] = static_cast<std::int32_t>(g); });
    // carry the remembered sides and the friction force of pairs that survive the rebuild
    const auto it = std::lower_bound(I.cand_orig.begin(), I.cand_orig.end(), orig[j]);
    const bool had = it != I.cand_orig.end() && *it == orig[j];
    const Index oj = had ? static_cast<Index>(it - I.cand_orig.begin()) : -1;
    if (had) {
      ft[j] = I.ft[oj];
      res[j] = I.res[oj];  // last cycle's contact: its damping work is still to be counted
    }
    for (Index k = off[j]; k < off[j + 1]; ++k) {
      bool found = false;
      if (had) {
        const auto b = I.seg.begin() + I.off[oj], e = I.seg.begin() + I.off[oj + 1];
        const auto f = std::lower_bound(b, e, seg[k]);
        if (f != e && *f == seg[k]) {
          side[k] = I.side[static_cast<std::size_t>(f - I.seg.begin())];
          found = true;
        }
      }
      if (!found) side[k] = side_of(probe(surf_.segments[seg[k]], x, p, two_d_).sd);
    }
  }
  I.cand_orig = std::move(orig);
  I.cand_storage = std::move(stor);
  I.off = std::move(off);
  I.seg = std::move(seg);
  I.side = std::move(side);
  I.ft = std::move(ft);
  I.res = std::move(res);
  built_ = true;
  disp_ = 0;
}

void NodesToSurfaceStage::refresh_storage_map() {
  auto& I = *impl_;
  const auto& ps = *s_.particles;
  const auto n = ps.size();
  bool ok = true;
  for (std::size_t j = 0; j < I.cand_orig.size() && ok; ++j)
    ok = static_cast<std::size_t>(I.cand_storage[j]) < n && ps.orig[I.cand_storage[j]] == I.cand_orig[j];
  if (ok) return;
  I.inv.assign(m_.sph.size(), -1);
  const auto nn = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
  for (std::int64_t k = 0; k < nn; ++k) I.inv[ps.orig[k]] = k;
  for (std::size_t j = 0; j < I.cand_orig.size(); ++j) I.cand_storage[j] = I.inv[I.cand_orig[j]];
}

void NodesToSurfaceStage::run(state::StepContext& ctx) {
  stats_ = CycleStats{};
  dt_bound_ = kInfinity;
  summary_.slave_force.setZero();
  summary_.master_force.setZero();
  summary_.slave_mass = summary_.master_mass = 0;
  stored_ = 0;
  if (!s_.particles || surf_.segments.empty()) return;
  auto& ps = *s_.particles;
  auto& nodes = s_.nodes;
  const auto& c = m_.contacts[contact_];
  auto& I = *impl_;
  const Real dtp = ctx.dt_prev;
  const Real dtv_prev = 0.5 * (dtp_last_ + dtp);  // dt_v of the last cycle's velocity update
  dtp_last_ = dtp;
  if (dtp > 0) dt_c_ = std::max(dt_c_, dtp);

  // Motion since the last pair build (x^n - x^{n-1} = dt_prev v^{n-1/2}).
  const auto n = static_cast<std::int64_t>(ps.size());
  Real vp = 0, vm = 0;
#pragma omp parallel for schedule(static) reduction(max : vp) if (n > kParallelMin)
  for (std::int64_t k = 0; k < n; ++k)
    if (ps.active[k] == state::kParticleActive && slave_[ps.orig[k]]) vp = std::max(vp, ps.v[k].norm());
  const auto nmn = static_cast<std::int64_t>(surf_.nodes.size());
#pragma omp parallel for schedule(static) reduction(max : vm) if (nmn > kParallelMin)
  for (std::int64_t i = 0; i < nmn; ++i) vm = std::max(vm, nodes.v[surf_.nodes[i]].norm());
  disp_ += dtp * (vp + vm);

  if (ctx.time < c.bt || ctx.time > c.dt) {
    std::fill(I.ft.begin(), I.ft.end(), Vec3::Zero());
    return;
  }
  if (!built_ || disp_ >= skin_) {
    rebuild();
    stats_.rebuilt = true;
  }
  refresh_storage_map();

  // Bounding spheres of the segments: pairs farther than radius + reach + skin are skipped and
  // their side forgotten (it is taken afresh when the particle comes back, still out of reach,
  // since a particle moves far less than the skin in one cycle).
  const auto nsg = static_cast<std::int64_t>(surf_.segments.size());
  I.centre.resize(surf_.segments.size());
  I.radius.resize(surf_.segments.size());
#pragma omp parallel for schedule(static) if (nsg > kParallelMin)
  for (std::int64_t g = 0; g < nsg; ++g) {
    const auto& sg = surf_.segments[g];
    Vec3 ctr = Vec3::Zero();
    for (Index nd : sg.nodes) ctr += 0.25 * nodes.x[nd];
    Real r2 = 0;
    for (Index nd : sg.nodes) r2 = std::max(r2, (nodes.x[nd] - ctr).squaredNorm());
    I.centre[g] = ctr;
    I.radius[g] = std::sqrt(r2);
  }
  const auto nc = static_cast<std::int64_t>(I.cand_orig.size());
  const Real dt_soft = c.soft == 2 ? (dtp > 0 ? dtp : dt_c_) : dt_c_;
  const bool friction = c.fs > 0 || c.fd > 0;
  const Real fsf = c.fsf > 0 ? c.fsf : Real(1);
  const auto& x = nodes.x;
  const auto& v = nodes.v;
#pragma omp parallel for schedule(static) if (nc > kParallelMin / 8)
  for (std::int64_t j = 0; j < nc; ++j) {
    Impl::Result r;
    const Index k = I.cand_storage[j];
    // Work of last cycle's damping force f_d^n, once v^{n+1/2} is known: central differences
    // change the kinetic energy by f^n . (v^{n-1/2} + v^{n+1/2}) / 2 dt_v, so that is the work
    // taken out. (Counting it with v^{n-1/2} alone lags by a step: 4-21 % energy errors in a
    // damped bounce at 1/20 of the spring's stable step.)
    {
      const Impl::Result& prev = I.res[j];
      if (prev.seg >= 0 && k >= 0 && prev.fd.squaredNorm() > 0) {
        const Segment& ps_seg = surf_.segments[prev.seg];
        Vec3 vq = Vec3::Zero();
        for (int i = 0; i < 4; ++i)
          if (prev.w[i] != 0) vq += prev.w[i] * v[ps_seg.nodes[i]];
        Vec3 vrel = ps.v[k] - vq;
        if (two_d_) vrel[2] = 0;
        r.dissipated -= prev.fd.dot(0.5 * (prev.vrel + vrel)) * dtv_prev;
      }
    }
    if (k < 0 || ps.active[k] != state::kParticleActive) {
      I.ft[j].setZero();
      I.res[j] = r;
      continue;
    }
    const Vec3 p = ps.x[k];
    const Real rad = radius_[I.cand_orig[j]];
    const Real mp = ps.mass[k];
    // Stable step, particle side: the stiffest spring this particle can meet before the next
    // cycle. Every segment within reach + skin counts, not only those it touches, so that a
    // particle entering contact does so under a step the spring can take (a step set by the SPH
    // alone can be many times the spring's: the first cycle of contact would then throw the
    // particle off). The node side (sum over the particles on a node) is added after the loop.
    Real omega2 = 0;
    Index near = -1;
    Probe np;
    Real near_gap = kInfinity;
    Index best = -1;
    Probe bp;
    Real best_dist = kInfinity, best_delta = 0;
    bool best_interior = false, best_crossed = false;
    Vec3 best_dir = Vec3::Zero();
    for (Index q = I.off[j]; q < I.off[j + 1]; ++q) {
      const Segment& sg = surf_.segments[I.seg[q]];
      const Real reach = rad + sg.offset;
      {
        Vec3 dc = p - I.centre[I.seg[q]];
        if (two_d_) dc[2] = 0;
        const Real lim = I.radius[I.seg[q]] + reach + skin_;
        if (dc.squaredNorm() > lim * lim) {
          I.side[q] = 0;
          continue;
        }
      }
      if (mp > 0) omega2 = std::max(omega2, stiffness(I.seg[q], mp, dt_soft) / mp);
      const Probe pr = probe(sg, x, p, two_d_);
      // nearest segment whose gap closes within the skin: it loads its nodes next (time step)
      {
        const Real gap = pr.dist - reach;
        if (gap < skin_ && (near < 0 || gap < near_gap)) {
          near = I.seg[q];
          np = pr;
          near_gap = gap;
        }
      }
      const bool interior = pr.edges == 0;
      // the remembered side: taken afresh around an edge and out of reach (shell_keep_side)
      shell_keep_side(pr, interior, reach, I.side[q]);
      const Real s = shell_side_sign(I.side[q]);
      Real delta;
      Vec3 dir;
      bool crossed = false;
      if (interior) {
        // over the segment: the gap on the remembered side (shell_interior_gap)
        crossed = s * pr.sd < 0;
        const ShellGap sgap = shell_interior_gap(pr, s, reach);
        delta = sgap.delta;
        dir = sgap.dir;
      } else {
        // beside the segment: rounded edge / corner
        delta = reach - pr.dist;
        dir = pr.dist > 1e-14 * (reach + 1e-300) ? Vec3(pr.d / pr.dist) : Vec3(s * pr.n);
      }
      shell_mark_side(I.side[q], delta);
      if (delta <= 0) continue;
      const bool better = pr.dist < best_dist || (pr.dist == best_dist && interior && !best_interior);
      if (best < 0 || better) {
        best = I.seg[q];
        bp = pr;
        best_dist = pr.dist;
        best_delta = delta;
        best_dir = dir;
        best_interior = interior;
        best_crossed = crossed;
      }
    }
    r.omega2 = omega2;
    if (near >= 0) {
      r.near_seg = near;
      r.near_k = stiffness(near, mp, dt_soft);
      for (int i = 0; i < 4; ++i) r.near_w[i] = np.w[i];
    }
    if (best < 0) {
      I.ft[j].setZero();
      I.res[j] = r;
      continue;
    }
    const Segment& sg = surf_.segments[best];
    if (two_d_) best_dir[2] = 0;
    {
      const Real l = best_dir.norm();
      if (l > 0) best_dir /= l;
    }
    const Real kpen = stiffness(best, mp, dt_soft);
    const Real m_eff = sg.m_min > 0 ? mp * sg.m_min / (mp + sg.m_min) : mp;
    Vec3 vq = Vec3::Zero();
    for (int i = 0; i < 4; ++i)
      if (bp.w[i] != 0) vq += bp.w[i] * v[sg.nodes[i]];
    const Vec3 vrel = ps.v[k] - vq;
    const Real vn = vrel.dot(best_dir);
    const Real cdamp = kc::viscous_damping(c.vdc, kpen, m_eff);
    const Real fn = std::max(Real(0), kpen * best_delta - cdamp * vn);
    Vec3 ft = Vec3::Zero();
    if (friction && kpen > 0) {
      const Vec3 vt = vrel - vn * best_dir;
      Real limit = fsf * kc::friction_coefficient(c.fs, c.fd, c.dc, vt.norm()) * fn;
      if (c.vc > 0) limit = std::min(limit, c.vc * sg.area);
      const auto upd = kc::friction_step(I.ft[j], best_dir, vt, kpen, dtp, limit);
      ft = upd.f;
      if (two_d_) ft[2] = 0;
      r.dissipated += upd.dissipated;
      r.stored += 0.5 * ft.squaredNorm() / kpen;
    }
    I.ft[j] = ft;
    r.seg = best;
    for (int i = 0; i < 4; ++i) r.w[i] = bp.w[i];
    r.near_seg = best;  // the segment it pushes is the one that loads the nodes
    r.near_k = kpen;
    for (int i = 0; i < 4; ++i) r.near_w[i] = bp.w[i];
    r.f = fn * best_dir + ft;
    if (two_d_) r.f[2] = 0;
    r.stored += 0.5 * kpen * best_delta * best_delta;
    // the damping force actually applied (less than c vn where fn was clamped at zero)
    r.fd = (fn - kpen * best_delta) * best_dir;
    r.vrel = vrel;
    r.penetration = best_delta;
    r.mass = mp;
    r.crossed = best_crossed;
    ps.f[k] += r.f;
    I.res[j] = r;
  }

  // Reactions on the segment nodes, in ascending particle order (deterministic).
  I.mark.resize(nodes.size(), 0);
  I.node_k.resize(nodes.size(), 0);
  auto& touched = I.touched;
  touched.clear();
  I.loaded.clear();
  Real omega2_p = 0;
  for (std::int64_t j = 0; j < nc; ++j) {
    const auto& r = I.res[j];
    dissipated_ += r.dissipated;  // also after the contact ended: last cycle's damping work
    omega2_p = std::max(omega2_p, r.omega2);
    if (r.near_seg >= 0 && r.near_k > 0) {
      const Segment& sn = surf_.segments[r.near_seg];
      for (int i = 0; i < 4; ++i) {
        if (r.near_w[i] == 0) continue;
        const Index nd = sn.nodes[i];
        if (I.node_k[nd] == 0) I.loaded.push_back(nd);
        I.node_k[nd] += r.near_w[i] * r.near_k;
      }
    }
    if (r.seg < 0) continue;
    const Segment& sg = surf_.segments[r.seg];
    for (int i = 0; i < 4; ++i) {
      if (r.w[i] == 0) continue;
      const Index nd = sg.nodes[i];
      nodes.f[nd] -= r.w[i] * r.f;
      if (!I.mark[nd]) { I.mark[nd] = 1; touched.push_back(nd); }
    }
    summary_.slave_force += r.f;
    summary_.master_force -= r.f;
    summary_.slave_mass += r.mass;
    stored_ += r.stored;
    ++stats_.in_contact;
    if (r.crossed) ++stats_.crossed;
    stats_.max_penetration = std::max(stats_.max_penetration, r.penetration);
  }
  for (Index nd : touched) {
    summary_.master_mass += nodes.mass[nd];
    I.mark[nd] = 0;
  }
  // Stable step of the springs (docs/contact.md, "Time step"): with K = sum_j k_j b_j b_j^T
  // (b_j = particle minus the closest point's weighted nodes), u'Ku <= (1 + e) sum_p k_p u_p^2
  // + (1 + 1/e) sum_i S_i u_i^2 with S_i = sum_j k_j w_ij (weights sum to 1), so the highest
  // frequency satisfies omega^2 <= max_p k_p / m_p + max_i S_i / m_i (exact for one particle on
  // one node). Nodes of rigid bodies and massless nodes add nothing (the body's mass is large).
  Real omega2_n = 0;
  for (Index nd : I.loaded) {
    const Real mn = nodes.mass[nd];
    if (mn > 0 && !(nodes.flags[nd] & state::kNodeRigid)) omega2_n = std::max(omega2_n, I.node_k[nd] / mn);
    I.node_k[nd] = 0;
  }
  const Real omega2 = omega2_p + omega2_n;
  dt_bound_ = omega2 > 0 ? 2 / std::sqrt(omega2) : kInfinity;
  stats_.candidates = I.cand_orig.size();
  stats_.pairs = I.seg.size();
}

state::DtBound NodesToSurfaceStage::stable_dt(const state::StepContext&) const {
  return contact_dt_bound(dt_bound_, summary_.contact);
}

void NodesToSurfaceStage::tally_energy(state::EnergyTally& e) const { e.sliding += stored_ + dissipated_; }

void NodesToSurfaceStage::contribute_history(state::HistorySample& h) const { h.contacts.push_back(summary_); }

std::string NodesToSurfaceStage::health_check(const state::StepContext& ctx) const {
  return contact_force_health(summary_, ctx);
}

bool ContactFactory::needed_by(const model::Model& m) const {
  for (const auto& c : m.contacts)
    if (supported(m, c)) return true;
  return false;
}

void ContactFactory::claim(const model::Model& m, state::Claims& c) const {
  for (std::size_t i = 0; i < m.contacts.size(); ++i)
    if (supported(m, m.contacts[i])) c.contact[i] = 1;
}

std::vector<std::unique_ptr<state::Stage>> ContactFactory::create(const model::Model& m, state::State& s) const {
  std::vector<std::unique_ptr<state::Stage>> out;
  for (std::size_t i = 0; i < m.contacts.size(); ++i)
    if (supported(m, m.contacts[i])) out.push_back(std::make_unique<NodesToSurfaceStage>(m, s, static_cast<Index>(i)));
  return out;
}

void register_stages(state::StageRegistry& reg) {
  reg.add(std::make_unique<ContactFactory>());
  reg.add(std::make_unique<SurfaceContactFactory>());
}

void NodesToSurfaceStage::restart(state::RestartArchive& a) {
  // the pair list with its remembered sides and friction forces, the grid it was found with, and
  // the energies: a continued run rebuilds the list when the run that never stopped does
  Impl& I = *impl_;
  a.all(I.cand_orig, I.cand_storage, I.off, I.seg, I.side, I.ft, I.res, I.inv, I.count, I.mark, I.touched, I.node_k,
        I.loaded, I.centre, I.radius);
  a.all(surf_.segments, surf_.nodes);
  grid_.restart(a);
  a.all(stats_, summary_, radius_, slave_, skin_, disp_, dt_c_, r_max_, stored_, dissipated_, dtp_last_, dt_bound_,
        dt_id_, built_, two_d_);
}

}  // namespace pontoon::contact
