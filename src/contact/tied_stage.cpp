// SPDX-License-Identifier: MIT
/// @file
/// @brief *CONTACT_TIED_NODES_TO_SURFACE and *CONTACT_TIED_SHELL_EDGE_TO_SURFACE as constraints.
///
/// At t = 0 every tracked (SURFA) node is projected onto the closest reference (SURFB) segment
/// within the search distance; it is tied there with the projection's shape functions N_i.
/// Each cycle (LS-DYNA's constraint tie): the master nodes take the slave's mass and force by
/// N_i, a_i = (f_i + sum N_i f_s) / (m_i + sum N_i m_s), then the slave takes a_s = sum N_i a_i
/// (after the other constraints). Total momentum is conserved exactly: sum m a = sum f.
/// *CONTACT_TIED_SHELL_EDGE_TO_SURFACE ties the rotations the same way where the tracked node and
/// the segment's nodes all carry rotary inertia (shell or beam nodes): the masters take the
/// slave's moment and inertia by N_i, the slave's angular acceleration is sum N_i alpha_i; onto
/// the nodes of solids (no rotations) the tie stays translational. *CONTACT_TIED_NODES_TO_SURFACE
/// ties translations only. A tie onto a segment whose nodes all belong to rigid parts is not done
/// here: the tracked node is an extra node of that rigid body (rigid_ties(),
/// src/rigid/rigid_body_stage.cpp), SHELL_EDGE with its rotations.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contact/register.hpp"
#include "contact/segments.hpp"
#include "contact/tied.hpp"
#include "model/model.hpp"
#include "state/state.hpp"

namespace pontoon::contact {
namespace {

bool is_tied(const model::Contact& c) {
  return c.kind == model::ContactKind::TiedNodesToSurface || c.kind == model::ContactKind::TiedShellEdgeToSurface;
}

/// Bilinear (or linear, triangle) shape functions at (xi, eta) of a segment.
std::array<Real, 4> shape(const Segment& s, Real xi, Real eta) {
  if (s.triangle) return {1 - xi - eta, xi, eta, 0};
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
          0.25 * (1 - xi) * (1 + eta)};
}

struct Projection {
  bool inside = false;
  Real xi = 0, eta = 0, dist = 0;
};

/// Closest point of x on segment s (Newton on the bilinear map; exact for triangles). `inside`:
/// within the segment up to `tol` in the parametric coordinates.
Projection project(const Segment& s, const std::vector<Vec3>& X, const Vec3& x, Real tol) {
  const Vec3& a = X[s.nodes[0]];
  const Vec3& b = X[s.nodes[1]];
  const Vec3& c = X[s.nodes[2]];
  const Vec3& d = X[s.nodes[3]];
  Projection p;
  Real xi = s.triangle ? Real(1) / 3 : 0, eta = xi;
  for (int it = 0; it < 20; ++it) {
    Vec3 pt, t1, t2;
    if (s.triangle) {
      pt = a + xi * (b - a) + eta * (c - a);
      t1 = b - a;
      t2 = c - a;
    } else {
      const auto N = shape(s, xi, eta);
      pt = N[0] * a + N[1] * b + N[2] * c + N[3] * d;
      t1 = 0.25 * ((1 - eta) * (b - a) + (1 + eta) * (c - d));
      t2 = 0.25 * ((1 - xi) * (d - a) + (1 + xi) * (c - b));
    }
    const Vec3 r = x - pt;
    const Real g11 = t1.dot(t1), g12 = t1.dot(t2), g22 = t2.dot(t2);
    const Real det = g11 * g22 - g12 * g12;
    if (!(det > 0)) return p;
    const Real r1 = t1.dot(r), r2 = t2.dot(r);
    const Real dxi = (g22 * r1 - g12 * r2) / det, deta = (g11 * r2 - g12 * r1) / det;
    xi += dxi;
    eta += deta;
    if (std::abs(dxi) + std::abs(deta) < 1e-14) break;
    if (s.triangle) break;  // linear: one step is exact
  }
  // a node on a segment corner or edge is tied to it exactly there
  auto snap = [](Real v) {
    for (Real e : {-1.0, 0.0, 1.0})
      if (std::abs(v - e) < 1e-10) return e;
    return v;
  };
  xi = snap(xi);
  eta = snap(eta);
  if (s.triangle)
    p.inside = xi >= -tol && eta >= -tol && xi + eta <= 1 + tol;
  else
    p.inside = std::abs(xi) <= 1 + tol && std::abs(eta) <= 1 + tol;
  if (s.triangle) {
    xi = std::clamp(xi, Real(0), Real(1));
    eta = std::clamp(eta, Real(0), 1 - xi);
  } else {
    xi = std::clamp(xi, Real(-1), Real(1));
    eta = std::clamp(eta, Real(-1), Real(1));
  }
  const auto N = shape(s, xi, eta);
  const Vec3 pt = N[0] * a + N[1] * b + N[2] * c + N[3] * d;
  p.xi = xi;
  p.eta = eta;
  p.dist = (x - pt).norm();
  return p;
}

/// Tracked nodes of a tied contact (SURFA): a node set, or the nodes of the shells and solids of
/// a part / part set; empty with a message for the other types.
std::vector<Index> tied_slave_nodes(const model::Model& m, const model::Contact& c, std::string& error) {
  using model::SetType;
  std::vector<std::uint8_t> in(m.nodes.size(), 0);
  std::vector<std::uint8_t> part_mask(m.parts.size(), 0);
  switch (c.sstyp) {
    case SetType::NodeSet:
      if (c.ssid >= 0) for (Index i : m.node_sets[c.ssid].nodes) in[i] = 1;
      break;
    case SetType::Part:
      if (c.ssid >= 0) part_mask[c.ssid] = 1;
      break;
    case SetType::PartSet:
      if (c.ssid >= 0) for (Index p : m.part_sets[c.ssid].parts) part_mask[p] = 1;
      break;
    case SetType::SegmentSet:
      if (c.ssid >= 0) for (const auto& sg : m.segment_sets[c.ssid].segments) for (Index i : sg) if (i >= 0) in[i] = 1;
      break;
    default:
      error = fmt::format("SURFATYP {} is not simulated for tied contacts (node set 4, part 3, part set 2, segment set 0)",
                          static_cast<int>(c.sstyp));
      return {};
  }
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (part_mask[m.shells.part[e]]) for (Index i : m.shells.nodes[e]) in[i] = 1;
  for (std::size_t e = 0; e < m.solids.size(); ++e)
    if (part_mask[m.solids.part[e]]) for (Index i : m.solids.nodes[e]) in[i] = 1;
  for (Index i : m.sph.node) in[i] = 0;  // particles are not tied
  std::vector<Index> out;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (in[i]) out.push_back(static_cast<Index>(i));
  return out;
}

/// One tie: a tracked node and its reference segment's nodes with the projection's weights.
struct Tie {
  Index slave = kInvalidIndex;
  std::array<Index, 4> masters{};
  std::array<Real, 4> w{};
  int count = 0;
};

/// The ties of one tied contact, before they are split into deformable and rigid ones.
struct TieSet {
  std::vector<Tie> ties;
  std::vector<Id> untied;
  std::size_t again = 0;  ///< tracked nodes already tied by an earlier contact
  std::string error;
};

/// At t = 0: every tracked node of contact `contact` projected on its closest reference segment
/// within the search distance. `taken`: nodes tied by an earlier tied contact (they are not tied
/// again; this one marks its own).
TieSet find_ties(const model::Model& m, Index contact, std::vector<std::uint8_t>& taken) {
  const auto& c = m.contacts[contact];
  TieSet out;
  const auto slaves = tied_slave_nodes(m, c, out.error);
  if (!out.error.empty()) return out;
  const MasterSurface surf = build_master_surface(m, c, false);
  std::vector<std::uint8_t> is_master(m.nodes.size(), 0);
  for (Index i : surf.nodes) is_master[i] = 1;
  const auto& X = m.nodes.x;
  for (Index sn : slaves) {
    if (is_master[sn]) continue;  // a node of the reference surface itself is not tied to it
    if (taken[sn]) {
      ++out.again;
      continue;
    }
    Tie best;
    Real best_d = kInfinity;
    for (const auto& sg : surf.segments) {
      if (sg.line) continue;
      // search distance: SAST when given, else 5 % of the shorter diagonal or 0.6 x the shell
      // thickness (2 x offset), whichever is larger
      const Real diag = std::min((X[sg.nodes[2]] - X[sg.nodes[0]]).norm(),
                                 sg.triangle ? (X[sg.nodes[1]] - X[sg.nodes[0]]).norm()
                                             : (X[sg.nodes[3]] - X[sg.nodes[1]]).norm());
      const Real reach = c.sst > 0 ? c.sst : std::max(0.05 * diag, 1.2 * sg.offset);
      const Projection p = project(sg, X, X[sn], 1e-3);
      if (!p.inside || p.dist > reach * (1 + 1e-12) + 1e-14 * diag || p.dist >= best_d) continue;
      best_d = p.dist;
      best.slave = sn;
      best.masters = sg.nodes;
      best.w = shape(sg, p.xi, p.eta);
      best.count = sg.triangle ? 3 : 4;
    }
    if (best.slave >= 0) {
      out.ties.push_back(best);
      taken[sn] = 1;
    } else
      out.untied.push_back(m.nodes.id[sn]);
  }
  return out;
}

constexpr Index kNotRigid = -1;
constexpr Index kRigidNoPart = -2;  ///< a node of a *CONSTRAINED_NODAL_RIGID_BODY

/// Per node: the dense index of the rigid part it moves with (its elements' part, or the part of
/// a *CONSTRAINED_EXTRA_NODES), kRigidNoPart for nodal rigid bodies, else kNotRigid.
std::vector<Index> rigid_part_of_nodes(const model::Model& m) {
  std::vector<Index> out(m.nodes.size(), kNotRigid);
  auto rigid = [&](Index p) {
    const Index mi = p >= 0 ? m.parts[p].material : kInvalidIndex;
    return mi >= 0 && m.materials[mi].kind == model::MaterialKind::Rigid;
  };
  auto mark = [&](Index i, Index p) {
    if (out[i] == kNotRigid) out[i] = p;
  };
  for (std::size_t e = 0; e < m.solids.size(); ++e)
    if (rigid(m.solids.part[e])) for (Index i : m.solids.nodes[e]) mark(i, m.solids.part[e]);
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (rigid(m.shells.part[e])) for (Index i : m.shells.nodes[e]) mark(i, m.shells.part[e]);
  for (std::size_t e = 0; e < m.beams.size(); ++e)
    if (rigid(m.beams.part[e])) for (Index i : m.beams.nodes[e]) mark(i, m.beams.part[e]);
  for (const auto& x : m.extra_nodes)
    if (rigid(x.part)) for (Index i : x.nodes) mark(i, x.part);
  for (const auto& nrb : m.nodal_rigid_bodies)
    if (nrb.node_set >= 0) for (Index i : m.node_sets[nrb.node_set].nodes) mark(i, kRigidNoPart);
  return out;
}

/// Splits `set` into its deformable ties (kept in `set.ties`) and its rigid ones (`rigid`: the
/// segment's nodes all on rigid parts). A tie that mixes rigid and deformable nodes, or whose
/// tracked node is on a rigid body, sets `set.error`.
void split_rigid(const model::Model& m, const std::vector<Index>& rigid_of, Id contact_id, TieSet& set,
                 std::vector<std::pair<Index, Index>>& rigid) {
  std::vector<Tie> keep;
  for (const auto& t : set.ties) {
    int n_rigid = 0;
    bool part_known = true;
    for (int k = 0; k < t.count; ++k)
      if (rigid_of[t.masters[k]] != kNotRigid) {
        ++n_rigid;
        part_known = part_known && rigid_of[t.masters[k]] >= 0;
      }
    const bool slave_rigid = rigid_of[t.slave] != kNotRigid;
    if (n_rigid == 0 && !slave_rigid) {
      keep.push_back(t);
      continue;
    }
    if (set.error.empty()) {
      if (slave_rigid)
        set.error = fmt::format("contact {}: tracked node {} belongs to a rigid body; a tie from a rigid body is not "
                                "simulated (join rigid bodies with *CONSTRAINED_RIGID_BODIES)",
                                contact_id, m.nodes.id[t.slave]);
      else if (n_rigid < t.count)
        set.error = fmt::format("contact {}: node {} is tied to a segment with both rigid-body and deformable nodes; "
                                "such a tie is not simulated",
                                contact_id, m.nodes.id[t.slave]);
      else if (!part_known)
        set.error = fmt::format("contact {}: node {} is tied to a segment of a *CONSTRAINED_NODAL_RIGID_BODY; such a "
                                "tie is not simulated (tie to the surface of a *MAT_RIGID part)",
                                contact_id, m.nodes.id[t.slave]);
    }
    if (!slave_rigid && n_rigid == t.count && part_known) rigid.emplace_back(t.slave, rigid_of[t.masters[0]]);
  }
  set.ties = std::move(keep);
}

/// Every tied contact in deck order (the first contact to tie a node keeps it): `fn(contact, set,
/// rigid)` with its deformable ties in `set` and its rigid ones, (node, rigid part), in `rigid`.
template <class Fn>
void for_each_tied_contact(const model::Model& m, Fn&& fn) {
  std::vector<std::uint8_t> taken(m.nodes.size(), 0);
  const std::vector<Index> rigid_of = rigid_part_of_nodes(m);
  for (std::size_t i = 0; i < m.contacts.size(); ++i) {
    if (!is_tied(m.contacts[i])) continue;
    TieSet set = find_ties(m, static_cast<Index>(i), taken);
    std::vector<std::pair<Index, Index>> rigid;
    split_rigid(m, rigid_of, m.contacts[i].id != 0 ? m.contacts[i].id : static_cast<Id>(i + 1), set, rigid);
    fn(static_cast<Index>(i), set, rigid);
  }
}

class TiedStage final : public state::Stage {
 public:
  TiedStage(const model::Model& m, state::State& s, Index contact, TieSet set, std::size_t n_rigid)
      : m_(m), s_(s), ties_(std::move(set.ties)), untied_(std::move(set.untied)), again_(set.again),
        rigid_(n_rigid) {
    const auto& c = m.contacts[contact];
    id_ = c.id != 0 ? c.id : static_cast<Id>(contact + 1);
    edge_ = c.kind == model::ContactKind::TiedShellEdgeToSurface;
    name_ = fmt::format("contact.tied.{}", id_);
    if (!set.error.empty())
      error_ = set.error.rfind("contact ", 0) == 0 ? set.error : fmt::format("contact {}: {}", id_, set.error);
    add_f_.assign(m.nodes.size(), Vec3::Zero());
    add_m_.assign(m.nodes.size(), 0.0);
    std::vector<std::uint8_t> mark(m.nodes.size(), 0);
    for (const auto& t : ties_)
      for (int k = 0; k < t.count; ++k) mark[t.masters[k]] = 1;
    for (std::size_t i = 0; i < mark.size(); ++i)
      if (mark[i]) touched_.push_back(static_cast<Index>(i));
  }
  std::string_view name() const override { return name_; }
  state::Phase phase() const override { return state::Phase::RigidBody; }
  int order() const override { return -10; }  // before the rigid bodies read the accelerations

  void initialize(state::StepContext&) override {
    auto& n = s_.nodes;
    for (const auto& t : ties_) {
      bool rigid = n.flags[t.slave] & state::kNodeRigid;
      for (int k = 0; k < t.count; ++k) rigid = rigid || (n.flags[t.masters[k]] & state::kNodeRigid);
      if (rigid && error_.empty())  // the rigid ties were split off at set-up: not expected
        error_ = fmt::format("contact {}: node {} is tied to a segment with a rigid-body node (or is one); such a tie "
                             "is not simulated",
                             id_, m_.nodes.id[t.slave]);
      // the slave starts with the velocity of its tie point
      Vec3 v = Vec3::Zero();
      for (int k = 0; k < t.count; ++k) v += t.w[k] * n.v[t.masters[k]];
      n.v[t.slave] = v;
      if (rotates(t)) {
        Vec3 w = Vec3::Zero();
        for (int k = 0; k < t.count; ++k) w += t.w[k] * n.w[t.masters[k]];
        n.w[t.slave] = w;
      }
    }
  }
  std::string health_check(const state::StepContext&) const override { return error_; }
  // the ties come from the deck's geometry at set-up; add_f_ / add_m_ are zero between cycles
  void restart(state::RestartArchive&) override {}
  std::vector<std::string> warnings() const override {
    if (untied_.empty()) return {};
    std::string ids;
    for (std::size_t k = 0; k < untied_.size() && k < 10; ++k) ids += fmt::format("{}{}", k ? ", " : "", untied_[k]);
    if (untied_.size() > 10) ids += ", ...";
    return {fmt::format("contact {}: {} of {} tracked nodes are not tied (no reference segment within the search "
                        "distance): {}",
                        id_, untied_.size(), untied_.size() + ties_.size() + rigid_, ids)};
  }
  std::vector<SummaryLine> run_summary() const override {
    return {{fmt::format(" tied contact {}: {} nodes tied{}, {} not tied{}", id_, ties_.size() + rigid_,
                         rigid_ ? fmt::format(" ({} to rigid bodies, as extra nodes)", rigid_) : std::string(),
                         untied_.size(),
                         again_ ? fmt::format(", {} left to an earlier tied contact", again_) : std::string())}};
  }

  void run(state::StepContext&) override {
    auto& n = s_.nodes;
    // masters: the slaves' mass and force by the shape functions (serial: deterministic sums)
    for (const auto& t : ties_) {
      const Vec3 fs = n.f[t.slave];
      const Real ms = n.mass[t.slave];
      for (int k = 0; k < t.count; ++k) {
        add_f_[t.masters[k]] += t.w[k] * fs;
        add_m_[t.masters[k]] += t.w[k] * ms;
      }
    }
    for (Index i : touched_) {
      const Real mt = n.mass[i] + add_m_[i];
      if (mt > 0 && !(n.flags[i] & state::kNodeRigid)) n.a[i] = (n.f[i] + add_f_[i]) / mt;
      add_f_[i].setZero();
      add_m_[i] = 0;
    }
    if (!edge_ || !n.has_rotations()) return;
    // SHELL_EDGE: the same for the moments and rotary inertias
    bool any = false;
    for (const auto& t : ties_) {
      if (!rotates(t)) continue;
      any = true;
      const Vec3 ms = n.moment[t.slave];
      const Real is = n.inertia[t.slave];
      for (int k = 0; k < t.count; ++k) {
        add_f_[t.masters[k]] += t.w[k] * ms;
        add_m_[t.masters[k]] += t.w[k] * is;
      }
    }
    if (!any) return;
    for (Index i : touched_) {
      const Real it = n.inertia[i] + add_m_[i];
      if (add_m_[i] > 0 && !(n.flags[i] & state::kNodeRigid)) n.wa[i] = (n.moment[i] + add_f_[i]) / it;
      add_f_[i].setZero();
      add_m_[i] = 0;
    }
  }

  /// The slaves follow their tie points, after every other constraint on the masters.
  void follow() {
    auto& n = s_.nodes;
    for (const auto& t : ties_) {
      Vec3 a = Vec3::Zero();
      for (int k = 0; k < t.count; ++k) a += t.w[k] * n.a[t.masters[k]];
      n.a[t.slave] = a;
      if (rotates(t)) {
        Vec3 wa = Vec3::Zero();
        for (int k = 0; k < t.count; ++k) wa += t.w[k] * n.wa[t.masters[k]];
        n.wa[t.slave] = wa;
      }
    }
  }

 private:
  /// SHELL_EDGE ties the rotations of a tie whose nodes all carry rotary inertia (shell and beam
  /// nodes; solids' nodes have none, and a tie onto them stays translational).
  bool rotates(const Tie& t) const {
    const auto& n = s_.nodes;
    if (!edge_ || !n.has_rotations() || !(n.inertia[t.slave] > 0)) return false;
    for (int k = 0; k < t.count; ++k)
      if (!(n.inertia[t.masters[k]] > 0)) return false;
    return true;
  }

  const model::Model& m_;
  state::State& s_;
  bool edge_ = false;  ///< *CONTACT_TIED_SHELL_EDGE_TO_SURFACE: rotations tied too
  Id id_ = 0;
  std::string name_, error_;
  std::vector<Tie> ties_;
  std::vector<Id> untied_;
  std::size_t again_ = 0;  ///< tracked nodes already tied by an earlier contact
  std::size_t rigid_ = 0;  ///< tracked nodes tied to a rigid body (moved by the rigid-body stage)
  std::vector<Index> touched_;
  std::vector<Vec3> add_f_;
  std::vector<Real> add_m_;
};

/// The second half of a tie: the slave accelerations, last in the Constraint phase (before the
/// accelerometers read them).
class TiedFollowStage final : public state::Stage {
 public:
  explicit TiedFollowStage(TiedStage& tie) : tie_(tie) {}
  std::string_view name() const override { return "contact.tied.follow"; }
  state::Phase phase() const override { return state::Phase::Constraint; }
  int order() const override { return 900; }
  void run(state::StepContext&) override { tie_.follow(); }
  void restart(state::RestartArchive&) override {}  // the ties are contact.tied's

 private:
  TiedStage& tie_;
};

class TiedFactory final : public state::StageFactory {
 public:
  std::string_view name() const override { return "contact.tied"; }
  bool needed_by(const model::Model& m) const override {
    return std::any_of(m.contacts.begin(), m.contacts.end(), is_tied);
  }
  void claim(const model::Model& m, state::Claims& c) const override {
    for (std::size_t i = 0; i < m.contacts.size(); ++i)
      if (is_tied(m.contacts[i])) c.contact[i] = 1;
  }
  std::vector<std::unique_ptr<state::Stage>> create(const model::Model& m, state::State& s) const override {
    std::vector<std::unique_ptr<state::Stage>> out;
    for_each_tied_contact(m, [&](Index i, TieSet& set, const std::vector<std::pair<Index, Index>>& rigid) {
      auto tie = std::make_unique<TiedStage>(m, s, i, std::move(set), rigid.size());
      auto follow = std::make_unique<TiedFollowStage>(*tie);
      out.push_back(std::move(tie));
      out.push_back(std::move(follow));
    });
    return out;
  }
};

}  // namespace

std::vector<RigidTie> rigid_ties(const model::Model& m) {
  std::vector<RigidTie> out;
  if (!std::any_of(m.contacts.begin(), m.contacts.end(), is_tied)) return out;
  for_each_tied_contact(m, [&](Index i, TieSet&, std::vector<std::pair<Index, Index>> rigid) {
    std::sort(rigid.begin(), rigid.end(),
              [](const auto& a, const auto& b) { return a.second != b.second ? a.second < b.second : a.first < b.first; });
    for (std::size_t k = 0; k < rigid.size(); ++k) {
      if (k == 0 || rigid[k].second != rigid[k - 1].second) {
        RigidTie rt;
        rt.contact = static_cast<Index>(i);
        rt.part = rigid[k].second;
        rt.rotations = m.contacts[i].kind == model::ContactKind::TiedShellEdgeToSurface;
        out.push_back(std::move(rt));
      }
      out.back().nodes.push_back(rigid[k].first);
    }
  });
  return out;
}

void register_tied_stages(state::StageRegistry& reg) { reg.add(std::make_unique<TiedFactory>()); }

}  // namespace pontoon::contact
