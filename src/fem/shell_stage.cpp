// SPDX-License-Identifier: MIT
/// @file
/// @brief Internal forces and moments of deformable Belytschko-Tsay shells (ELFORM 2; ELFORM 10
/// with the Belytschko-Wong-Chiang warping correction and edge shear, kernels/element/shell_bwc.hpp), with
/// plane-stress layers through the thickness, hourglass control, lumped mass and rotary inertia.
///
/// Kinematics of cycle n as for solids (docs/time_loop.md): the velocity strains are evaluated
/// in the co-rotational frame of the mid-step geometry x^{n-1/2}, the layer stresses advanced
/// with D dt^{n-1/2} (kept in the co-rotational frame, which carries the rigid rotation), the
/// nodal forces and moments use the frame of x^n. Element forces are summed per node in element
/// then corner order (in place where one chunk of blocks owns the node, through a buffer of the
/// shared nodes' corners otherwise; build_chunks): results do not depend on the number of
/// threads. docs/shells.md documents the formulation.
#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string_view>

#include <fmt/format.h>
#include <omp.h>

#include "fem/register.hpp"
#include "fem/shell_batch.hpp"
#include "fem/shell_groups.hpp"
#include "kernels/element/shell_bt.hpp"
#include "kernels/element/shell_bwc.hpp"
#include "kernels/element/shell_fi.hpp"
#include "kernels/material/shell_composite.hpp"
#include "kernels/material/shell_layer.hpp"
#include "kernels/material/shell_plastic.hpp"
#include "kernels/voigt.hpp"
#include "model/model.hpp"
#include "state/frame.hpp"
#include "state/state.hpp"

namespace pontoon::fem {

namespace {
/// Batch kernel on unless PONTOON_SHELL_SCALAR is set to a non-empty value other than "0".
bool shell_batch_default() {
  const char* v = std::getenv("PONTOON_SHELL_SCALAR");
  return !(v && *v && std::string_view(v) != "0");
}
std::atomic<bool> g_shell_batch{shell_batch_default()};
}  // namespace

void set_shell_batch_path(bool on) { g_shell_batch.store(on); }
bool shell_batch_path() { return g_shell_batch.load(); }

namespace {

namespace ke = kernels::element;
namespace km = kernels::material;
constexpr Index kBlock = 256;                ///< elements per statistics block
constexpr std::int64_t kParallelMin = 2048;  ///< smaller loops run on one thread
constexpr Real kShellDrillingFactor = 0.1;      ///< drilling stiffness kd = factor G t A / 4 per corner (docs/shells.md)

struct BlockStats {
  Real dt = kInfinity;
  Index dt_elem = -1;
  Index bad = -1;   ///< first degenerate / inverted element
  Index non_finite = -1;
  Real internal = 0, hourglass = 0;  ///< of the elements not deleted
  Real eroded_internal = 0;          ///< internal + hourglass energy of the elements deleted this cycle
  int newly_eroded = 0;
  int newly_front = 0;  ///< elements whose failed layers reached PFL this cycle (crashfront)
};

/// What a point update needs besides its own state (kernels/material/point.hpp).
using PointContext = km::PlaneStressContext;

class ShellStage final : public state::Stage {
 public:
  ShellStage(const model::Model& m, state::State& s) : m_(m), s_(s) {
    s_.nodes.enable_rotations();
    build_shell_groups(m, groups_, es_, errors_, &warnings_);
    node_dead_.assign(s_.nodes.size(), 0);
    front_.assign(es_.size(), 0);
    for (std::size_t gi = 0; gi < groups_.size(); ++gi)
      for (Index e0 = groups_[gi].first; e0 < groups_[gi].first + groups_[gi].count; e0 += kBlock)
        blocks_.push_back({gi, e0, std::min(groups_[gi].first + groups_[gi].count, e0 + kBlock)});
    stats_.assign(blocks_.size(), {});
    lump_mass();
    set_up_batches();
    set_up_lane_state();
    warp_acted_.assign(es_.size(), 0);
    build_history_elements();
    if (m.timestep.isdo == 2)
      warnings_.push_back("*CONTROL_TIMESTEP ISDO = 2 is not simulated for shells: the ISDO = 0 length is used");
    if (m.shell_control.istupd > 1)
      warnings_.push_back(fmt::format("*CONTROL_SHELL ISTUPD = {} acts as 1 (membrane straining)", m.shell_control.istupd));
  }

  std::string_view name() const override { return "shell_elements"; }
  void restart(state::RestartArchive& a) override {
    a.all(sc_.t, sc_.mass, sc_.sigma, sc_.history, sc_.point_failed, es_.eroded, es_.dt0, sc_.pc, sc_.ps,
          sc_.strain, sc_.resultant, sc_.q_hg, sc_.q_drill, sc_.internal_energy, sc_.hourglass_energy, lane_state_);
    a.all(stats_, have_stats_, node_dead_, any_dead_, eroded_internal_, eroded_count_, first_erosion_, front_);
  }
  state::Phase phase() const override { return state::Phase::InternalForce; }
  int order() const override { return 1; }
  std::vector<std::string> warnings() const override { return warnings_; }
  void initialize(state::StepContext&) override { build_nodal_plastic_strain(); }

  void run(state::StepContext& ctx) override {
    const Real dtp = ctx.dt_prev;
    const bool parallel = es_.size() > static_cast<std::size_t>(kParallelMin);
    build_chunks(parallel ? omp_get_max_threads() : 1);
    // Chunks of consecutive blocks, each run by one thread in element order: the forces on nodes
    // that only one chunk touches are summed in place (node_sum_), those on nodes shared by
    // chunks go through shared_buf_; gather() adds both to the nodes.
    const std::int64_t nc = static_cast<std::int64_t>(chunk_begin_.size()) - 1;
    for (auto& bp : batch_) bp.dt = dtp;  // the kernel's step, set here: run_batch reads batch_ in place
#pragma omp parallel for schedule(dynamic, 1) if (parallel && nc > 1)
    for (std::int64_t c = 0; c < nc; ++c) {
      std::size_t cursor = chunk_shared_first_[c];
      for (std::size_t b = chunk_begin_[c]; b < chunk_begin_[c + 1]; ++b) run_block(b, dtp, cursor);
    }
    gather();
    state::DtBound bd;
    int newly = 0, front = 0;
    for (const auto& st : stats_) {
      eroded_internal_ += st.eroded_internal;
      newly += st.newly_eroded;
      front += st.newly_front;
      if (st.dt < bd.dt && st.dt_elem >= 0) {
        bd.dt = st.dt;
        bd.id = es_.id[st.dt_elem];
      }
      if (st.bad >= 0 && bad_ < 0) bad_ = st.bad;
      if (st.non_finite >= 0 && non_finite_ < 0) non_finite_ = st.non_finite;
    }
    bd.kind = "shell";
    bound_ = bd;
    have_stats_ = true;
    if (newly > 0 || front > 0) {
      // nodes of deleted elements (and of elements whose failed layers reached PFL): their
      // neighbours are crashfront elements (SOFT, SOFTG) from the next cycle
      eroded_count_ += newly;
      if (newly > 0 && first_erosion_ < 0) first_erosion_ = ctx.time;
      for (std::size_t e = 0; e < es_.size(); ++e)
        if (es_.eroded[e] || front_[e])
          for (Index i : es_.nodes[e]) node_dead_[i] = 1;
      any_dead_ = true;
    }
    if (!ep_offset_.empty()) nodal_plastic_strain();
  }

  std::vector<SummaryLine> run_summary() const override {
    if (eroded_count_ == 0) return {};
    return {{fmt::format("shells: {} element(s) deleted (first at t = {:.6e})", eroded_count_, first_erosion_), false}};
  }

  state::DtBound stable_dt(const state::StepContext&) const override { return bound_; }

  void tally_energy(state::EnergyTally& e) const override {
    std::size_t b = 0;
    for (const auto& g : groups_) {
      Real ie = 0, hg = 0;
      if (have_stats_) {
        for (; b < blocks_.size() && blocks_[b].group == static_cast<std::size_t>(&g - groups_.data()); ++b) {
          ie += stats_[b].internal;
          hg += stats_[b].hourglass;
        }
      }
      e.internal += ie;
      e.hourglass += hg;
      if (e.part_internal) (*e.part_internal)[g.part] += ie;
      if (e.part_hourglass) (*e.part_hourglass)[g.part] += hg;
    }
    e.eroded_internal += eroded_internal_;
  }

  void contribute_history(state::HistorySample& h) const override {
    if (h.is_due(state::kElout) || h.due == 0) contribute_shell_elout(h);
    if (!(h.is_due(state::kMatsum) || h.due == 0)) return;
    const auto& n = s_.nodes;
    StateCache c;
    for (const auto& g : groups_) {
      if (g.part >= static_cast<Index>(h.parts.size())) continue;
      auto& ps = h.parts[g.part];
      for (Index e = g.first; e < g.first + g.count; ++e) {
        const auto [S, le] = state_at(e, c);
        const int nn = es_.triangle[e] ? 3 : 4;
        const Real mn = S->mass[le] / nn;
        for (int a = 0; a < nn; ++a) {
          const Index i = es_.nodes[e][a];
          ps.kinetic += 0.5 * mn * n.v[i].squaredNorm();
          ps.momentum += mn * n.v[i];
        }
        ps.mass += S->mass[le];
        // matsum eroded_ie: the energy of the deleted elements as booked by erode()
        if (es_.eroded[e]) ps.eroded_internal += S->internal_energy[le] + S->hourglass_energy[le];
      }
    }
  }

  /// elout: the *DATABASE_HISTORY_SHELL elements of this stage (docs/output.md).
  void contribute_shell_elout(state::HistorySample& h) const {
    StateCache c;
    for (Index e : history_elems_) {
      const auto [S, le] = state_at(e, c);
      const std::size_t ue = static_cast<std::size_t>(e);
      state::ShellElementSummary r;
      r.element = es_.id[ue];
      const Mat3 rot = element_rotation(ue);
      const Index np = static_cast<Index>(groups_[es_.group[ue]].points.size());
      r.stress.reserve(static_cast<std::size_t>(np));
      for (Index k = 0; k < np; ++k) {
        const auto g = global6(rot, layer_stress(*S, le, ue, k));
        Voigt6 v;
        v << g[0], g[1], g[2], g[3], g[4], g[5];
        r.stress.push_back(v);
        r.effective_plastic_strain.push_back(layer_epsp(*S, le, ue, k));
      }
      for (int side = 0; side < 2; ++side) {
        const auto g = surface_strain(*S, le, ue, side, rot);
        (side == 0 ? r.lower_strain : r.upper_strain) << g[0], g[1], g[2], g[3], g[4], g[5];
      }
      r.resultants = S->resultant[le];
      h.shells.push_back(std::move(r));
    }
  }

  std::string health_check(const state::StepContext& ctx) const override {
    if (!errors_.empty()) {
      std::string msg = errors_.front();
      for (std::size_t i = 1; i < errors_.size(); ++i) msg += "; " + errors_[i];
      return msg;
    }
    if (bad_ >= 0)
      return fmt::format("shell element {} (part {}) is degenerate or inverted at cycle {} (t = {:.6e})", es_.id[bad_],
                         groups_[es_.group[bad_]].part_id, ctx.cycle, ctx.time);
    if (non_finite_ >= 0)
      return fmt::format("non-finite stress or force in shell element {} (part {}) at cycle {} (t = {:.6e})",
                         es_.id[non_finite_], groups_[es_.group[non_finite_]].part_id, ctx.cycle, ctx.time);
    return {};
  }

  void contribute_frame(state::Frame& f) const override {
    if (es_.size() == 0) return;
    StateCache cache;  // the lane groups' state, batch by batch
    const auto& n = s_.nodes;
    state::FrameBlock blk;
    blk.name = "shells";
    std::vector<Index> local(n.size(), -1);
    state::FrameArray disp{"displacement", 3, {}}, vel{"velocity", 3, {}}, acc{"acceleration", 3, {}};
    for (std::size_t e = 0; e < es_.size(); ++e) {
      const int nn = es_.triangle[e] ? 3 : 4;
      for (int a = 0; a < nn; ++a) {
        const Index i = es_.nodes[e][a];
        if (local[i] < 0) {
          local[i] = static_cast<Index>(blk.points.size());
          blk.points.push_back(n.x[i]);
          for (int d = 0; d < 3; ++d) {
            disp.values.push_back(n.x[i][d] - n.x0[i][d]);
            vel.values.push_back(n.v[i][d]);
            acc.values.push_back(n.a[i][d]);
          }
        }
        blk.connectivity.push_back(local[i]);
      }
      blk.offsets.push_back(static_cast<std::int64_t>(blk.connectivity.size()));
      blk.cell_types.push_back(es_.triangle[e] ? 5 : 9);
    }
    blk.point_data = {std::move(disp), std::move(vel), std::move(acc)};
    auto arr = [&](const char* name, int comps) -> state::FrameArray& {
      blk.cell_data.push_back({name, comps, {}});
      blk.cell_data.back().values.reserve(es_.size() * comps);
      return blk.cell_data.back();
    };
    const std::size_t ne = es_.size();
    std::vector<std::array<Real, 5>> sb(ne), smid(ne), st(ne);
    std::vector<Mat3> rot(ne);
    for (std::size_t e = 0; e < ne; ++e) {
      const auto [S, le] = state_at(static_cast<Index>(e), cache);
      rot[e] = element_rotation(e);
      const auto& pts = groups_[es_.group[e]].points;
      const Index np = static_cast<Index>(pts.size());
      std::array<Real, 5> mean{0, 0, 0, 0, 0};
      for (Index k = 0; k < np; ++k) {
        const auto s = layer_stress(*S, le, e, k);
        for (int c = 0; c < 5; ++c) mean[c] += pts[k].wf * s[c];
      }
      smid[e] = mean;
      sb[e] = layer_stress(*S, le, e, 0);
      st[e] = layer_stress(*S, le, e, np - 1);
    }
    {
      auto& a = arr("part_id", 1);
      for (std::size_t e = 0; e < ne; ++e) a.values.push_back(static_cast<double>(groups_[es_.group[e]].part_id));
    }
    {
      auto& a = arr("element_id", 1);
      for (std::size_t e = 0; e < ne; ++e) a.values.push_back(static_cast<double>(es_.id[e]));
    }
    const std::pair<const char*, std::vector<std::array<Real, 5>>*> stress_arrays[] = {
        {"stress_bottom", &sb}, {"stress_mid", &smid}, {"stress_top", &st}};
    for (const auto& [name, v] : stress_arrays) {
      auto& a = arr(name, 6);
      for (std::size_t e = 0; e < ne; ++e)
        for (Real x : global6(rot[e], (*v)[e])) a.values.push_back(x);
    }
    {
      auto& a = arr("stress", 6);
      for (std::size_t e = 0; e < ne; ++e)
        for (Real x : global6(rot[e], smid[e])) a.values.push_back(x);
    }
    {
      auto& a = arr("von_mises", 1);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto& s = smid[e];
        a.values.push_back(std::sqrt(s[0] * s[0] + s[1] * s[1] - s[0] * s[1] + 3 * (s[2] * s[2] + s[3] * s[3] + s[4] * s[4])));
      }
    }
    {
      auto& a = arr("effective_plastic_strain", 1);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        const ShellGroup& g = groups_[es_.group[e]];
        Real mx = 0;
        for (int q = 0; q < g.gauss; ++q)
          for (Index k = 0; k < static_cast<Index>(g.points.size()); ++k) mx = std::max(mx, point_epsp(*S, le, g, q, k));
        a.values.push_back(mx);
      }
    }
    {
      auto& a = arr("thickness", 1);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        a.values.push_back(S->t[le]);
      }
    }
    {
      // per unit volume (current area x thickness), as the solids' internal_energy
      auto& a = arr("internal_energy", 1);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        const auto& c = es_.nodes[e];
        // half the cross product of the diagonals (a triangle: of two edges)
        const Vec3 d1 = n.x[c[2]] - n.x[c[0]];
        const Vec3 d2 = es_.triangle[e] ? Vec3(n.x[c[1]] - n.x[c[0]]) : Vec3(n.x[c[3]] - n.x[c[1]]);
        const Real area = 0.5 * d1.cross(d2).norm();
        const Real vol = area * S->t[le];
        a.values.push_back(vol > 0 ? S->internal_energy[le] / vol : 0.0);
      }
    }
    {
      auto& a = arr("resultants", 8);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        for (Real x : S->resultant[le]) a.values.push_back(x);
      }
    }
    {
      auto& a = arr("eroded", 1);
      for (std::size_t e = 0; e < ne; ++e) a.values.push_back(es_.eroded[e] ? 1.0 : 0.0);
    }
    // per-layer failure of *MAT_054/055 points: 4 modes (fibre tension, fibre compression, matrix
    // tension, matrix compression; 1 failed) per point, bottom to top, padded with 0 to the
    // largest point count; docs/output.md
    std::size_t npmax = 0;
    bool any_comp = false;
    for (const auto& g : groups_) {
      npmax = std::max(npmax, g.points.size());
      for (const auto& p : g.points) any_comp = any_comp || p.law == km::Law::CompositeDamage;
    }
    if (any_comp) {
      auto& a = arr("layer_failure", static_cast<int>(4 * npmax));
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        const auto& gr = groups_[es_.group[e]];
        const auto& pts = gr.points;
        const Real* he = S->history.data() + S->history_offset[le];
        for (std::size_t k = 0; k < npmax; ++k)
          for (int q = 0; q < 4; ++q) {
            Real flag = 0;  // ELFORM 16: failed at any of the in-plane points
            if (k < pts.size() && pts[k].law == km::Law::CompositeDamage)
              for (int gp = 0; gp < gr.gauss; ++gp) flag = std::max(flag, he[gp * gr.history + pts[k].hist + q]);
            a.values.push_back(flag);
          }
      }
    }
    // *DATABASE_EXTENT_BINARY NEIPS > 0: LS-DYNA's extra history variables 1..NEIPS of the bottom,
    // middle and top points (the middle: the centre point, or the mean of the two centre points);
    // ELFORM 16: the mean over the in-plane points, a failure flag the smallest. docs/output.md
    if (const int neips = m_.output.extent.neips; neips > 0) {
      const char* names[3] = {"history_bottom", "history_mid", "history_top"};
      for (int l = 0; l < 3; ++l) {
        auto& a = arr(names[l], neips);
        for (std::size_t e = 0; e < ne; ++e) {
          const auto [S, le] = state_at(static_cast<Index>(e), cache);
          const auto& gr = groups_[es_.group[e]];
          const std::size_t np = gr.points.size();
          const std::size_t k0 = l == 0 ? 0 : l == 2 ? np - 1 : (np - 1) / 2, k1 = l == 1 ? np / 2 : k0;
          for (int i = 0; i < neips; ++i) {
            a.values.push_back((lsdyna_history(*S, le, e, k0, i) + lsdyna_history(*S, le, e, k1, i)) / 2);
          }
        }
      }
    }
    // *DATABASE_EXTENT_BINARY MAXINT > 3: every through-thickness point, bottom to top (the order
    // the points are stored in), stress (global), plastic strain and NEIPS history variables; 0
    // beyond an element's point count (ELFORM 16: the mean over the in-plane points). docs/output.md
    if (const int maxint = m_.output.extent.maxint; maxint > 3) {
      const int neips = std::max(m_.output.extent.neips, 0);
      auto& sp = arr("stress_points", 6 * maxint);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        const Index np = static_cast<Index>(groups_[es_.group[e]].points.size());
        for (Index k = 0; k < maxint; ++k)
          for (Real x : k < np ? global6(rot[e], layer_stress(*S, le, e, k)) : std::array<Real, 6>{}) sp.values.push_back(x);
      }
      auto& ep = arr("plastic_strain_points", maxint);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        const Index np = static_cast<Index>(groups_[es_.group[e]].points.size());
        for (Index k = 0; k < maxint; ++k) ep.values.push_back(k < np ? layer_epsp(*S, le, e, k) : 0.0);
      }
      if (neips > 0) {
        auto& hp = arr("history_points", neips * maxint);
        for (std::size_t e = 0; e < ne; ++e) {
          const auto [S, le] = state_at(static_cast<Index>(e), cache);
          const std::size_t np = groups_[es_.group[e]].points.size();
          for (std::size_t k = 0; k < static_cast<std::size_t>(maxint); ++k)
            for (int i = 0; i < neips; ++i) hp.values.push_back(k < np ? lsdyna_history(*S, le, e, k, i) : 0.0);
        }
      }
    }
    for (int side = 0; side < 2; ++side) {
      auto& a = arr(side == 0 ? "strain_bottom" : "strain_top", 6);
      for (std::size_t e = 0; e < ne; ++e) {
        const auto [S, le] = state_at(static_cast<Index>(e), cache);
        for (Real x : surface_strain(*S, le, e, side, rot[e])) a.values.push_back(x);
      }
    }
    f.blocks.push_back(std::move(blk));
  }

 private:
  struct StateCache;  // below, with state_at()
  struct BlockRef {
    std::size_t group;
    Index e0, e1;
  };

  /// LS-DYNA's extra history variable i + 1 of point k of element e (0 where the material has
  /// none): *MAT_003 back stress xx yy xy (yz zx 0), element frame; *MAT_054/055 ef ec em ed
  /// (1 elastic, 0 failed). ELFORM 16: the mean over the in-plane points, a flag the smallest.
  Real lsdyna_history(const ShellElementState& S, Index le, std::size_t e, std::size_t k, int i) const {
    const auto& gr = groups_[es_.group[e]];
    const auto& p = gr.points[k];
    const Real* he = S.history.data() + S.history_offset[le];
    Real v = 0;
    for (int gp = 0; gp < gr.gauss; ++gp) {
      const Real* h = he + gp * gr.history + p.hist;
      if (p.law == km::Law::PlasticKinematic && i < 3) {
        v += h[1 + i] / gr.gauss;
      } else if (p.law == km::Law::CompositeDamage && i < 4) {
        const Real f = km::composite_lsdyna_flag(h, i);
        v = gp == 0 ? f : std::min(v, f);
      }
    }
    return v;
  }

  /// Rotation global -> element frame of element e at x^n (identity for a degenerate element).
  Mat3 element_rotation(std::size_t e) const {
    std::array<Vec3, 4> X;
    for (int a = 0; a < 4; ++a) X[a] = s_.nodes.x[es_.nodes[e][a]];
    const auto geo = ke::shell_geometry(X);
    return geo.valid ? geo.r : Mat3::Identity();
  }

  /// Element-frame plane stress (xx yy xy yz zx) as the global tensor xx yy zz xy yz zx.
  static std::array<Real, 6> global6(const Mat3& rot, const std::array<Real, 5>& s) {
    Mat3 l;
    l << s[0], s[2], s[4], s[2], s[1], s[3], s[4], s[3], 0;
    const Mat3 gm = rot.transpose() * l * rot;
    return {gm(0, 0), gm(1, 1), gm(2, 2), gm(0, 1), gm(1, 2), gm(2, 0)};
  }

  /// In-plane strain eps_m + z kappa at the bottom (side 0) or top (side 1) surface of element e,
  /// global tensor xx yy zz xy yz zx (tensor shear components). The surfaces are half a thickness
  /// either side of the points' centroid sum wf zf (sum wf = 1): the section's mid-surface for
  /// Gauss points and for layers alike (the outer point's zf -/+ wf/2 is a layer's face, not the
  /// surface, for Gauss points).
  std::array<Real, 6> surface_strain(const ShellElementState& S, Index le, std::size_t e, int side, const Mat3& rot) const {
    const auto& g = groups_[es_.group[e]];
    Real zc = 0;
    for (const auto& p : g.points) zc += p.wf * p.zf;
    const Real z = S.t[le] * (zc + (side == 0 ? -0.5 : 0.5)) + g.offset;
    const auto& s = S.strain[le];
    Mat3 l;
    const Real xx = s[0] + z * s[3], yy = s[1] + z * s[4], xy = 0.5 * (s[2] + z * s[5]);
    l << xx, xy, 0, xy, yy, 0, 0, 0, 0;
    const Mat3 gm = rot.transpose() * l * rot;
    return {gm(0, 0), gm(1, 1), gm(2, 2), gm(0, 1), gm(1, 2), gm(2, 0)};
  }

  /// Stage elements of *DATABASE_HISTORY_SHELL(_SET), in the deck's order (rigid shells and
  /// shells of other stages are not among them).
  void build_history_elements() {
    if (m_.output.history_shells.empty()) return;
    std::vector<Index> of_model(m_.shells.size(), -1);
    for (std::size_t e = 0; e < es_.size(); ++e) of_model[es_.model_index[e]] = static_cast<Index>(e);
    for (Index ms : m_.output.history_shells) {
      if (ms >= 0 && static_cast<std::size_t>(ms) < of_model.size() && of_model[ms] >= 0) {
        history_elems_.push_back(of_model[ms]);
      } else if (ms >= 0 && static_cast<std::size_t>(ms) < m_.shells.size()) {
        warnings_.push_back(fmt::format("shell {} of *DATABASE_HISTORY_SHELL is not a deformable shell: not written to elout",
                                        m_.shells.id[ms]));
      }
    }
  }

  /// Stress of point k of element e in the element frame.
  km::ShellStress element_stress(const ShellElementState& S, std::size_t e, Index k) const {
    if (!groups_[es_.group[e]].any_angle) return S.sigma[k];
    return km::to_element_frame(S.sigma[k], S.pc[k], S.ps[k]);
  }

  /// Stress of layer k (through-thickness point) of element e in the element frame: the point's
  /// stress, or for ELFORM 16 the mean over its four in-plane points.
  km::ShellStress layer_stress(const ShellElementState& S, Index le, std::size_t e, Index k) const {
    const ShellGroup& g = groups_[es_.group[e]];
    const Index o = S.point_offset[le];
    if (g.gauss == 1) return element_stress(S, e, o + k);
    const Index np = static_cast<Index>(g.points.size());
    km::ShellStress m{0, 0, 0, 0, 0};
    for (int q = 0; q < g.gauss; ++q) {
      const auto s = element_stress(S, e, o + q * np + k);
      for (int c = 0; c < 5; ++c) m[c] += s[c] / g.gauss;
    }
    return m;
  }

  /// Effective plastic strain of layer k at in-plane point q of element le of S (group g): slot
  /// kShellEpsp of the point's history span for *MAT_003/024 layers, 0 for the others.
  static Real point_epsp(const ShellElementState& S, Index le, const ShellGroup& g, int q, Index k) {
    const ShellPoint& p = g.points[static_cast<std::size_t>(k)];
    if (p.law != km::Law::PlasticKinematic && p.law != km::Law::PiecewiseLinear) return 0;
    return S.history[static_cast<std::size_t>(S.history_offset[le] + q * g.history + p.hist + km::kShellEpsp)];
  }

  /// Effective plastic strain of layer k of element e (ELFORM 16: the largest of its in-plane points).
  Real layer_epsp(const ShellElementState& S, Index le, std::size_t e, Index k) const {
    const ShellGroup& g = groups_[es_.group[e]];
    Real m = 0;
    for (int q = 0; q < g.gauss; ++q) m = std::max(m, point_epsp(S, le, g, q, k));
    return m;
  }

  /// Volume mean of the effective plastic strain of element e: sum over its through-thickness
  /// points of wf epsp (ELFORM 16: the mean over its in-plane points). Elastic groups have none
  /// (and their batches stay in their lane blocks).
  Real mean_epsp(std::size_t e, StateCache& cache) const {
    const ShellGroup& g = groups_[es_.group[e]];
    if (std::all_of(g.points.begin(), g.points.end(),
                    [](const ShellPoint& p) { return p.law == km::Law::Elastic; }))
      return 0;
    const auto [S, le] = state_at(static_cast<Index>(e), cache);
    const Index np = static_cast<Index>(g.points.size());
    Real m = 0;
    for (int q = 0; q < g.gauss; ++q)
      for (Index k = 0; k < np; ++k) m += g.points[static_cast<std::size_t>(k)].wf * point_epsp(*S, le, g, q, k);
    return m / g.gauss;
  }

  /// The elements around each node of State::shell_plastic_strain (once, at initialisation).
  void build_nodal_plastic_strain() {
    const auto& req = s_.shell_plastic_strain.nodes;
    if (req.empty()) return;
    std::vector<Index> slot(s_.nodes.size(), -1);
    for (std::size_t k = 0; k < req.size(); ++k) slot[req[k]] = static_cast<Index>(k);
    std::vector<std::vector<std::pair<Index, Real>>> around(req.size());
    StateCache cache;
    for (std::size_t e = 0; e < es_.size(); ++e) {
      const int nn = es_.triangle[e] ? 3 : 4;
      for (int a = 0; a < nn; ++a)
        if (const Index k = slot[es_.nodes[e][a]]; k >= 0) {
          const auto [S, le] = state_at(static_cast<Index>(e), cache);
          around[k].push_back({static_cast<Index>(e), S->area0[le] / nn});
        }
    }
    ep_offset_.assign(1, 0);
    for (const auto& list : around) {
      for (const auto& [e, w] : list) {
        ep_elem_.push_back(e);
        ep_weight_.push_back(w);
      }
      ep_offset_.push_back(static_cast<Index>(ep_elem_.size()));
    }
    s_.shell_plastic_strain.value.assign(req.size(), 0);
  }

  /// State::shell_plastic_strain of this cycle: sum w_e mean_epsp(e) / sum w_e over each node's elements.
  void nodal_plastic_strain() const {
    auto& v = s_.shell_plastic_strain.value;
    StateCache cache;
    for (std::size_t k = 0; k + 1 < ep_offset_.size(); ++k) {
      Real num = 0, den = 0;
      for (Index j = ep_offset_[k]; j < ep_offset_[k + 1]; ++j) {
        num += ep_weight_[j] * mean_epsp(static_cast<std::size_t>(ep_elem_[j]), cache);
        den += ep_weight_[j];
      }
      v[k] = den > 0 ? num / den : 0;
    }
  }

  /// Splits the blocks into chunks of consecutive blocks (about two per thread; one for one
  /// thread) and marks the element corners whose node is used by more than one chunk. Every
  /// node's force and moment is the sum (0 + f_1) + f_2 + ... of its element corners in element
  /// then corner order, added to the node's force afterwards, whatever the split: summed in place
  /// in node_sum_ when one chunk owns the node, from shared_buf_ (the corners of shared nodes in
  /// element order) otherwise. The split changes only the speed, not one bit.
  void build_chunks(int threads) {
    if (threads == chunk_threads_) return;
    chunk_threads_ = threads;
    const std::size_t nb = blocks_.size();
    const std::size_t want = threads <= 1 ? 1 : 2 * static_cast<std::size_t>(threads);
    const std::size_t nc = std::max<std::size_t>(1, std::min(want, nb));
    chunk_begin_.assign(nc + 1, 0);
    for (std::size_t c = 0; c <= nc; ++c) chunk_begin_[c] = nb * c / nc;
    const std::size_t nn = s_.nodes.size();
    std::vector<Index> owner(nn, -1);  // -1 untouched, >= 0 one chunk, -2 several
    for (std::size_t c = 0; c < nc; ++c)
      for (std::size_t b = chunk_begin_[c]; b < chunk_begin_[c + 1]; ++b)
        for (Index e = blocks_[b].e0; e < blocks_[b].e1; ++e)
          for (Index a : es_.nodes[e]) {
            const Index ci = static_cast<Index>(c);
            owner[a] = owner[a] == -1 || owner[a] == ci ? ci : -2;
          }
    owned_nodes_.clear();
    shared_nodes_.clear();
    std::vector<Index> pos(nn, -1);  // position of a shared node in shared_nodes_
    for (std::size_t i = 0; i < nn; ++i) {
      if (owner[i] >= 0) owned_nodes_.push_back(static_cast<Index>(i));
      if (owner[i] == -2) {
        pos[i] = static_cast<Index>(shared_nodes_.size());
        shared_nodes_.push_back(static_cast<Index>(i));
      }
    }
    scratch_.resize(static_cast<std::size_t>(std::max(1, omp_get_max_threads())));
    corner_shared_.assign(es_.size(), 0);
    chunk_shared_first_.assign(nc + 1, 0);
    shared_offsets_.assign(shared_nodes_.size() + 1, 0);
    std::size_t slots = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      chunk_shared_first_[c] = slots;
      for (std::size_t b = chunk_begin_[c]; b < chunk_begin_[c + 1]; ++b)
        for (Index e = blocks_[b].e0; e < blocks_[b].e1; ++e)
          for (int a = 0; a < 4; ++a)
            if (const Index i = es_.nodes[e][a]; owner[i] == -2) {
              corner_shared_[e] |= static_cast<std::uint8_t>(1u << a);
              ++shared_offsets_[pos[i] + 1];
              ++slots;
            }
    }
    chunk_shared_first_[nc] = slots;
    for (std::size_t k = 0; k < shared_nodes_.size(); ++k) shared_offsets_[k + 1] += shared_offsets_[k];
    shared_slots_.assign(slots, 0);
    std::vector<Index> fill(shared_offsets_.begin(), shared_offsets_.end() - 1);
    std::size_t r = 0;  // slot of the corner in shared_buf_: element then corner order
    for (std::size_t e = 0; e < es_.size(); ++e)
      for (int a = 0; a < 4; ++a)
        if (corner_shared_[e] & (1u << a)) shared_slots_[fill[pos[es_.nodes[e][a]]]++] = r++;
    shared_buf_.assign(6 * slots, 0.0);
    node_sum_.assign(nn, {0, 0, 0, 0, 0, 0});
  }

  /// The forces and moments of element e's corners (corner a's force, moment at
  /// f[(6 a + q) stride], q = 0..5) to its nodes' sums, or to shared_buf_ (at cursor, which
  /// advances) for the corners whose node several chunks use.
  void emit_forces(Index e, const Real* f, int stride, std::size_t& cursor) {
    const unsigned sh = corner_shared_[e];
    const auto& c = es_.nodes[e];
    for (int a = 0; a < 4; ++a) {
      const Real* p = f + 6 * a * stride;
      Real* d = (sh & (1u << a)) ? shared_buf_.data() + 6 * cursor++ : nullptr;
      if (d) {
        for (int q = 0; q < 6; ++q) d[q] = p[q * stride];
      } else {
        Real* s = node_sum_[c[a]].data();
        for (int q = 0; q < 6; ++q) s[q] += p[q * stride];
      }
    }
  }

  /// Lumped mass rho t A / 4 per node (/ 3 for triangles) and rotary inertia I = m_node A / 8
  /// (Kennedy, Belytschko & Lin 1986, eq. 16; docs/shells.md).
  void lump_mass() {
    auto& n = s_.nodes;
    for (std::size_t e = 0; e < es_.size(); ++e) {
      const int nn = es_.triangle[e] ? 3 : 4;
      const Real mn = es_.mass[e] / nn;
      const Real in = mn * es_.area0[e] / 8;
      for (int a = 0; a < nn; ++a) {
        const Index i = es_.nodes[e][a];
        n.mass[i] += mn;
        n.inertia[i] += in;
        n.flags[i] |= state::kNodeHasMass;
      }
    }
  }

  /// Adds the element sums to the nodes (and zeroes node_sum_ for the next cycle).
  void gather() {
    auto& f = s_.nodes.f;
    auto& mo = s_.nodes.moment;
    const std::int64_t no = static_cast<std::int64_t>(owned_nodes_.size());
#pragma omp parallel for schedule(static) if (no > 8 * kParallelMin)
    for (std::int64_t k = 0; k < no; ++k) {
      const Index i = owned_nodes_[k];
      auto& p = node_sum_[i];
      f[i] += Vec3(p[0], p[1], p[2]);
      mo[i] += Vec3(p[3], p[4], p[5]);
      p = {0, 0, 0, 0, 0, 0};
    }
    const std::int64_t ns = static_cast<std::int64_t>(shared_nodes_.size());
#pragma omp parallel for schedule(static) if (ns > 8 * kParallelMin)
    for (std::int64_t k = 0; k < ns; ++k) {
      const Index i = shared_nodes_[k];
      Vec3 fs = Vec3::Zero(), ms = Vec3::Zero();
      for (Index s = shared_offsets_[k]; s < shared_offsets_[k + 1]; ++s) {
        const Real* p = shared_buf_.data() + 6 * shared_slots_[s];
        fs += Vec3(p[0], p[1], p[2]);
        ms += Vec3(p[3], p[4], p[5]);
      }
      f[i] += fs;
      mo[i] += ms;
    }
  }

  /// Advances the through-thickness points [o, o + np) (history span he) with the rates r over
  /// dtp; adds the points' weighted stress work per volume to de, their thickness strain to dzz,
  /// and counts the failed points in nfailed.
  void update_points(ShellElementState& S, const ShellGroup& g, Index o, Real* he, const ke::ShellRates& r, Real t, Real dtp,
                     const PointContext& pc, Real& de, Real& dzz, Index& nfailed) {
    const Index np = static_cast<Index>(g.points.size());
    for (Index k = 0; k < np; ++k) {
      const ShellPoint& p = g.points[k];
      const Real z = t * p.zf + g.offset;
      km::ShellStrain d{dtp * (r.dm[0] + z * r.k[0]), dtp * (r.dm[1] + z * r.k[1]), dtp * (r.dm[2] + z * r.k[2]),
                        dtp * r.gs[0], dtp * r.gs[1]};
      if (g.any_angle) d = km::to_material_frame(d, S.pc[o + k], S.ps[o + k]);
      km::ShellStress& s = S.sigma[o + k];
      const km::ShellStress s0 = s;
      km::ShellPointResult res;
      if (S.point_failed[o + k]) {
        s = {0, 0, 0, 0, 0};  // a failed point carries nothing
        ++nfailed;
      } else {
        Real* h = he + p.hist;
        res = km::update_plane_stress(p, g.kappa, d, s, h, pc);
        if (g.can_fail && (res.failed_now || (p.law == km::Law::CompositeDamage && h[km::kCompFailed] != 0))) {
          S.point_failed[o + k] = 1;
          s = {0, 0, 0, 0, 0};
          ++nfailed;
        }
      }
      Real w = 0;
      for (int q = 0; q < 5; ++q) w += 0.5 * (s0[q] + s[q]) * d[q];
      de += p.wf * w;
      dzz += p.wf * res.d_eps_zz;
    }
  }

  /// Resultants of the through-thickness points [o, o + np) of element e (thickness t).
  static ke::ShellResultants point_resultants(const ShellElementState& S, const ShellGroup& g, Index o, Real t) {
    ke::ShellResultants rs;
    const Index np = static_cast<Index>(g.points.size());
    for (Index k = 0; k < np; ++k) {
      const ShellPoint& p = g.points[k];
      const km::ShellStress s = g.any_angle ? km::to_element_frame(S.sigma[o + k], S.pc[o + k], S.ps[o + k])
                                            : S.sigma[o + k];
      const Real w = t * p.wf, z = t * p.zf + g.offset;
      for (int q = 0; q < 3; ++q) {
        rs.n[q] += w * s[q];
        rs.m[q] += w * z * s[q];
      }
      rs.q[0] += w * s[3];
      rs.q[1] += w * s[4];
    }
    return rs;
  }

  /// The end of an element's cycle (both element forms): resultants for output, the nodal
  /// forces and moments (local fl, ml of the frame gc) into the element's buffer, the stable step
  /// and TFAIL deletion.
  void finish_element(ShellElementState& S, Index le, Index e, const ShellGroup& g, const std::array<Vec3, 4>& X, const ke::ShellGeometry& gc,
                      const ke::ShellResultants& rs, const std::array<Vec3, 4>& fl, const std::array<Vec3, 4>& ml, Real t,
                      bool tri, int isdo, Real tss, std::array<Real, 24>& fe, BlockStats& st) {
    auto& res = S.resultant[le];
    res = {rs.n[0], rs.n[1], rs.n[2], rs.m[0], rs.m[1], rs.m[2], rs.q[0], rs.q[1]};
    const Mat3 rt = gc.r.transpose();
    bool finite = true;
    for (int a = 0; a < 4; ++a) {
      const Vec3 fg = -(rt * fl[a]);
      const Vec3 mg = -(rt * ml[a]);
      for (int q = 0; q < 3; ++q) {
        fe[a * 6 + q] = fg[q];
        fe[a * 6 + 3 + q] = mg[q];
      }
      finite = finite && fg.allFinite() && mg.allFinite();
    }
    if (!finite && st.non_finite < 0) st.non_finite = e;
    // stable step: L / c, c = sqrt(E / (rho (1 - nu^2))); the bound on the run's step is that
    // times sqrt(A0 / A) once the element has grown (TFAIL keeps L / c): the stiffness of its rotational modes (transverse shear, bending, drilling)
    // grows with the area A while the nodes keep the rotary inertia m A0 / 8 of the initial
    // area, and L (area / longest side) does not see an element drawn out along one side
    // (docs/shells.md, "Time step")
    const Real l = ke::shell_characteristic_length(X, gc.area, tri, isdo);
    const Real rho = (g.rho_mean * S.t0[le] + g.marea) / t;
    const Real dte = l / std::sqrt(g.wave_modulus / rho);
    if (g.tfail > 0) {
      // *MAT_054/055 TFAIL: 0 < TFAIL <= 0.1 deletes the element when its step TSSFAC dt_e is
      // below TFAIL; TFAIL > 0.1 when dt_e / (dt_e of its first cycle) is below TFAIL
      if (es_.dt0[e] == 0) es_.dt0[e] = dte;
      if (g.tfail <= 0.1 ? tss * dte < g.tfail : dte < g.tfail * es_.dt0[e]) {
        erode(S, le, e, fe, st);
        return;
      }
    }
    const Real dt_bound = gc.area > S.area0[le] ? dte * std::sqrt(S.area0[le] / gc.area) : dte;
    if (dt_bound < st.dt) {
      st.dt = dt_bound;
      st.dt_elem = e;
    }
  }

  /// One cycle of ELFORM 16 element e (docs/shells.md, "ELFORM 16"): the steps of the one-point
  /// element at the four in-plane Gauss points (shell_fi.hpp), no hourglass control. The membrane
  /// rates and forces of a warped element are taken on the mean plane (velocity v - z e3 x w of
  /// the point under each node, shell_bwc.hpp's heights), or with IHQ 8 from the velocities less
  /// the element's rigid motion and with the forces projected alike (shell_full_projection), so
  /// that a rigid rotation of a warped element strains nothing.
  void run_full(ShellElementState& S, Index le, Index e, const ShellGroup& g, const std::array<Vec3, 4>& X, const std::array<Vec3, 4>& V,
                const std::array<Vec3, 4>& W, Real dtp, const PointContext& pc, bool istupd, int isdo, Real tss,
                std::array<Real, 24>& fe, BlockStats& st) {
    Real t = S.t[le];
    const Index o = S.point_offset[le], np = static_cast<Index>(g.points.size());
    const bool projection = g.ihq == 8;  // IHQ 8: the full projection of warped elements
    auto mean_plane = [projection](const ke::ShellGeometry& gg, const ke::ShellWarp& wp, std::array<Vec3, 4>& v,
                                   std::array<Vec3, 4>& w) {
      if (!wp.active) return;
      if (projection) {
        ke::shell_full_project_velocities(ke::shell_full_projection(gg, wp), v, w);
        return;
      }
      for (int a = 0; a < 4; ++a) {
        v[a][0] -= wp.z[a] * w[a][1];
        v[a][1] += wp.z[a] * w[a][0];
      }
    };
    if (dtp > 0) {
      std::array<Vec3, 4> Xm;
      for (int a = 0; a < 4; ++a) Xm[a] = X[a] - (0.5 * dtp) * V[a];
      const ke::ShellGeometry gm = ke::shell_geometry(Xm);
      const ke::ShellFullGeometry fm = ke::shell_full_geometry(gm);
      if (!fm.valid) {
        if (st.bad < 0) st.bad = e;
        fe.fill(0);
        return;
      }
      std::array<Vec3, 4> vl, wl;
      for (int a = 0; a < 4; ++a) {
        vl[a] = gm.r * V[a];
        wl[a] = gm.r * W[a];
      }
      mean_plane(gm, ke::shell_warp(gm, Xm, false), vl, wl);
      Real de = 0, dzz = 0;
      Index nfailed = 0;
      std::array<Real, 6> dstrain{};
      Real* he = S.history.data() + S.history_offset[le];
      for (int q = 0; q < g.gauss; ++q) {
        const ke::ShellRates r = ke::shell_full_rates(fm, q, vl, wl);
        Real deq = 0, dzzq = 0;
        update_points(S, g, o + q * np, he + q * g.history, r, t, dtp, pc, deq, dzzq, nfailed);
        const Real wq = fm.wdet[q];
        de += deq * wq;
        dzz += dzzq * wq / gm.area;
        for (int c = 0; c < 3; ++c) {
          dstrain[c] += r.dm[c] * wq / gm.area;
          dstrain[3 + c] += r.k[c] * wq / gm.area;
        }
      }
      S.internal_energy[le] += de * t;
      if (g.pfl < 100 && nfailed > 0) crashfront_start(S, g, o, e, st);
      if (g.can_fail && nfailed == g.gauss * np) {
        erode(S, le, e, fe, st);
        return;
      }
      auto& sn = S.strain[le];
      for (int c = 0; c < 6; ++c) sn[c] += dtp * dstrain[c];
      if (istupd) {
        t *= 1 + dzz;
        S.t[le] = t;
      }
    }
    const ke::ShellGeometry gc = ke::shell_geometry(X);
    const ke::ShellFullGeometry fc = ke::shell_full_geometry(gc);
    if (!fc.valid || !ke::shell_corners_convex(X, gc.r.row(2).transpose(), false)) {
      if (st.bad < 0) st.bad = e;
      fe.fill(0);
      return;
    }
    std::array<Vec3, 4> fl, ml;
    for (int a = 0; a < 4; ++a) {
      fl[a].setZero();
      ml[a].setZero();
    }
    ke::ShellResultants mean;
    for (int q = 0; q < g.gauss; ++q) {
      const ke::ShellResultants rs = point_resultants(S, g, o + q * np, t);
      ke::shell_full_internal_force(fc, q, rs, fl, ml);
      const Real wq = fc.wdet[q] / gc.area;
      for (int c = 0; c < 3; ++c) {
        mean.n[c] += wq * rs.n[c];
        mean.m[c] += wq * rs.m[c];
      }
      mean.q[0] += wq * rs.q[0];
      mean.q[1] += wq * rs.q[1];
    }
    const ke::ShellWarp wc = ke::shell_warp(gc, X, false);
    if (wc.active && projection)  // the work conjugate of the projected velocities
      ke::shell_full_project_forces(ke::shell_full_projection(gc, wc), fl, ml);
    else if (wc.active)  // the membrane forces act on the mean-plane velocity v - z e3 x w
      for (int a = 0; a < 4; ++a) {
        ml[a][0] += wc.z[a] * fl[a][1];
        ml[a][1] -= wc.z[a] * fl[a][0];
      }
    if (dtp > 0) {
      std::array<Vec3, 4> vl, wl;
      for (int a = 0; a < 4; ++a) {
        vl[a] = gc.r * V[a];
        wl[a] = gc.r * W[a];
      }
      const Real kd = kShellDrillingFactor * g.g_mean * t * gc.area / 4;
      S.internal_energy[le] += ke::shell_drilling(gc, kd, vl, wl, dtp, S.q_drill[le], fl, ml, true);
    }
    finish_element(S, le, e, g, X, gc, mean, fl, ml, t, false, isdo, tss, fe, st);
  }

  /// One cycle of element e (its state S at le) on the scalar path; its corner forces and moments to fe.
  void scalar_element(ShellElementState& S, Index le, Index e, const ShellGroup& g, Real dtp, PointContext pc, bool istupd, int isdo, Real tss,
                      std::array<Real, 24>& fe, BlockStats& st) {
    const auto& nx = s_.nodes.x;
    const auto& nv = s_.nodes.v;
    const auto& nw = s_.nodes.w;
    const Index np = static_cast<Index>(g.points.size());
    const auto& c = es_.nodes[e];
    if (es_.eroded[e]) {
      fe.fill(0);
      return;
    }
    pc.crashfront = any_dead_ && (node_dead_[c[0]] || node_dead_[c[1]] || node_dead_[c[2]] || node_dead_[c[3]]);
    const bool tri = es_.triangle[e] != 0;
    std::array<Vec3, 4> X, V, W;
    for (int a = 0; a < 4; ++a) {
      X[a] = nx[c[a]];
      V[a] = nv[c[a]];
      W[a] = nw[c[a]];
    }
    if (g.gauss > 1) {
      run_full(S, le, e, g, X, V, W, dtp, pc, istupd, isdo, tss, fe, st);
      return;
    }
    Real t = S.t[le];
    const Index o = S.point_offset[le];
    bool warp_acted = false;  // the warping correction acted in this cycle
    if (dtp > 0) {
      std::array<Vec3, 4> Xm;
      for (int a = 0; a < 4; ++a) Xm[a] = X[a] - (0.5 * dtp) * V[a];
      const ke::ShellGeometry gm = ke::shell_geometry(Xm);
      if (!gm.valid) {
        if (st.bad < 0) st.bad = e;
        fe.fill(0);
        return;
      }
      std::array<Vec3, 4> vl, wl;
      for (int a = 0; a < 4; ++a) {
        vl[a] = gm.r * V[a];
        wl[a] = gm.r * W[a];
      }
      ke::ShellRates r = ke::shell_rates(gm, vl, wl);
      if (g.warping) {
        const ke::ShellWarp wp = ke::shell_warp(gm, Xm, tri);
        if (wp.active) ke::shell_warp_rates(wp, r);
        warp_acted = wp.active;
      }
      if (g.edge_shear) {
        const ke::ShellEdgeShear es = ke::shell_edge_shear(gm, tri);
        if (es.active) ke::shell_edge_shear_rates(es, wl, r);
      }
      Real de = 0, dzz = 0;
      Index nfailed = 0;
      update_points(S, g, o, S.history.data() + S.history_offset[le], r, t, dtp, pc, de, dzz, nfailed);
      S.internal_energy[le] += de * t * gm.area;
      if (g.pfl < 100 && nfailed > 0) crashfront_start(S, g, o, e, st);
      if (g.can_fail && nfailed == np) {
        // every point through the thickness has failed: the element is deleted
        erode(S, le, e, fe, st);
        return;
      }
      auto& sn = S.strain[le];
      for (int q = 0; q < 3; ++q) {
        sn[q] += dtp * r.dm[q];
        sn[3 + q] += dtp * r.k[q];
      }
      if (istupd) {
        t *= 1 + dzz;
        S.t[le] = t;
      }
    }
    const ke::ShellGeometry gc = ke::shell_geometry(X);
    if (!gc.valid || !ke::shell_corners_convex(X, gc.r.row(2).transpose(), tri)) {
      if (st.bad < 0) st.bad = e;
      fe.fill(0);
      return;
    }
    const ke::ShellResultants rs = point_resultants(S, g, o, t);
    std::array<Vec3, 4> fl, ml;
    const ke::ShellWarp wc = g.warping ? ke::shell_warp(gc, X, tri) : ke::ShellWarp{};
    ke::shell_internal_force(gc, wc.active ? ke::shell_warp_resultants(wc, rs) : rs, fl, ml);
    if (g.edge_shear) {
      const ke::ShellEdgeShear es = ke::shell_edge_shear(gc, tri);
      if (es.active) ke::shell_edge_shear_moments(es, gc.area, rs.q, ml);
    }
    if (g.warping) warp_acted_[e] = (warp_acted || wc.active) ? 1 : 0;
    if (dtp > 0) {
      std::array<Vec3, 4> vl, wl;
      for (int a = 0; a < 4; ++a) {
        vl[a] = gc.r * V[a];
        wl[a] = gc.r * W[a];
      }
      if (!tri) {
        ke::ShellHourglassParams hp;
        hp.ihq = g.ihq;
        hp.qm = g.qm;
        hp.qb = g.qb;
        hp.qw = g.qw;
        hp.e = g.e_mean;
        hp.g = g.g_mean;
        hp.kappa = g.kappa;
        hp.t = t;
        hp.mnode = S.mass[le] / 4;
        hp.inode = hp.mnode * S.area0[le] / 8;
        // IHQ 6's stiffness takes the membrane modes on the mean plane also without ELFORM 10's
        // warping correction: a rigid rotation of a warped element must not load it
        const ke::ShellWarp wh = g.warping || g.ihq != 6 ? wc : ke::shell_warp(gc, X, tri);
        S.hourglass_energy[le] += wh.active ? ke::shell_hourglass_warped(gc, wh, hp, vl, wl, dtp, S.q_hg[le], fl, ml)
                                             : ke::shell_hourglass(gc, hp, vl, wl, dtp, S.q_hg[le], fl, ml);
      }
      // IHQ 6 holds a quadrilateral's in-plane hourglass modes by their bending stiffness: the
      // drilling term then leaves linear drilling rates free, as ELFORM 16's (docs/shells.md,
      // "Drilling rotation"); triangles (no hourglass modes) keep the per-corner tie
      const Real kd = kShellDrillingFactor * g.g_mean * t * gc.area / 4;
      S.internal_energy[le] += ke::shell_drilling(gc, kd, vl, wl, dtp, S.q_drill[le], fl, ml, g.ihq == 6 && !tri);
    }
    finish_element(S, le, e, g, X, gc, rs, fl, ml, t, tri, isdo, tss, fe, st);
  }

  void run_block(std::size_t b, Real dtp, std::size_t& cursor) {
    const BlockRef& br = blocks_[b];
    const ShellGroup& g = groups_[br.group];
    const bool istupd = m_.shell_control.istupd > 0;
    const int isdo = m_.timestep.isdo;
    const Real tss = m_.timestep.tssfac > 0 ? m_.timestep.tssfac : Real(0.9);
    PointContext pc;
    pc.dt = dtp;
    pc.method = km::shell_plasticity_method(m_.shell_control.miter);
    BlockStats st;
    if (batch_[br.group].np == 0) {  // the state is in sc_
      const Index base = sc_first_[br.group] - g.first;
      for (Index e = br.e0; e < br.e1; ++e) {
        std::array<Real, 24> fe{};  // per corner: force (3) and moment (3), global
        scalar_element(sc_, e + base, e, g, dtp, pc, istupd, isdo, tss, fe, st);
        emit_forces(e, fe.data(), 1, cursor);
      }
      for (Index e = br.e0; e < br.e1; ++e) {
        if (es_.eroded[e]) continue;
        st.internal += sc_.internal_energy[e + base];
        st.hourglass += sc_.hourglass_energy[e + base];
      }
      stats_[b] = st;
      return;
    }
    // the state is in the lane blocks of the block's batches
    const bool batched = dtp > 0 && shell_batch_path();
    for (Index e0 = br.e0; e0 < br.e1; e0 += kShellLanes) {
      const Index e1 = std::min<Index>(e0 + kShellLanes, br.e1);
      const std::size_t bi = block_batch_[b] + static_cast<std::size_t>((e0 - br.e0) / kShellLanes);
      if (bi + 2 < lane_off_.size()) {  // the next batch's lane block, while this one computes
        const char* nxt = reinterpret_cast<const char*>(lane_state_.data() + lane_off_[bi + 1]);
        const std::size_t bytes = sizeof(Real) * (lane_off_[bi + 2] - lane_off_[bi + 1]);
        for (std::size_t o = 0; o < bytes; o += 64) __builtin_prefetch(nxt + o);
      }
      if (!(batched && run_batch(br.group, bi, e0, e1, tss, cursor, st))) {
        ShellElementState& T = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
        load_batch(bi, T);
        for (Index e = e0; e < e1; ++e) {
          std::array<Real, 24> fe{};
          scalar_element(T, e - e0, e, g, dtp, pc, istupd, isdo, tss, fe, st);
          emit_forces(e, fe.data(), 1, cursor);
        }
        store_batch(bi, T);
      }
      // the energies in element order, as they stand after the cycle
      const Real* m = lane_state_.data() + lane_off_[bi];
      for (Index e = e0; e < e1; ++e) {
        if (es_.eroded[e]) continue;
        const int l = static_cast<int>(e - e0);
        st.internal += m[kLaneRowIe * kShellLanes + l];
        st.hourglass += m[kLaneRowHe * kShellLanes + l];
      }
    }
    stats_[b] = st;
  }

  /// Batch kernel parameters of the groups it takes (np = 0: the scalar path): quadrilaterals
  /// whose points are all *MAT_ELASTIC or all *MAT_054/055 with ALPH <= 0 and no EPSR, with or without
  /// material angles, ISTUPD 0, ISDO 0 or 2, ELFORM 2 or 10 (ELFORM 10 and BWC = 1: per cycle
  /// where the element is flat at both geometries, else the scalar path; not ELFORM 16).
  /// *MAT_054/055: per cycle where no mode, point or element fails (run_batch).
  void set_up_batches() {
    batch_.assign(groups_.size(), {});
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      const ShellGroup& g = groups_[gi];
      ShellBatchParams& p = batch_[gi];
      p.np = 0;
      const int np = static_cast<int>(g.points.size());
      if (np < 1 || np > kShellBatchMaxNip) continue;
      if (g.gauss > 1) continue;  // ELFORM 16: the scalar path
      if (g.ihq == 6) continue;   // the assumed-strain hourglass stiffness: the scalar path
      if (m_.shell_control.istupd > 0 || m_.timestep.isdo == 1) continue;
      bool elastic = true, composite = true;
      for (const auto& pt : g.points) {
        elastic = elastic && pt.law == km::Law::Elastic;
        composite = composite && pt.law == km::Law::CompositeDamage && !(pt.comp.alph > 0) && !pt.comp.ts_damage;
      }
      if (!elastic && !composite) continue;
      if (elastic && (g.can_fail || g.tfail > 0)) continue;
      for (int k = 0; k < np; ++k) {
        const ShellPoint& sp = g.points[k];
        const auto& e = sp.elastic;
        ShellBatchPoint& b = p.pt[k];
        b.zf = sp.zf;
        b.wf = sp.wf;
        b.c = e.e / (1.0 - e.pr * e.pr);  // as shell_elastic_update
        b.pr = e.pr;
        b.g = e.e / (2.0 * (1.0 + e.pr));
        b.kg = g.kappa * b.g;
        b.comp = sp.comp;
      }
      p.angle = g.any_angle;
      p.composite = composite;
      if (p.angle) {
        p.angle_uniform = true;
        const Index o0 = es_.point_offset[g.first];
        for (int k = 0; k < np; ++k) {
          p.pc0[k] = es_.pc[o0 + k];
          p.ps0[k] = es_.ps[o0 + k];
        }
        for (Index e = g.first; e < g.first + g.count && p.angle_uniform; ++e)
          for (int k = 0; k < np; ++k) {
            const Index o = es_.point_offset[e];
            if (std::memcmp(&es_.pc[o + k], &p.pc0[k], sizeof(Real)) != 0 ||
                std::memcmp(&es_.ps[o + k], &p.ps0[k], sizeof(Real)) != 0)
              p.angle_uniform = false;  // the same bits, or per element
          }
      }
      p.offset = g.offset;
      p.hg_stiffness = g.ihq == 4 || g.ihq == 5;
      p.qm = g.qm;
      p.qb = g.qb;
      p.qw = g.qw;
      p.e_mean = g.e_mean;
      p.g_mean = g.g_mean;
      p.kappa = g.kappa;
      p.drilling = kShellDrillingFactor;
      p.wave_modulus = g.wave_modulus;
      p.rho_mean = g.rho_mean;
      p.marea = g.marea;
      p.warping = g.warping;
      p.edge_shear = g.edge_shear;
      p.np = np;
    }
  }

  /// Where the element state lives from now on: the elements of the groups that the batch
  /// kernel takes in the lane blocks of their batches (block_batch_, lane_off_, for_each_lane_span's
  /// layout), the others in sc_ (group gi's elements from sc_first_[gi]); es_ keeps the
  /// connectivity, IDs, deletion flags and dt0 and drops its copy of the state.
  void set_up_lane_state() {
    block_batch_.assign(blocks_.size(), 0);
    std::size_t nbatch = 0, reals = 0;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const BlockRef& br = blocks_[b];
      block_batch_[b] = nbatch;
      const ShellBatchParams& p = batch_[br.group];
      for (Index e0 = br.e0; e0 < br.e1; e0 += kShellLanes, ++nbatch) {
        batch_e0_.push_back(e0);
        batch_n_.push_back(static_cast<int>(std::min<Index>(kShellLanes, br.e1 - e0)));
        batch_group_.push_back(br.group);
        lane_off_.push_back(reals);
        if (p.np > 0) reals += static_cast<std::size_t>(lane_state_rows(p)) * kShellLanes;
      }
    }
    lane_state_.assign(reals, 0.0);
    static_assert(kBlock % kShellLanes == 0, "a group's batches are every kShellLanes elements from its first");
    group_batch_.assign(groups_.size(), 0);
    for (std::size_t b = blocks_.size(); b-- > 0;) group_batch_[blocks_[b].group] = block_batch_[b];
    lane_rows_.clear();
    for (const ShellBatchParams& p : batch_) lane_rows_.push_back(lane_rows(p));
    for (std::size_t bi = 0; bi < nbatch; ++bi)
      if (batch_[batch_group_[bi]].np > 0) state_to_block(bi, es_, batch_e0_[bi], true);
    // the scalar groups' state to sc_: es_'s vectors without the batched elements (compacted in
    // place, group gi's elements from sc_first_[gi])
    sc_first_.assign(groups_.size(), 0);
    std::vector<std::uint8_t> keep(es_.size(), 0);
    Index kept_elems = 0;
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      const ShellGroup& g = groups_[gi];
      sc_first_[gi] = kept_elems;
      if (batch_[gi].np > 0) continue;
      std::fill(keep.begin() + g.first, keep.begin() + g.first + g.count, 1);
      kept_elems += g.count;
    }
    auto compact = [&](auto& v, const std::vector<Index>* offsets) {
      std::size_t w = 0;
      for (std::size_t e = 0; e < keep.size(); ++e) {
        if (!keep[e]) continue;
        const std::size_t a = offsets ? static_cast<std::size_t>((*offsets)[e]) : e;
        const std::size_t b = offsets ? static_cast<std::size_t>((*offsets)[e + 1]) : e + 1;
        for (std::size_t k = a; k < b; ++k) v[w++] = v[k];
      }
      v.resize(w);
      v.shrink_to_fit();
    };
    for (auto* v : {&es_.t, &es_.t0, &es_.area0, &es_.mass, &es_.internal_energy, &es_.hourglass_energy})
      compact(*v, nullptr);
    compact(es_.strain, nullptr);
    compact(es_.resultant, nullptr);
    compact(es_.q_hg, nullptr);
    compact(es_.q_drill, nullptr);
    compact(es_.sigma, &es_.point_offset);
    compact(es_.point_failed, &es_.point_offset);
    for (auto* v : {&es_.pc, &es_.ps}) compact(*v, &es_.point_offset);
    compact(es_.history, &es_.history_offset);
    for (auto* o : {&es_.point_offset, &es_.history_offset}) {
      std::vector<Index> c(1, 0);
      c.reserve(static_cast<std::size_t>(kept_elems) + 1);
      for (std::size_t e = 0; e < keep.size(); ++e)
        if (keep[e]) c.push_back(c.back() + (*o)[e + 1] - (*o)[e]);
      *o = std::move(c);
    }
    ShellElementState& c = sc_;
    c.t = std::move(es_.t);
    c.t0 = std::move(es_.t0);
    c.area0 = std::move(es_.area0);
    c.mass = std::move(es_.mass);
    c.point_offset = std::move(es_.point_offset);
    c.sigma = std::move(es_.sigma);
    c.history = std::move(es_.history);
    c.history_offset = std::move(es_.history_offset);
    c.point_failed = std::move(es_.point_failed);
    c.pc = std::move(es_.pc);
    c.ps = std::move(es_.ps);
    // the material angles are read only where a group has them (ShellGroup::any_angle): without
    // such a scalar group sc_ keeps none
    bool scalar_angles = false;
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) scalar_angles = scalar_angles || (batch_[gi].np == 0 && groups_[gi].any_angle);
    if (!scalar_angles) {
      c.pc = {};
      c.ps = {};
    }
    c.strain = std::move(es_.strain);
    c.resultant = std::move(es_.resultant);
    c.q_hg = std::move(es_.q_hg);
    c.q_drill = std::move(es_.q_drill);
    c.internal_energy = std::move(es_.internal_energy);
    c.hourglass_energy = std::move(es_.hourglass_energy);
    ShellElementState kept;
    kept.id = std::move(es_.id);
    kept.model_index = std::move(es_.model_index);
    kept.nodes = std::move(es_.nodes);
    kept.triangle = std::move(es_.triangle);
    kept.group = std::move(es_.group);
    kept.eroded = std::move(es_.eroded);
    kept.dt0 = std::move(es_.dt0);
    es_ = std::move(kept);
  }

  /// First lane row of each field in a batch block of a group (for_each_lane_span's order; ply
  /// k's accumulated strains at eps + 3 k, its packed flags at flags + k; -1: not kept).
  struct LaneRows {
    int t = -1, t0 = -1, mass = -1, area0 = -1, ie = -1, he = -1, strain = -1, qhg = -1, qdrill = -1, res = -1,
        sig = -1, pc = -1, ps = -1, eps = -1, flags = -1;
  };
  static LaneRows lane_rows(const ShellBatchParams& p) {
    static const ShellLanes L{};
    LaneRows r;
    int row = 0;
    for_each_lane_span(p, L, [&](const Real* first, int n, bool) {
      const std::pair<const Real*, int*> fields[] = {
          {L.t, &r.t}, {L.t0, &r.t0}, {L.mass, &r.mass}, {L.area0, &r.area0}, {L.ie, &r.ie}, {L.he, &r.he},
          {&L.strain[0][0], &r.strain}, {&L.qhg[0][0], &r.qhg}, {&L.qdrill[0][0], &r.qdrill}, {&L.res[0][0], &r.res},
          {&L.sig[0][0][0], &r.sig}, {&L.pc[0][0], &r.pc}, {&L.ps[0][0], &r.ps},
          {&L.hist[0][km::kCompEpsAA][0], &r.eps}};
      for (const auto& [ptr, dst] : fields)
        if (first == ptr) *dst = row;
      row += n;
    });
    r.flags = lane_span_rows(p);
    return r;
  }

  /// The state of elements [e0, e0 + n) of S (point and history offsets of S) to the lanes
  /// [0, n) of batch bi's block (the other lanes unchanged); all = false: only what a cycle
  /// changes (not t, which changes with ISTUPD only, t0, mass, area0 and the material angles).
  void state_to_block(std::size_t bi, const ShellElementState& S, Index e0, bool all) {
    const std::size_t gi = batch_group_[bi];
    const ShellGroup& g = groups_[gi];
    const ShellBatchParams& p = batch_[gi];
    const LaneRows& R = lane_rows_[gi];
    Real* m = lane_state_.data() + lane_off_[bi];
    auto at = [&](int row, int l) -> Real& { return m[static_cast<std::size_t>(row) * kShellLanes + l]; };
    for (int l = 0; l < batch_n_[bi]; ++l) {
      const Index e = e0 + l;
      if (all) {
        at(R.t, l) = S.t[e];
        at(R.t0, l) = S.t0[e];
        at(R.mass, l) = S.mass[e];
        at(R.area0, l) = S.area0[e];
      }
      at(R.ie, l) = S.internal_energy[e];
      at(R.he, l) = S.hourglass_energy[e];
      for (int q = 0; q < 6; ++q) at(R.strain + q, l) = S.strain[e][q];
      for (int q = 0; q < 5; ++q) at(R.qhg + q, l) = S.q_hg[e][q];
      for (int q = 0; q < 4; ++q) at(R.qdrill + q, l) = S.q_drill[e][q];
      for (int q = 0; q < 8; ++q) at(R.res + q, l) = S.resultant[e][q];
      const Index o = S.point_offset[e];
      for (int k = 0; k < p.np; ++k) {
        for (int q = 0; q < 5; ++q) at(R.sig + 5 * k + q, l) = S.sigma[o + k][q];
        if (all && R.pc >= 0) {
          at(R.pc + k, l) = S.pc[o + k];
          at(R.ps + k, l) = S.ps[o + k];
        }
      }
      if (p.composite) {
        const Real* he = S.history.data() + S.history_offset[e];
        for (int k = 0; k < p.np; ++k) {
          const Real* h = he + g.points[k].hist;
          for (int i = km::kCompEpsAA; i < km::kCompEpsAA + km::kCompBatchStrains; ++i)
            at(R.eps + km::kCompBatchStrains * k + i - km::kCompEpsAA, l) = h[i];
          unsigned b = S.point_failed[o + k] ? 1u << (km::kCompFailed + 1) : 0u;
          for (int i = 0; i <= km::kCompFailed; ++i)
            if (h[i] != 0) b |= 1u << i;
          at(R.flags + k, l) = static_cast<Real>(b);  // pack_lane_flags' layout
        }
      }
    }
  }

  /// Lanes [0, n) of batch bi's block to the state of elements [0, n) of S, laid out for its group.
  void block_to_state(std::size_t bi, ShellElementState& S) const {
    const std::size_t gi = batch_group_[bi];
    const ShellGroup& g = groups_[gi];
    const ShellBatchParams& p = batch_[gi];
    const LaneRows& R = lane_rows_[gi];
    const Real* m = lane_state_.data() + lane_off_[bi];
    auto at = [&](int row, int l) { return m[static_cast<std::size_t>(row) * kShellLanes + l]; };
    const int n = batch_n_[bi];
    const std::size_t un = static_cast<std::size_t>(n), np = static_cast<std::size_t>(p.np);
    const std::size_t nh = static_cast<std::size_t>(g.history);
    if (S.t.size() != un || S.sigma.size() != un * np || S.history.size() != un * nh) {
      for (auto* v : {&S.t, &S.t0, &S.area0, &S.mass, &S.internal_energy, &S.hourglass_energy}) v->resize(un);
      for (auto* v : {&S.pc, &S.ps}) v->assign(un * np, 0.0);
      S.sigma.resize(un * np);
      S.point_failed.assign(un * np, 0);
      S.history.assign(un * nh, 0.0);
      S.strain.resize(un);
      S.resultant.resize(un);
      S.q_hg.resize(un);
      S.q_drill.resize(un);
      S.point_offset.resize(un + 1);
      S.history_offset.resize(un + 1);
      for (std::size_t l = 0; l <= un; ++l) {
        S.point_offset[l] = static_cast<Index>(l * np);
        S.history_offset[l] = static_cast<Index>(l * nh);
      }
    }
    for (int l = 0; l < n; ++l) {
      S.t[l] = at(R.t, l);
      S.t0[l] = at(R.t0, l);
      S.mass[l] = at(R.mass, l);
      S.area0[l] = at(R.area0, l);
      S.internal_energy[l] = at(R.ie, l);
      S.hourglass_energy[l] = at(R.he, l);
      for (int q = 0; q < 6; ++q) S.strain[l][q] = at(R.strain + q, l);
      for (int q = 0; q < 5; ++q) S.q_hg[l][q] = at(R.qhg + q, l);
      for (int q = 0; q < 4; ++q) S.q_drill[l][q] = at(R.qdrill + q, l);
      for (int q = 0; q < 8; ++q) S.resultant[l][q] = at(R.res + q, l);
      const Index o = S.point_offset[l];
      for (int k = 0; k < p.np; ++k) {
        for (int q = 0; q < 5; ++q) S.sigma[o + k][q] = at(R.sig + 5 * k + q, l);
        S.pc[o + k] = R.pc >= 0 ? at(R.pc + k, l) : p.angle ? p.pc0[k] : 1.0;
        S.ps[o + k] = R.ps >= 0 ? at(R.ps + k, l) : p.angle ? p.ps0[k] : 0.0;
        S.point_failed[o + k] = 0;
      }
      if (p.composite) {
        Real* he = S.history.data() + S.history_offset[l];
        for (int k = 0; k < p.np; ++k) {
          Real* h = he + g.points[k].hist;
          for (int i = km::kCompEpsAA; i < km::kCompEpsAA + km::kCompBatchStrains; ++i)
            h[i] = at(R.eps + km::kCompBatchStrains * k + i - km::kCompEpsAA, l);
          const unsigned b = static_cast<unsigned>(at(R.flags + k, l));
          for (int i = 0; i <= km::kCompFailed; ++i) h[i] = (b >> i) & 1u ? 1.0 : 0.0;
          S.point_failed[o + k] = (b >> (km::kCompFailed + 1)) & 1u ? 1 : 0;
        }
      }
    }
  }

  /// Batch bi's lane block to L (every row, or only the kernel's inputs) and back.
  void block_to_lanes(std::size_t bi, ShellLanes& L, bool inputs_only = false) const {
    const ShellBatchParams& p = batch_[batch_group_[bi]];
    const Real* m = lane_state_.data() + lane_off_[bi];
    for_each_lane_span(p, L, [&](Real* row, int rows, bool input) {
      if (input || !inputs_only) std::memcpy(row, m, sizeof(Real) * kShellLanes * static_cast<std::size_t>(rows));
      m += static_cast<std::size_t>(rows) * kShellLanes;
    });
    if (p.composite) unpack_lane_flags(p, m, L);
    fill_lane_angles(p, L);
  }
  void lanes_to_block(std::size_t bi, const ShellLanes& L) {
    const ShellBatchParams& p = batch_[batch_group_[bi]];
    Real* m = lane_state_.data() + lane_off_[bi];
    for_each_lane_span(p, L, [&](const Real* row, int rows, bool) {
      std::memcpy(m, row, sizeof(Real) * kShellLanes * static_cast<std::size_t>(rows));
      m += static_cast<std::size_t>(rows) * kShellLanes;
    });
    if (p.composite) pack_lane_flags(p, L, m);
  }

  /// The state of batch bi's elements as a ShellElementState T of its elements (0 .. n - 1):
  /// what the scalar path and the readers use; store_batch puts it back.
  void load_batch(std::size_t bi, ShellElementState& T) const { block_to_state(bi, T); }
  void store_batch(std::size_t bi, const ShellElementState& T) { state_to_block(bi, T, 0, false); }

  /// Where element e's state is, for the readers: sc_, or its batch loaded into the scratch c.
  struct StateCache {
    ShellElementState t;
    std::size_t bi = static_cast<std::size_t>(-1);
  };
  std::pair<const ShellElementState*, Index> state_at(Index e, StateCache& c) const {
    const std::size_t gi = static_cast<std::size_t>(es_.group[e]);
    const ShellGroup& g = groups_[gi];
    if (batch_[gi].np == 0) return {&sc_, sc_first_[gi] + e - g.first};
    const std::size_t bi = group_batch_[gi] + static_cast<std::size_t>((e - g.first) / kShellLanes);
    if (c.bi != bi) {
      load_batch(bi, c.t);
      c.bi = bi;
    }
    return {&c.t, (e - g.first) % kShellLanes};
  }

  /// Elements [e0, e1) of group gi (batch bi) through the batch kernel. False, with nothing
  /// changed, where the batch has a triangle or a deleted element or a lane is degenerate,
  /// inverted or folded: the scalar path then takes these elements (and reports them). True: the
  /// batch's new state is in its lane block, its forces emitted (emit_forces).
  bool run_batch(std::size_t gi, std::size_t bi, Index e0, Index e1, Real tss, std::size_t& cursor,
                 BlockStats& st) {
    const ShellGroup& g = groups_[gi];
    const ShellBatchParams& p = batch_[gi];  // p.dt = dtp (run())
    const int n = static_cast<int>(e1 - e0);
    for (Index e = e0; e < e1; ++e)
      if (es_.triangle[e] || es_.eroded[e] || warp_acted_[e]) return false;
    alignas(64) ShellLanes L;
    block_to_lanes(bi, L, true);
    const auto& nx = s_.nodes.x;
    const auto& nv = s_.nodes.v;
    const auto& nw = s_.nodes.w;
    for (int l = 0; l < n; ++l) {
      const auto& c = es_.nodes[e0 + l];
      for (int a = 0; a < 4; ++a) {
        const Vec3& x = nx[c[a]];
        const Vec3& v = nv[c[a]];
        const Vec3& w = nw[c[a]];
        for (int i = 0; i < 3; ++i) {
          L.x[i][a][l] = x[i];
          L.v[i][a][l] = v[i];
          L.w[i][a][l] = w[i];
        }
      }
      if (p.composite)
        L.crash[l] = any_dead_ && (node_dead_[c[0]] || node_dead_[c[1]] || node_dead_[c[2]] || node_dead_[c[3]]) ? 1.0 : 0.0;
    }
    shell_elastic_batch(p, n, L);
    bool ok = true;
    for (int l = 0; l < n; ++l) ok = ok && L.ok[l] == 1.0;
    if (ok && g.tfail > 0)  // TFAIL deletes an element: the scalar path takes the batch (finish_element)
      for (int l = 0; l < n; ++l) {
        const Real dt0 = es_.dt0[e0 + l] == 0 ? L.dtc[l] : es_.dt0[e0 + l];
        if (g.tfail <= 0.1 ? tss * L.dtc[l] < g.tfail : L.dtc[l] < g.tfail * dt0) ok = false;
      }
    if (!ok) return false;  // the lane block still holds the state before this cycle
    lanes_to_block(bi, L);
    for (int l = 0; l < n; ++l) {
      const Index e = e0 + l;
      if (g.tfail > 0 && es_.dt0[e] == 0) es_.dt0[e] = L.dtc[l];
      emit_forces(e, &L.f[0][l], kShellLanes, cursor);
      if (L.finite[l] != 1.0 && st.non_finite < 0) st.non_finite = e;
      if (L.dte[l] < st.dt) {
        st.dt = L.dte[l];
        st.dt_elem = e;
      }
    }
    return true;
  }

  /// *MAT_054 PFL < 100: once PFL percent of element e's layers (points o .. through the
  /// thickness; ELFORM 16: a layer failed at one in-plane point, or at all of them for PFL < 0)
  /// have failed, its nodes start the crashfront (end of the cycle), as a deleted element's do.
  void crashfront_start(const ShellElementState& S, const ShellGroup& g, Index o, Index e, BlockStats& st) {
    if (front_[e]) return;
    const Index np = static_cast<Index>(g.points.size());
    Index layers = 0;
    for (Index k = 0; k < np; ++k) {
      int at = 0;
      for (int q = 0; q < g.gauss; ++q) at += S.point_failed[o + q * np + k] ? 1 : 0;
      layers += (g.pfl_all_inplane ? at == g.gauss : at > 0) ? 1 : 0;
    }
    if (100.0 * static_cast<Real>(layers) >= g.pfl * static_cast<Real>(np)) {
      front_[e] = 1;
      ++st.newly_front;
    }
  }

  /// Deletes element e: no force or step from now on; its internal and hourglass energy are
  /// booked as eroded internal energy (glstat), its nodes keep their mass.
  void erode(const ShellElementState& S, Index le, Index e, std::array<Real, 24>& fe, BlockStats& st) {
    es_.eroded[e] = 1;
    st.eroded_internal += S.internal_energy[le] + S.hourglass_energy[le];
    ++st.newly_eroded;
    fe.fill(0);
  }

  const model::Model& m_;
  state::State& s_;
  std::vector<ShellGroup> groups_;
  /// Connectivity, IDs, groups, deletion flags and dt0 of every element; the state is in sc_
  /// (groups the batch kernel does not take) or in the lane blocks (set_up_lane_state)
  ShellElementState es_;
  ShellElementState sc_;          ///< state of the scalar groups' elements, group gi's from sc_first_[gi]
  std::vector<Index> sc_first_;
  std::vector<ShellElementState> scratch_;  ///< per thread: a batch's state on the scalar path (load_batch)
  std::vector<std::string> errors_, warnings_;
  std::vector<BlockRef> blocks_;
  std::vector<BlockStats> stats_;
  std::vector<ShellBatchParams> batch_;  ///< per group (np = 0: scalar path)
  /// Batches of kShellLanes elements from each block's start (the kernel's batches): first
  /// element, count, group; per block and per group its first batch. The state of a batched
  /// group's batch is kept lane-major in its block of lane_state_ (lane_off_,
  /// for_each_lane_span's layout); the scalar path and the readers see it through load_batch.
  std::vector<std::size_t> block_batch_, group_batch_;
  std::vector<Index> batch_e0_;
  std::vector<int> batch_n_;
  std::vector<std::size_t> batch_group_, lane_off_;
  std::vector<Real> lane_state_;
  std::vector<LaneRows> lane_rows_;  ///< per group: where each field's rows are in its batches' blocks
  /// Per element: its warping correction acted in its last scalar-path cycle (ELFORM 10, BWC = 1);
  /// its batch then goes straight to the scalar path, which tests again each cycle.
  /// Only chooses the path (both give the same bits): not part of the restart state.
  std::vector<std::uint8_t> warp_acted_;
  /// Chunk c = blocks [chunk_begin_[c], chunk_begin_[c + 1]), run by one thread in element
  /// order; built for chunk_threads_ threads (build_chunks). Per element the corners whose node
  /// several chunks use (bit a); those corners' forces and moments go to shared_buf_ (6 Reals
  /// each, element then corner order; chunk c's from slot chunk_shared_first_[c]), summed per
  /// node by the CSR shared_offsets_ / shared_slots_ over shared_nodes_; the others are summed
  /// in place per node in node_sum_ (owned_nodes_).
  std::vector<std::size_t> chunk_begin_, chunk_shared_first_;
  int chunk_threads_ = 0;
  std::vector<std::uint8_t> corner_shared_;
  std::vector<Index> owned_nodes_, shared_nodes_, shared_offsets_;
  std::vector<std::size_t> shared_slots_;
  std::vector<Real> shared_buf_;
  std::vector<std::array<Real, 6>> node_sum_;
  state::DtBound bound_;
  Index bad_ = -1, non_finite_ = -1;
  bool have_stats_ = false;
  std::vector<Index> history_elems_;  ///< *DATABASE_HISTORY_SHELL elements (stage indices)
  /// State::shell_plastic_strain: per requested node its elements and weights (A0 / corners),
  /// CSR by ep_offset_ (empty: nothing requested)
  std::vector<Index> ep_offset_, ep_elem_;
  std::vector<Real> ep_weight_;
  std::vector<std::uint8_t> node_dead_;  ///< node of a deleted element (crashfront)
  std::vector<std::uint8_t> front_;      ///< element whose failed layers reached PFL (crashfront)
  bool any_dead_ = false;
  Real eroded_internal_ = 0;
  Index eroded_count_ = 0;
  Real first_erosion_ = -1;
};

class ShellFactory final : public state::StageFactory {
 public:
  std::string_view name() const override { return "shells"; }
  bool needed_by(const model::Model& m) const override {
    for (std::size_t e = 0; e < m.shells.size(); ++e)
      if (m.shells.part[e] >= 0 && is_deformable_shell_part(m, m.shells.part[e])) return true;
    return false;
  }
  void claim(const model::Model& m, state::Claims& c) const override {
    // Every deformable shell part: what the stage cannot simulate stops the set-up with an
    // error (shell_groups.cpp), never silently.
    for (std::size_t e = 0; e < m.shells.size(); ++e) {
      const Index p = m.shells.part[e];
      if (p >= 0 && is_deformable_shell_part(m, p)) c.part[p] = 1;
    }
  }
  std::vector<std::unique_ptr<state::Stage>> create(const model::Model& m, state::State& s) const override {
    std::vector<std::unique_ptr<state::Stage>> out;
    out.push_back(std::make_unique<ShellStage>(m, s));
    return out;
  }
};

}  // namespace

std::unique_ptr<state::StageFactory> make_shell_factory() { return std::make_unique<ShellFactory>(); }

}  // namespace pontoon::fem
