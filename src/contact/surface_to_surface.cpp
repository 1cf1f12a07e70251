// SPDX-License-Identifier: MIT
/// @file
/// @brief Structural surface-to-surface and single-surface penalty contact (docs/contact.md).
#include "contact/surface_to_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "contact/stage_checks.hpp"
#include "core/diagnostics.hpp"
#include "kernels/contact/penalty.hpp"
#include "model/model.hpp"
#include "state/state.hpp"

namespace pontoon::contact {

namespace kc = kernels::contact;

namespace {

/// Loops shorter than this run serially. The per-cycle loops over nodes and segments are a few
/// operations per item and run in parallel only when 16 times longer; the narrow phase runs in
/// parallel when it has more candidate pairs than this (a parallel region costs more than a
/// few thousand closest points, and far more when the cores are shared).
std::int64_t kParallelMin = 4096;

bool is_node_set(model::SetType t) { return t == model::SetType::NodeSet; }

}  // namespace

struct SurfaceToSurfaceStage::Impl {
  std::vector<Index> off;           ///< CSR per entry into seg/side
  std::vector<std::int32_t> seg;    ///< pair -> segment (ascending within an entry)
  std::vector<std::int8_t> side;    ///< pair -> remembered side (0: unknown)
  std::vector<Vec3> ft;             ///< entry -> tangential (friction) force
  struct Result {
    Index seg = -1;
    Real w[4] = {0, 0, 0, 0};
    Vec3 f = Vec3::Zero();          ///< force on the entry's node
    Vec3 fd = Vec3::Zero();         ///< its viscous part (work counted next cycle)
    Vec3 vrel = Vec3::Zero();
    Real stored = 0, dissipated = 0, penetration = 0;
    Real near_k = 0;                ///< stiffness of the spring that loads the node now or within the skin
    Real near_w[4] = {0, 0, 0, 0};
    Index near_seg = -1;
    bool crossed = false;
  };
  std::vector<Result> res;
  std::vector<std::int32_t> count;
  std::vector<Vec3> centre;
  std::vector<Real> radius;
  std::vector<Real> node_p, node_s;  ///< per node: spring sums as tracked node / as segment node
  std::vector<Index> loaded;
  std::vector<std::uint8_t> mark;    ///< rcforc mass: bit 1 A side, bit 2 B side
  std::vector<Index> touched;
};

void SurfaceToSurfaceStage::set_parallel_min(std::int64_t n) { kParallelMin = std::max<std::int64_t>(n, 0); }

bool structural_supported(const model::Model&, const model::Contact& c) {
  using model::ContactKind;
  if (c.kind == ContactKind::AutomaticSingleSurface) return !is_node_set(c.sstyp);
  if (c.kind == ContactKind::AutomaticSurfaceToSurface) return !is_node_set(c.sstyp) && !is_node_set(c.mstyp);
  return false;
}

SurfaceToSurfaceStage::SurfaceToSurfaceStage(const model::Model& m, state::State& s, Index contact)
    : m_(m), s_(s), contact_(contact), impl_(std::make_unique<Impl>()) {
  const auto& c = m.contacts[contact];
  single_ = c.kind == model::ContactKind::AutomaticSingleSurface;
  const Id cid = c.id != 0 ? c.id : static_cast<Id>(contact + 1);
  name_ = fmt::format("contact.{}.{}", single_ ? "single_surface" : "surface_to_surface", cid);
  summary_.contact = cid;
  // Surface A: the reference-surface builder with A's set, thickness and scale in B's place.
  model::Contact ca = c;
  ca.mstyp = c.sstyp;
  ca.msid = c.ssid;
  ca.mst = c.sst;
  ca.sfmt = c.sfst;
  MasterSurface a = build_master_surface(m, ca, false);
  keep_segments_in_box(a, m, c.sboxid);
  MasterSurface b;
  if (!single_) {
    b = build_master_surface(m, c, false);
    keep_segments_in_box(b, m, c.mboxid);
  }
  n_a_ = a.segments.size();
  segs_ = a.segments;
  segs_.insert(segs_.end(), b.segments.begin(), b.segments.end());
  if (segs_.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(fmt::format("contact {}: too many segments", cid));
  surf_nodes_ = a.nodes;
  surf_nodes_.insert(surf_nodes_.end(), b.nodes.begin(), b.nodes.end());
  std::sort(surf_nodes_.begin(), surf_nodes_.end());
  surf_nodes_.erase(std::unique(surf_nodes_.begin(), surf_nodes_.end()), surf_nodes_.end());

  // Per node of each side: contact offset and stiffness = the largest of its segments'.
  const std::size_t nn = m.nodes.size();
  auto side_props = [&](std::size_t lo, std::size_t hi, std::vector<Real>& off, std::vector<Real>& k) {
    off.assign(nn, 0);
    k.assign(nn, 0);
    for (std::size_t g = lo; g < hi; ++g)
      for (int i = 0; i < 4; ++i) {
        const Index nd = segs_[g].nodes[i];
        off[nd] = std::max(off[nd], segs_[g].offset);
        k[nd] = std::max(k[nd], segs_[g].k0);
      }
  };
  std::vector<Real> off_a, k_a, off_b, k_b;
  side_props(0, n_a_, off_a, k_a);
  for (Index nd : a.nodes) {
    node_.push_back(nd);
    side_b_.push_back(0);
    offset_.push_back(off_a[nd]);
    k_node_.push_back(k_a[nd]);
  }
  if (!single_) {
    side_props(n_a_, segs_.size(), off_b, k_b);
    for (Index nd : b.nodes) {
      node_.push_back(nd);
      side_b_.push_back(1);
      offset_.push_back(off_b[nd]);
      k_node_.push_back(k_b[nd]);
    }
  }
  // Neighbours: the nodes that share a segment (of either side) with the entry's node.
  std::vector<Index> noff(nn + 1, 0);
  for (const auto& sg : segs_)
    for (int i = 0; i < 4; ++i) noff[sg.nodes[i] + 1] += 4;
  for (std::size_t i = 0; i < nn; ++i) noff[i + 1] += noff[i];
  std::vector<Index> adj(static_cast<std::size_t>(noff[nn]));
  {
    std::vector<Index> pos(noff.begin(), noff.end() - 1);
    for (const auto& sg : segs_)
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) adj[pos[sg.nodes[i]]++] = sg.nodes[k];
  }
  nbr_off_.assign(1, 0);
  for (Index nd : node_) {
    std::vector<Index> l(adj.begin() + noff[nd], adj.begin() + noff[nd + 1]);
    l.push_back(nd);
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    nbr_.insert(nbr_.end(), l.begin(), l.end());
    nbr_off_.push_back(static_cast<Index>(nbr_.size()));
  }
}

SurfaceToSurfaceStage::~SurfaceToSurfaceStage() = default;

bool SurfaceToSurfaceStage::excluded(Index j, Index g) const {
  const auto b = nbr_.begin() + nbr_off_[j], e = nbr_.begin() + nbr_off_[j + 1];
  for (Index nd : segs_[g].nodes)
    if (std::binary_search(b, e, nd)) return true;
  return false;
}

void SurfaceToSurfaceStage::initialize(state::StepContext&) {
  const auto& nm = s_.nodes.mass;
  Real seg_off = 0, size_mean = 0;
  for (auto& sg : segs_) {
    seg_off = std::max(seg_off, sg.offset);
    Real mmin = 0;
    for (Index nd : sg.nodes)
      if (static_cast<std::size_t>(nd) < nm.size() && nm[nd] > 0 && !(s_.nodes.flags[nd] & state::kNodeRigid))
        mmin = mmin > 0 ? std::min(mmin, nm[nd]) : nm[nd];
    sg.m_min = mmin;
    size_mean += std::sqrt(std::max(sg.area, Real(0)));
  }
  if (!segs_.empty()) size_mean /= static_cast<Real>(segs_.size());
  off_max_ = 0;
  for (Real o : offset_) off_max_ = std::max(off_max_, o);
  skin_ = off_max_ + seg_off;
  if (skin_ <= 0) skin_ = 0.1 * size_mean;
  if (skin_ <= 0) skin_ = 1e-6;
  built_ = false;
  disp_ = dt_c_ = 0;
  stored_ = dissipated_ = 0;
  dtp_last_ = 0;
  auto& I = *impl_;
  I.off.assign(node_.size() + 1, 0);
  I.seg.clear();
  I.side.clear();
  I.ft.assign(node_.size(), Vec3::Zero());
  I.res.assign(node_.size(), Impl::Result{});
}

Real SurfaceToSurfaceStage::stiffness(Index j, Index g, Real dt_c) const {
  const auto& c = m_.contacts[contact_];
  const Segment& sg = segs_[g];
  // SOFT = 0: the smaller of the node's and the segment's stiffness (*CONTROL_CONTACT PENOPT = 1)
  const Real kn = k_node_[j], ks = sg.k0;
  const Real k0 = kn > 0 && ks > 0 ? std::min(kn, ks) : std::max(kn, ks);
  const Index nd = node_[j];
  const Real mn = (s_.nodes.flags[nd] & state::kNodeRigid) ? Real(0) : s_.nodes.mass[nd];
  Real m_star = mn > 0 && sg.m_min > 0 ? std::min(mn, sg.m_min) : std::max(mn, sg.m_min);
  const Real soft = kc::soft_constraint(c.sofscl, m_star, dt_c);
  if (c.soft != 0) return std::max(k0, soft);
  return k0 > 0 ? k0 : soft;
}

void SurfaceToSurfaceStage::rebuild() {
  auto& I = *impl_;
  const auto& x = s_.nodes.x;
  const std::size_t ns = segs_.size();
  std::vector<Aabb> boxes(ns);
  for (std::size_t g = 0; g < ns; ++g) {
    for (Index nd : segs_[g].nodes) boxes[g].add(x[nd]);
    boxes[g].inflate(segs_[g].offset + off_max_ + skin_);
  }
  grid_.build(boxes, false);
  const auto ne = static_cast<std::int64_t>(node_.size());
  const auto na = static_cast<std::int32_t>(n_a_);
  auto in_range = [&](std::int64_t j, Index g) {
    const bool seg_a = g < na;
    const bool want_a = single_ || side_b_[j];
    return seg_a == want_a && !excluded(static_cast<Index>(j), g);
  };
  I.count.assign(static_cast<std::size_t>(ne), 0);
#pragma omp parallel for schedule(static) if (ne > kParallelMin / 8)
  for (std::int64_t j = 0; j < ne; ++j) {
    std::int32_t cnt = 0;
    grid_.query(x[node_[j]], [&](Index g) { if (in_range(j, g)) ++cnt; });
    I.count[j] = cnt;
  }
  std::vector<Index> off(static_cast<std::size_t>(ne) + 1, 0);
  for (std::int64_t j = 0; j < ne; ++j) off[j + 1] = off[j] + I.count[j];
  std::vector<std::int32_t> seg(static_cast<std::size_t>(off[ne]));
  std::vector<std::int8_t> side(seg.size(), 0);
#pragma omp parallel for schedule(static) if (ne > kParallelMin / 8)
  for (std::int64_t j = 0; j < ne; ++j) {
    Index q = off[j];
    grid_.query(x[node_[j]], [&](Index g) { if (in_range(j, g)) seg[q++] = static_cast<std::int32_t>(g); });
    // carry the remembered sides of pairs that survive the rebuild
    if (built_) {
      const auto b = I.seg.begin() + I.off[j], e = I.seg.begin() + I.off[j + 1];
      for (Index k = off[j]; k < off[j + 1]; ++k) {
        const auto f = std::lower_bound(b, e, seg[k]);
        if (f != e && *f == seg[k]) side[k] = I.side[static_cast<std::size_t>(f - I.seg.begin())];
      }
    }
  }
  I.off = std::move(off);
  I.seg = std::move(seg);
  I.side = std::move(side);
  built_ = true;
  disp_ = 0;
}

void SurfaceToSurfaceStage::run(state::StepContext& ctx) {
  stats_ = SurfaceCycleStats{};
  dt_bound_ = kInfinity;
  summary_.slave_force.setZero();
  summary_.master_force.setZero();
  summary_.slave_mass = summary_.master_mass = 0;
  stored_ = 0;
  if (segs_.empty() || node_.empty()) return;
  auto& nodes = s_.nodes;
  const auto& c = m_.contacts[contact_];
  auto& I = *impl_;
  const Real dtp = ctx.dt_prev;
  const Real dtv_prev = 0.5 * (dtp_last_ + dtp);
  dtp_last_ = dtp;
  if (dtp > 0) dt_c_ = std::max(dt_c_, dtp);

  // Relative motion since the last pair build: both sides can move towards each other.
  const auto nsn = static_cast<std::int64_t>(surf_nodes_.size());
  Real vm = 0;
#pragma omp parallel for schedule(static) reduction(max : vm) if (nsn > 16 * kParallelMin)
  for (std::int64_t i = 0; i < nsn; ++i) vm = std::max(vm, nodes.v[surf_nodes_[i]].norm());
  disp_ += 2 * dtp * vm;

  const auto ne = static_cast<std::int64_t>(node_.size());
  const auto& x = nodes.x;
  const auto& v = nodes.v;
  // last cycle's damping work, once v^{n+1/2} is known (as the nodes-to-surface contact)
  auto damping_work = [&](const Impl::Result& prev, Index nd) {
    if (prev.seg < 0 || prev.fd.squaredNorm() == 0) return Real(0);
    const Segment& sg = segs_[prev.seg];
    Vec3 vq = Vec3::Zero();
    for (int i = 0; i < 4; ++i)
      if (prev.w[i] != 0) vq += prev.w[i] * v[sg.nodes[i]];
    const Vec3 vrel = v[nd] - vq;
    return -prev.fd.dot(0.5 * (prev.vrel + vrel)) * dtv_prev;
  };

  if (ctx.time < c.bt || ctx.time > c.dt) {
    for (std::int64_t j = 0; j < ne; ++j) {
      dissipated_ += damping_work(I.res[j], node_[j]);
      I.res[j] = Impl::Result{};
      I.ft[j].setZero();
    }
    return;
  }
  if (!built_ || disp_ >= skin_) {
    rebuild();
    stats_.rebuilt = true;
  }

  const auto nsg = static_cast<std::int64_t>(segs_.size());
  I.centre.resize(segs_.size());
  I.radius.resize(segs_.size());
#pragma omp parallel for schedule(static) if (nsg > 16 * kParallelMin)
  for (std::int64_t g = 0; g < nsg; ++g) {
    Vec3 ctr = Vec3::Zero();
    for (Index nd : segs_[g].nodes) ctr += 0.25 * x[nd];
    Real r2 = 0;
    for (Index nd : segs_[g].nodes) r2 = std::max(r2, (x[nd] - ctr).squaredNorm());
    I.centre[g] = ctr;
    I.radius[g] = std::sqrt(r2);
  }
  const bool friction = c.fs > 0 || c.fd > 0;
  const Real fsf = c.fsf > 0 ? c.fsf : Real(1);
  const auto npairs = static_cast<std::int64_t>(I.seg.size());
#pragma omp parallel for schedule(static) if (npairs > kParallelMin)
  for (std::int64_t j = 0; j < ne; ++j) {
    Impl::Result r;
    const Index nd = node_[j];
    r.dissipated = damping_work(I.res[j], nd);
    const Vec3 p = x[nd];
    const Real rn = offset_[j];
    Index near = -1;
    Probe np;
    Real near_gap = kInfinity;
    Index best = -1;
    Probe bp;
    Real best_dist = kInfinity, best_delta = 0;
    bool best_interior = false, best_crossed = false;
    Vec3 best_dir = Vec3::Zero();
    for (Index q = I.off[j]; q < I.off[j + 1]; ++q) {
      const Index g = I.seg[q];
      const Segment& sg = segs_[g];
      const Real reach = rn + sg.offset;
      {
        const Real lim = I.radius[g] + reach + skin_;
        if ((p - I.centre[g]).squaredNorm() > lim * lim) {
          I.side[q] = 0;
          continue;
        }
      }
      const Probe pr = probe(sg, x, p, false);
      const bool interior = pr.edges == 0;
      Real delta;
      Vec3 dir;
      bool crossed = false;
      if (sg.shell) {
        // two-sided: surfaces at +-offset, the side a node came from is kept over the segment
        shell_keep_side(pr, interior, reach, I.side[q]);
        const Real s = shell_side_sign(I.side[q]);
        if (interior) {
          crossed = s * pr.sd < 0;
          const ShellGap sgap = shell_interior_gap(pr, s, reach);
          delta = sgap.delta;
          dir = sgap.dir;
        } else {
          delta = reach - pr.dist;
          dir = pr.dist > 1e-14 * (reach + 1e-300) ? Vec3(pr.d / pr.dist) : Vec3(s * pr.n);
        }
        shell_mark_side(I.side[q], delta);
      } else {
        // one-sided solid face (outward normal): a node below it within half the face's size
        // is pushed out; beside it only from outside. A node whose projection falls on the
        // face's boundary (aligned meshes: corner over corner) counts as over the face.
        const Real size = std::sqrt(std::max(sg.area, Real(0)));
        const bool over = interior || (pr.d - pr.sd * pr.n).norm() <= 1e-3 * size;
        if (over) {
          delta = reach - pr.sd;
          dir = pr.n;
          if (-pr.sd > 0.5 * size) delta = 0;
        } else {
          delta = pr.sd >= 0 ? reach - pr.dist : Real(0);
          dir = pr.dist > 0 ? Vec3(pr.d / pr.dist) : pr.n;
        }
      }
      {
        const Real gap = -delta;
        if (gap < skin_ && (near < 0 || gap < near_gap)) {
          near = g;
          np = pr;
          near_gap = gap;
        }
      }
      if (delta <= 0) continue;
      const bool better = pr.dist < best_dist || (pr.dist == best_dist && interior && !best_interior);
      if (best < 0 || better) {
        best = g;
        bp = pr;
        best_dist = pr.dist;
        best_delta = delta;
        best_dir = dir;
        best_interior = interior;
        best_crossed = crossed;
      }
    }
    const Real dt_soft = dt_c_;
    if (near >= 0) {
      r.near_seg = near;
      r.near_k = stiffness(static_cast<Index>(j), near, dt_soft);
      for (int i = 0; i < 4; ++i) r.near_w[i] = np.w[i];
    }
    if (best < 0) {
      I.ft[j].setZero();
      I.res[j] = r;
      continue;
    }
    const Segment& sg = segs_[best];
    {
      const Real l = best_dir.norm();
      if (l > 0) best_dir /= l;
    }
    const Real kpen = stiffness(static_cast<Index>(j), best, dt_soft);
    const Real mn = (nodes.flags[nd] & state::kNodeRigid) ? Real(0) : nodes.mass[nd];
    const Real m_eff = mn > 0 && sg.m_min > 0 ? mn * sg.m_min / (mn + sg.m_min) : std::max(mn, sg.m_min);
    Vec3 vq = Vec3::Zero();
    for (int i = 0; i < 4; ++i)
      if (bp.w[i] != 0) vq += bp.w[i] * v[sg.nodes[i]];
    const Vec3 vrel = v[nd] - vq;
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
      r.dissipated += upd.dissipated;
      r.stored += 0.5 * ft.squaredNorm() / kpen;
    }
    I.ft[j] = ft;
    r.seg = best;
    for (int i = 0; i < 4; ++i) r.w[i] = bp.w[i];
    r.near_seg = best;
    r.near_k = kpen;
    for (int i = 0; i < 4; ++i) r.near_w[i] = bp.w[i];
    r.f = fn * best_dir + ft;
    r.stored += 0.5 * kpen * best_delta * best_delta;
    r.fd = (fn - kpen * best_delta) * best_dir;
    r.vrel = vrel;
    r.penetration = best_delta;
    r.crossed = best_crossed;
    I.res[j] = r;
  }

  // Forces and reactions in entry order (deterministic); spring sums for the time step.
  const std::size_t nn = nodes.size();
  I.node_p.resize(nn, 0);
  I.node_s.resize(nn, 0);
  I.mark.resize(nn, 0);
  I.loaded.clear();
  I.touched.clear();
  auto load = [&](std::vector<Real>& sum, Index nd, Real k) {
    if (I.node_p[nd] == 0 && I.node_s[nd] == 0) I.loaded.push_back(nd);
    sum[nd] += k;
  };
  auto touch = [&](Index nd, std::uint8_t bit) {
    if (!I.mark[nd]) I.touched.push_back(nd);
    I.mark[nd] |= bit;
  };
  for (std::int64_t j = 0; j < ne; ++j) {
    const auto& r = I.res[j];
    const Index nd = node_[j];
    dissipated_ += r.dissipated;
    if (r.near_seg >= 0 && r.near_k > 0) {
      load(I.node_p, nd, r.near_k);
      const Segment& sn = segs_[r.near_seg];
      for (int i = 0; i < 4; ++i)
        if (r.near_w[i] != 0) load(I.node_s, sn.nodes[i], r.near_w[i] * r.near_k);
    }
    if (r.seg < 0) continue;
    const Segment& sg = segs_[r.seg];
    nodes.f[nd] += r.f;
    const bool node_b = side_b_[j] != 0;
    touch(nd, node_b ? 2 : 1);
    for (int i = 0; i < 4; ++i) {
      if (r.w[i] == 0) continue;
      nodes.f[sg.nodes[i]] -= r.w[i] * r.f;
      touch(sg.nodes[i], (single_ || node_b) ? 1 : 2);
    }
    // rcforc: slave = side A, master = side B; single surface: the tracked nodes' forces as
    // slave, the segment reactions as master
    if (node_b) {
      summary_.master_force += r.f;
      summary_.slave_force -= r.f;
    } else {
      summary_.slave_force += r.f;
      summary_.master_force -= r.f;
    }
    stored_ += r.stored;
    ++stats_.in_contact;
    if (r.crossed) ++stats_.crossed;
    stats_.max_penetration = std::max(stats_.max_penetration, r.penetration);
  }
  for (Index nd : I.touched) {
    if (single_ || (I.mark[nd] & 1)) summary_.slave_mass += nodes.mass[nd];
    if (!single_ && (I.mark[nd] & 2)) summary_.master_mass += nodes.mass[nd];
    I.mark[nd] = 0;
  }
  if (single_) summary_.master_mass = summary_.slave_mass;
  // Stable step (docs/contact.md): with P_i the springs a node carries as tracked node and S_i
  // its weighted share as a segment node, u'Ku <= sum_i ((1 + e) P_i + (1 + 1/e) S_i) u_i^2
  // for any e > 0; e = sqrt(b / a) with a = max P_i / m_i, b = max S_i / m_i.
  Real a = 0, b = 0;
  for (Index nd : I.loaded) {
    const Real mn = nodes.mass[nd];
    if (mn > 0 && !(nodes.flags[nd] & state::kNodeRigid)) {
      a = std::max(a, I.node_p[nd] / mn);
      b = std::max(b, I.node_s[nd] / mn);
    }
  }
  Real omega2 = 0;
  if (a > 0 || b > 0) {
    const Real e = a > 0 && b > 0 ? std::sqrt(b / a) : Real(1);
    for (Index nd : I.loaded) {
      const Real mn = nodes.mass[nd];
      if (mn > 0 && !(nodes.flags[nd] & state::kNodeRigid))
        omega2 = std::max(omega2, ((1 + e) * I.node_p[nd] + (1 + 1 / e) * I.node_s[nd]) / mn);
    }
  }
  for (Index nd : I.loaded) I.node_p[nd] = I.node_s[nd] = 0;
  dt_bound_ = omega2 > 0 ? 2 / std::sqrt(omega2) : kInfinity;
  stats_.pairs = I.seg.size();
}

state::DtBound SurfaceToSurfaceStage::stable_dt(const state::StepContext&) const {
  return contact_dt_bound(dt_bound_, summary_.contact);
}

void SurfaceToSurfaceStage::tally_energy(state::EnergyTally& e) const { e.sliding += stored_ + dissipated_; }

void SurfaceToSurfaceStage::contribute_history(state::HistorySample& h) const { h.contacts.push_back(summary_); }

std::string SurfaceToSurfaceStage::health_check(const state::StepContext& ctx) const {
  return contact_force_health(summary_, ctx);
}

bool SurfaceContactFactory::needed_by(const model::Model& m) const {
  for (const auto& c : m.contacts)
    if (structural_supported(m, c)) return true;
  return false;
}

void SurfaceContactFactory::claim(const model::Model& m, state::Claims& c) const {
  for (std::size_t i = 0; i < m.contacts.size(); ++i)
    if (structural_supported(m, m.contacts[i])) c.contact[i] = 1;
}

std::vector<std::unique_ptr<state::Stage>> SurfaceContactFactory::create(const model::Model& m, state::State& s) const {
  std::vector<std::unique_ptr<state::Stage>> out;
  for (std::size_t i = 0; i < m.contacts.size(); ++i)
    if (structural_supported(m, m.contacts[i]))
      out.push_back(std::make_unique<SurfaceToSurfaceStage>(m, s, static_cast<Index>(i)));
  return out;
}

void SurfaceToSurfaceStage::restart(state::RestartArchive& a) {
  // the pair lists with their remembered sides and friction forces, the entries, the grid they
  // were found with and the energies: a continued run rebuilds when the run that never stopped does
  Impl& I = *impl_;
  a.all(I.off, I.seg, I.side, I.ft, I.res, I.count, I.centre, I.radius, I.node_p, I.node_s, I.loaded, I.mark,
        I.touched);
  a.all(segs_, n_a_, surf_nodes_, node_, side_b_, offset_, k_node_, nbr_off_, nbr_);
  grid_.restart(a);
  a.all(stats_, summary_, skin_, disp_, dt_c_, off_max_, stored_, dissipated_, dtp_last_, dt_bound_, built_);
}

}  // namespace pontoon::contact
