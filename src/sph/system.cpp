// SPDX-License-Identifier: MIT
/// @file
/// @brief SPH solver core: setup, cell-sorted neighbour lists with a Verlet skin, symmetry-plane
/// ghosts, the interaction pass and the central-difference particle update.
#include "sph/system.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>
#include <omp.h>
#include <stdexcept>
#include <variant>

#include <Eigen/Dense>

#include "kernels/sph/kernels.hpp"
#include "model/model.hpp"

namespace pontoon::sph {

namespace {

constexpr int kBits = 21;
constexpr std::uint64_t kMask = (std::uint64_t(1) << kBits) - 1;
constexpr std::uint64_t kNoKey = ~std::uint64_t(0);

inline std::uint64_t pack(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return (std::uint64_t(iz) << (2 * kBits)) | (std::uint64_t(iy) << kBits) | std::uint64_t(ix);
}
inline std::int64_t clamp_cell(Real v) {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= Real(kMask)) return std::int64_t(kMask);
  return std::int64_t(v);
}

/// Sorted cell keys of a sorted key sequence: keys[c], begin[c] .. begin[c+1].
struct CellIndex {
  std::vector<std::uint64_t> keys;
  std::vector<std::int32_t> begin;
  void build(const std::uint64_t* k, std::size_t m) {
    keys.clear(); begin.clear();
    for (std::size_t a = 0; a < m; ++a)
      if (a == 0 || k[a] != k[a - 1]) { keys.push_back(k[a]); begin.push_back(static_cast<std::int32_t>(a)); }
    begin.push_back(static_cast<std::int32_t>(m));
  }
  /// Entries of cells with keys in [lo, hi].
  std::pair<std::int32_t, std::int32_t> range(std::uint64_t lo, std::uint64_t hi) const {
    const auto a = std::lower_bound(keys.begin(), keys.end(), lo) - keys.begin();
    const auto b = std::upper_bound(keys.begin() + a, keys.end(), hi) - keys.begin();
    return {begin[static_cast<std::size_t>(a)], begin[static_cast<std::size_t>(b)]};
  }
  std::size_t bytes() const { return keys.capacity() * 8 + begin.capacity() * 4; }
};

struct SortItem {
  std::uint64_t key;
  std::int64_t idx;
};
/// Read-only view of the sorted items as a permutation.
struct ItemPerm {
  const std::vector<SortItem>* items;
  std::size_t size() const { return items->size(); }
  std::int64_t operator[](std::size_t k) const { return (*items)[k].idx; }
  std::int64_t operator[](std::int64_t k) const { return (*items)[static_cast<std::size_t>(k)].idx; }
};

}  // namespace

struct System::Impl {
  Vec3 origin = Vec3::Zero();
  Real cell = 1;
  std::vector<std::uint64_t> key;   ///< sorted keys of active reals, then of ghosts
  CellIndex real_cells, ghost_cells;
  std::vector<std::int32_t> gsrc, gmap;  ///< ghost source (storage index) and mirror map
  std::vector<Mat3> map_r;
  std::vector<Vec3> map_t;
  /// Neighbour lists of the active particles, concatenated in storage order: particle i's list is
  /// nb[nb_begin[i] .. nb_begin[i+1]) (storage indices; ghosts >= n). Exact size, 4 bytes/entry.
  std::vector<std::uint32_t> nb;
  std::vector<std::uint32_t> nb_begin;
  std::vector<std::vector<std::uint32_t>> buf;  ///< per-thread build buffers (threads > 0; freed)
  std::vector<std::uint64_t> scratch;

  std::uint64_t key_of(const Vec3& x, int dim) const {
    const Real inv = 1 / cell;
    const auto ix = clamp_cell((x[0] - origin[0]) * inv);
    const auto iy = clamp_cell((x[1] - origin[1]) * inv);
    const auto iz = dim == 3 ? clamp_cell((x[2] - origin[2]) * inv) : 0;
    return pack(ix, iy, iz);
  }
};

System::System(const model::Model& m, std::shared_ptr<state::ParticleSet> ps, Options opt)
    : m_(m), ps_(std::move(ps)), opt_(opt), impl_(std::make_unique<Impl>()) {
  const auto& sc = m.sph_control;
  dim_ = (sc.idim == 2 || sc.idim == -2) ? 2 : 3;
  cont_apart_ = sc.cont == 1;
  pair_max_ = opt_.pair_h == PairH::Max;
  renorm_ = sc.form == 1;
  maxv_ = sc.maxv;
  box_ = sc.boxid;
  control_start_ = sc.start;
  control_death_ = sc.dt;
  alpha_ = m.bulk_viscosity.q2;
  beta_ = m.bulk_viscosity.q1;

  parts_.resize(m.parts.size());
  bool av_from_part = false;
  for (std::size_t pi = 0; pi < m.parts.size(); ++pi) {
    const auto& part = m.parts[pi];
    if (part.section < 0 || part.section >= static_cast<Index>(m.sections.size())) continue;
    const auto* sec = std::get_if<model::SphSection>(&m.sections[static_cast<std::size_t>(part.section)].data);
    if (!sec) continue;
    PartParams& pp = parts_[pi];
    pp.is_sph = true;
    pp.hmin = sec->hmin;
    pp.hmax = sec->hmax;
    pp.start = sec->start;
    pp.death = sec->death;
    pp.kernel = sec->sphkern;
    pp.null.pc = -kInfinity;
    if (part.material >= 0 && part.material < static_cast<Index>(m.materials.size())) {
      const auto& mat = m.materials[static_cast<std::size_t>(part.material)];
      pp.rho0 = mat.density;
      if (const auto* np = std::get_if<kernels::material::NullParams>(&mat.params)) {
        pp.pc = np->pc;
        pp.mu = np->mu;
        pp.null = *np;
        if (pp.rho0 <= 0) pp.rho0 = np->ro;
      }
    }
    pp.eos.rho0 = pp.rho0 > 0 ? pp.rho0 : 1;
    if (part.eos >= 0 && part.eos < static_cast<Index>(m.eos.size())) {
      const auto& eos = m.eos[static_cast<std::size_t>(part.eos)];
      if (const auto* lp = std::get_if<kernels::eos::LinearPolynomialParams>(&eos.params)) {
        pp.eos.kind = EosModel::Kind::LinearPolynomial; pp.eos.lp = *lp;
      } else if (const auto* gr = std::get_if<kernels::eos::GruneisenParams>(&eos.params)) {
        pp.eos.kind = EosModel::Kind::Gruneisen; pp.eos.gr = *gr;
      }
    }
    if (part.hourglass >= 0 && part.hourglass < static_cast<Index>(m.hourglass.size()) && !av_from_part) {
      alpha_ = m.hourglass[static_cast<std::size_t>(part.hourglass)].q2;
      beta_ = m.hourglass[static_cast<std::size_t>(part.hourglass)].q1;
      av_from_part = true;
    }
  }
  kernel_ = 0;
  for (const auto& pp : parts_) if (pp.is_sph) { kernel_ = pp.kernel; break; }
  if (kernel_ != 0 && kernel_ != 1 && kernel_ != 4) kernel_ = 0;
  kappa_ = kernels::sph::support_factor(static_cast<kernels::sph::KernelKind>(kernel_));

  for (const auto& sp : m.sph_symmetry_planes) {
    SymmetryPlane pl;
    pl.point = sp.tail;
    Vec3 nrm = sp.head - sp.tail;
    if (dim_ == 2) nrm[2] = 0;
    if (nrm.norm() == 0) continue;
    pl.normal = nrm.normalized();
    planes_.push_back(pl);
  }

  // Particle store.
  auto& P = *ps_;
  const std::size_t n = m.sph.size();
  P.dim = dim_;
  P.n = n;
  P.resize_storage(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto node = m.sph.node[k];
    P.x[k] = (node >= 0 && node < static_cast<Index>(m.nodes.x.size())) ? m.nodes.x[static_cast<std::size_t>(node)] : Vec3::Zero();
    if (dim_ == 2) P.x[k][2] = 0;
    P.part[k] = static_cast<std::int32_t>(m.sph.part[k]);
    P.orig[k] = static_cast<Index>(k);
    P.id[k] = m.sph.id[k];
    P.active[k] = state::kParticleActive;
  }
  P.n_active = n;
}

System::~System() = default;

// ---------------------------------------------------------------------------------------------
// Setup
// ---------------------------------------------------------------------------------------------

void System::compute_initial_h() {
  auto& P = *ps_;
  const std::size_t n = P.n;
  const int D = dim_;
  // Nearest-neighbour distance per particle, among particles of the same part.
  std::vector<Real> nn(n, kInfinity);
  for (std::size_t pi = 0; pi < parts_.size(); ++pi) {
    if (!parts_[pi].is_sph) continue;
    std::vector<std::int64_t> idx;
    for (std::size_t k = 0; k < n; ++k) if (P.part[k] == static_cast<std::int32_t>(pi)) idx.push_back(static_cast<std::int64_t>(k));
    if (idx.size() < 2) { if (!idx.empty()) nn[static_cast<std::size_t>(idx[0])] = 0; continue; }
    Vec3 lo = Vec3::Constant(kInfinity), hi = Vec3::Constant(-kInfinity);
    for (auto k : idx) { lo = lo.cwiseMin(P.x[static_cast<std::size_t>(k)]); hi = hi.cwiseMax(P.x[static_cast<std::size_t>(k)]); }
    Real vol = 1;
    for (int d = 0; d < D; ++d) vol *= std::max(hi[d] - lo[d], Real(1e-300));
    Real cell = std::pow(vol / Real(idx.size()), 1.0 / D) * 1.5;
    if (!(cell > 0) || !std::isfinite(cell)) cell = std::max((hi - lo).norm(), Real(1));
    Impl grid;
    grid.origin = lo - Vec3::Constant(cell);
    grid.cell = cell;
    std::vector<std::pair<std::uint64_t, std::int64_t>> items(idx.size());
    for (std::size_t a = 0; a < idx.size(); ++a) items[a] = {grid.key_of(P.x[static_cast<std::size_t>(idx[a])], D), idx[a]};
    std::sort(items.begin(), items.end());
    std::vector<std::uint64_t> keys(items.size());
    for (std::size_t a = 0; a < items.size(); ++a) keys[a] = items[a].first;
    CellIndex ci;
    ci.build(keys.data(), keys.size());
    const std::int64_t nz = D == 3 ? 1 : 0;
#pragma omp parallel for schedule(static)
    for (std::int64_t a = 0; a < static_cast<std::int64_t>(items.size()); ++a) {
      const auto k = static_cast<std::size_t>(items[static_cast<std::size_t>(a)].second);
      const std::uint64_t key = items[static_cast<std::size_t>(a)].first;
      const std::int64_t ix = std::int64_t(key & kMask), iy = std::int64_t((key >> kBits) & kMask), iz = std::int64_t(key >> (2 * kBits));
      Real best = kInfinity;
      for (std::int64_t dz = -nz; dz <= nz; ++dz)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          if (iy + dy < 0 || iz + dz < 0) continue;
          auto [b, e] = ci.range(pack(std::max<std::int64_t>(ix - 1, 0), iy + dy, iz + dz), pack(ix + 1, iy + dy, iz + dz));
          for (auto c = b; c < e; ++c) {
            const auto j = static_cast<std::size_t>(items[static_cast<std::size_t>(c)].second);
            if (j == k) continue;
            best = std::min(best, (P.x[j] - P.x[k]).squaredNorm());
          }
        }
      best = std::sqrt(best);
      if (!(best <= cell)) {  // nothing within one cell: exact search over the part
        best = kInfinity;
        for (auto j : idx) if (static_cast<std::size_t>(j) != k) best = std::min(best, (P.x[static_cast<std::size_t>(j)] - P.x[k]).norm());
      }
      nn[k] = best;
    }
    Real spacing = 0;
    for (auto k : idx) spacing = std::max(spacing, nn[static_cast<std::size_t>(k)]);
    parts_[pi].spacing = spacing;
  }
  for (std::size_t pi = 0; pi < parts_.size(); ++pi) {
    auto& pp = parts_[pi];
    if (!pp.is_sph) continue;
    const auto* sec = std::get_if<model::SphSection>(&m_.sections[static_cast<std::size_t>(m_.parts[pi].section)].data);
    pp.h0 = (sec->sphini > 0) ? sec->sphini : sec->cslh * pp.spacing;
    if (pp.spacing <= 0) pp.spacing = pp.h0 / std::max(sec->cslh, Real(1));
    pp.hmin = sec->hmin * pp.h0;
    pp.hmax = sec->hmax * pp.h0;
  }
}

void System::hydrostatic_init(const Vec3& g) {
  auto& P = *ps_;
  const Real gn = g.norm();
  if (!(gn > 0)) return;
  const Vec3 up = -g / gn;
  // Free-surface level: per part when parts are kept apart, else common to all SPH parts.
  std::vector<Real> level(parts_.size(), -kInfinity);
  Real common = -kInfinity;
  for (std::size_t k = 0; k < P.n; ++k) {
    const auto pi = static_cast<std::size_t>(P.part[k]);
    const Real s = P.x[k].dot(up) + 0.5 * parts_[pi].spacing;
    level[pi] = std::max(level[pi], s);
    common = std::max(common, s);
  }
  // Pressure from the weight of the fluid above, integrating through stacked parts of different
  // density along the vertical: p = sum rho0_part * g * thickness (one column assumed).
  for (std::size_t k = 0; k < P.n; ++k) {
    const auto pi = static_cast<std::size_t>(P.part[k]);
    const auto& pp = parts_[pi];
    const Real top = cont_apart_ ? level[pi] : common;
    const Real depth = std::max(top - P.x[k].dot(up), Real(0));
    const Real p = pp.rho0 * gn * depth;
    if (pp.eos.kind != EosModel::Kind::None) P.rho[k] = pp.eos.density_for_pressure(std::max(p, pp.pc), P.e[k]);
  }
}

void System::initialize(const Vec3& g, const std::vector<Vec3>& node_v, Real time) {
  auto& P = *ps_;
  compute_initial_h();
  for (std::size_t k = 0; k < P.n; ++k) {
    const auto& pp = parts_[static_cast<std::size_t>(P.part[k])];
    const Real msrc = m_.sph.mass[k];
    Real dv = 1;
    for (int d = 0; d < dim_; ++d) dv *= pp.spacing;
    P.mass[k] = msrc > 0 ? msrc : msrc < 0 ? -msrc * pp.rho0 : pp.rho0 * dv;
    P.h[k] = pp.h0;
    P.e[k] = pp.eos.initial_e();
    const Real v0 = pp.eos.kind == EosModel::Kind::LinearPolynomial ? pp.eos.lp.v0 : pp.eos.kind == EosModel::Kind::Gruneisen ? pp.eos.gr.v0 : 1;
    P.rho[k] = pp.rho0 / (v0 > 0 ? v0 : 1);
    const auto node = m_.sph.node[k];
    if (node >= 0 && static_cast<std::size_t>(node) < node_v.size()) P.v[k] = node_v[static_cast<std::size_t>(node)];
    if (dim_ == 2) P.v[k][2] = 0;
  }
  g_ = g;
  if (dim_ == 2) g_[2] = 0;
  hydro_ghosts_ = m_.sph_control.ihydro != 0;
  if (m_.sph_control.ihydro != 0) hydrostatic_init(g);
  for (std::size_t k = 0; k < P.n; ++k) {
    const auto& pp = parts_[static_cast<std::size_t>(P.part[k])];
    P.p[k] = kernels::material::null_pressure(pp.null, pp.eos.pressure(P.rho[k], P.e[k]));
    P.c[k] = std::sqrt(pp.eos.sound_speed2(P.rho[k], P.e[k]));
    const Real start = std::max(pp.start, control_start_);
    if (start > time) { P.active[k] = state::kParticleDormant; next_start_ = std::min(next_start_, start); }
  }
  need_rebuild_ = true;
  pre_step(time);
}

// ---------------------------------------------------------------------------------------------
// Neighbour search
// ---------------------------------------------------------------------------------------------

void System::make_ghosts(Real reach) {
  auto& P = *ps_;
  auto& I = *impl_;
  I.gsrc.clear(); I.gmap.clear(); I.map_r.clear(); I.map_t.clear();
  // map 0 is unused (identity); ghost chains append maps.
  I.map_r.push_back(Mat3::Identity()); I.map_t.push_back(Vec3::Zero());
  std::vector<std::int32_t> src, map;
  std::vector<Vec3> pos;
  const std::size_t na = P.n_active;
  for (std::size_t pl = 0; pl < planes_.size(); ++pl) {
    const Vec3 nrm = planes_[pl].normal, pt = planes_[pl].point;
    const Mat3 refl = Mat3::Identity() - 2 * nrm * nrm.transpose();
    const Vec3 tr = 2 * nrm.dot(pt) * nrm;
    const std::size_t before = src.size();
    std::vector<std::int32_t> new_map_of(I.map_r.size(), -1);
    auto map_for = [&](std::int32_t parent) {
      if (new_map_of[static_cast<std::size_t>(parent)] < 0) {
        I.map_r.push_back(refl * I.map_r[static_cast<std::size_t>(parent)]);
        I.map_t.push_back(refl * I.map_t[static_cast<std::size_t>(parent)] + tr);
        new_map_of[static_cast<std::size_t>(parent)] = static_cast<std::int32_t>(I.map_r.size() - 1);
      }
      return new_map_of[static_cast<std::size_t>(parent)];
    };
    for (std::size_t k = 0; k < na; ++k) {
      const Real d = (P.x[k] - pt).dot(nrm);
      if (d >= 0 && d < reach) { src.push_back(static_cast<std::int32_t>(k)); map.push_back(map_for(0)); }
    }
    for (std::size_t gk = 0; gk < before; ++gk) {
      const auto s = static_cast<std::size_t>(src[gk]);
      const Vec3 xg = I.map_r[static_cast<std::size_t>(map[gk])] * P.x[s] + I.map_t[static_cast<std::size_t>(map[gk])];
      const Real d = (xg - pt).dot(nrm);
      if (d >= 0 && d < reach) { src.push_back(src[gk]); map.push_back(map_for(map[gk])); }
    }
  }
  const std::size_t ng = src.size();
  // Sort ghosts by (cell key, source orig, map) for locality; the order is canonical.
  std::vector<SortItem> items(ng);
  for (std::size_t gk = 0; gk < ng; ++gk) {
    const auto s = static_cast<std::size_t>(src[gk]);
    Vec3 xg = I.map_r[static_cast<std::size_t>(map[gk])] * P.x[s] + I.map_t[static_cast<std::size_t>(map[gk])];
    if (dim_ == 2) xg[2] = 0;
    items[gk] = {I.key_of(xg, dim_), static_cast<std::int64_t>(gk)};
  }
  // Ghost order within a cell: by (source NID, map), canonical for any storage order.
  const auto* orig = P.id.data();
  std::sort(items.begin(), items.end(), [&](const SortItem& a, const SortItem& b) {
    if (a.key != b.key) return a.key < b.key;
    const auto sa = orig[src[static_cast<std::size_t>(a.idx)]], sb = orig[src[static_cast<std::size_t>(b.idx)]];
    if (sa != sb) return sa < sb;
    return map[static_cast<std::size_t>(a.idx)] < map[static_cast<std::size_t>(b.idx)];
  });
  I.gsrc.resize(ng); I.gmap.resize(ng);
  I.key.resize(na + ng);
  for (std::size_t gk = 0; gk < ng; ++gk) {
    const auto from = static_cast<std::size_t>(items[gk].idx);
    I.gsrc[gk] = src[from];
    I.gmap[gk] = map[from];
    I.key[na + gk] = items[gk].key;
  }
  P.resize_storage(P.n + ng, P.n);
  stats_.ghosts = ng;
  refresh_ghosts();
}

void System::refresh_ghosts() {
  auto& P = *ps_;
  auto& I = *impl_;
  const std::size_t n = P.n;
  const auto ng = static_cast<std::int64_t>(I.gsrc.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t gk = 0; gk < ng; ++gk) {
    const auto g = n + static_cast<std::size_t>(gk);
    const auto s = static_cast<std::size_t>(I.gsrc[static_cast<std::size_t>(gk)]);
    const auto mp = static_cast<std::size_t>(I.gmap[static_cast<std::size_t>(gk)]);
    P.x[g] = I.map_r[mp] * P.x[s] + I.map_t[mp];
    P.v[g] = I.map_r[mp] * P.v[s];
    if (dim_ == 2) { P.x[g][2] = 0; P.v[g][2] = 0; }
    P.mass[g] = P.mass[s]; P.rho[g] = P.rho[s]; P.c[g] = P.c[s];
    // IHYDRO: the ghost carries the hydrostatic pressure of its own position (a floor then holds
    // the weight at the hydrostatic density); otherwise the source's pressure (LS-DYNA).
    P.p[g] = hydro_ghosts_ ? P.p[s] + P.rho[s] * g_.dot(P.x[g] - P.x[s]) : P.p[s];
    P.e[g] = P.e[s]; P.h[g] = P.h[s]; P.part[g] = P.part[s]; P.active[g] = P.active[s];
    P.orig[g] = P.orig[s]; P.id[g] = P.id[s];
  }
}

template <int D>
void System::rebuild() {
  auto& P = *ps_;
  auto& I = *impl_;
  const std::size_t n = P.n;
  // 1. Grid from the active particles' bounding box and the largest h.
  Vec3 lo = Vec3::Constant(kInfinity);
  Real hmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (P.active[k] != state::kParticleActive) continue;
    lo = lo.cwiseMin(P.x[k]);
    hmax = std::max(hmax, P.h[k]);
  }
  if (!(hmax > 0)) hmax = 1;
  skin_ = opt_.skin_fraction * kappa_ * hmax;
  const Real reach = kappa_ * hmax + skin_;
  I.cell = reach / opt_.cell_divisions;
  I.origin = (lo.array().isFinite().all() ? lo : Vec3::Zero()) - Vec3::Constant(2 * reach);
  // 2. Sort the real particles by (cell key, original index); inactive ones go last.
  {
    std::vector<SortItem> items(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
      const auto kk = static_cast<std::size_t>(k);
      items[kk] = {P.active[kk] == state::kParticleActive ? I.key_of(P.x[kk], D) : kNoKey, k};
    }
    // Ties (same cell) by NID: the storage order is the same for any order of the deck.
    const auto* ids = P.id.data();
    std::sort(items.begin(), items.end(), [ids](const SortItem& a, const SortItem& b) {
      return a.key != b.key ? a.key < b.key : ids[a.idx] < ids[b.idx];
    });
    bool identity = true;
    for (std::size_t k = 0; k < n && identity; ++k) identity = items[k].idx == static_cast<std::int64_t>(k);
    std::size_t na = 0;
    while (na < n && items[na].key != kNoKey) ++na;
    P.n_active = na;
    P.resize_storage(n);  // drop old ghosts before permuting
    if (!identity) P.permute(ItemPerm{&items}, I.scratch);
    I.key.resize(na);
    for (std::size_t k = 0; k < na; ++k) I.key[k] = items[k].key;
  }
  std::vector<std::uint64_t>().swap(I.scratch);
  const std::size_t na = P.n_active;
  // 3. Ghosts of the symmetry planes.
  make_ghosts(reach);
  const std::size_t ng = I.gsrc.size();
  I.real_cells.build(I.key.data(), na);
  I.ghost_cells.build(I.key.data() + na, ng);
  // 4. Neighbour lists (gather form: each particle lists all its neighbours, fixed order).
  const int nt = omp_get_max_threads();
  // Thread 0 writes straight into nb (which keeps its capacity), the others into buffers that
  // are appended in thread order: the static schedule gives thread t a contiguous cell range.
  I.buf.resize(static_cast<std::size_t>(nt));
  I.nb_begin.assign(na + 1, 0);
  std::vector<std::pair<std::int64_t, std::int64_t>> thread_range(I.buf.size(), {0, 0});
  const Real* X = P.x.data()->data();
  const Real* H = P.h.data();
  const std::int32_t* PART = P.part.data();
  const Real kappa_h = kappa_;
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
  const Real skin = skin_;
  const bool apart = cont_apart_;
  const std::int64_t R = opt_.cell_divisions;
  const std::int64_t ncell = static_cast<std::int64_t>(I.real_cells.keys.size());
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    auto& out = t == 0 ? I.nb : I.buf[static_cast<std::size_t>(t)];
    out.clear();
    std::pair<std::int32_t, std::int32_t> ranges[64];
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < ncell; ++c) {
      const std::uint64_t key = I.real_cells.keys[static_cast<std::size_t>(c)];
      const std::int64_t ix = std::int64_t(key & kMask), iy = std::int64_t((key >> kBits) & kMask), iz = std::int64_t(key >> (2 * kBits));
      int nr = 0;
      const std::int64_t zr = D == 3 ? R : 0;
      for (std::int64_t dz = -zr; dz <= zr; ++dz) {
        if (iz + dz < 0 || iz + dz > std::int64_t(kMask)) continue;
        for (std::int64_t dy = -R; dy <= R; ++dy) {
          if (iy + dy < 0 || iy + dy > std::int64_t(kMask)) continue;
          const std::uint64_t klo = pack(std::max<std::int64_t>(ix - R, 0), iy + dy, iz + dz);
          const std::uint64_t khi = pack(std::min<std::int64_t>(ix + R, std::int64_t(kMask)), iy + dy, iz + dz);
          auto rr = I.real_cells.range(klo, khi);
          if (rr.first < rr.second) ranges[nr++] = rr;
          if (ng) {
            auto gr = I.ghost_cells.range(klo, khi);
            if (gr.first < gr.second) ranges[nr++] = {static_cast<std::int32_t>(n) + gr.first, static_cast<std::int32_t>(n) + gr.second};
          }
        }
      }
      const auto b = I.real_cells.begin[static_cast<std::size_t>(c)], e = I.real_cells.begin[static_cast<std::size_t>(c) + 1];
      for (auto i = b; i < e; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const Real xi = X[3 * ii], yi = X[3 * ii + 1], zi = X[3 * ii + 2];
        const Real hi = H[ii];
        const std::int32_t pi = PART[ii];
        const auto off = out.size();
        I.nb_begin[ii] = static_cast<std::uint32_t>(off);
        if (thread_range[static_cast<std::size_t>(t)].second == 0) thread_range[static_cast<std::size_t>(t)].first = i;
        thread_range[static_cast<std::size_t>(t)].second = i + 1;
        for (int r = 0; r < nr; ++r) {
          for (auto j = ranges[r].first; j < ranges[r].second; ++j) {
            const auto jj = static_cast<std::size_t>(j);
            const Real dx = xi - X[3 * jj], dy = yi - X[3 * jj + 1];
            Real d2 = dx * dx + dy * dy;
            if constexpr (D == 3) { const Real dz = zi - X[3 * jj + 2]; d2 += dz * dz; }
            const Real rc = kappa_h * (pw_mean * (hi + H[jj]) + pw_max * std::max(hi, H[jj])) + skin;
            if (d2 < rc * rc && j != i && (!apart || PART[jj] == pi)) out.push_back(static_cast<std::uint32_t>(j));
          }
        }
      }
    }
  }
  // Append the other threads' lists in thread order and make the offsets global; trim nb where it
  // grew beyond its use (first build) and free the build buffers.
  std::size_t total = I.nb.size();
  for (std::size_t t = 1; t < I.buf.size(); ++t) total += I.buf[t].size();
  if (total >= std::size_t(0xffffffffu)) throw std::runtime_error("SPH: more than 2^32 neighbour-list entries");
  if (I.nb.capacity() < total || I.nb.capacity() > total + total / 64 + 1024) {
    std::vector<std::uint32_t> tmp;
    tmp.reserve(total + total / 256);
    tmp.assign(I.nb.begin(), I.nb.end());
    I.nb.swap(tmp);
  }
  for (std::size_t t = 1; t < I.buf.size(); ++t) {
    const auto base = static_cast<std::uint32_t>(I.nb.size());
    for (auto k = thread_range[t].first; k < thread_range[t].second; ++k) I.nb_begin[static_cast<std::size_t>(k)] += base;
    I.nb.insert(I.nb.end(), I.buf[t].begin(), I.buf[t].end());
    std::vector<std::uint32_t>().swap(I.buf[t]);
  }
  I.nb_begin[na] = static_cast<std::uint32_t>(I.nb.size());
  // The cell index and keys are only needed while building.
  std::vector<std::uint64_t>().swap(I.key);
  I.real_cells = CellIndex{};
  I.ghost_cells = CellIndex{};
  stats_.neighbour_entries = total;
  stats_.rebuilds++;
  drift_ = 0;
  h_growth_ = 0;
  need_rebuild_ = false;
}

void System::pre_step(Real time) {
  auto& P = *ps_;
  if (time >= next_start_) {
    next_start_ = kInfinity;
    for (std::size_t k = 0; k < P.n; ++k) {
      if (P.active[k] != state::kParticleDormant) continue;
      const auto& pp = parts_[static_cast<std::size_t>(P.part[k])];
      const Real start = std::max(pp.start, control_start_);
      if (start <= time) P.active[k] = state::kParticleActive;
      else next_start_ = std::min(next_start_, start);
    }
    need_rebuild_ = true;
  }
  if (need_rebuild_ || 2 * drift_ + kappa_ * h_growth_ >= skin_) {
    if (dim_ == 2) rebuild<2>(); else rebuild<3>();
  } else {
    refresh_ghosts();
  }
  const auto n = static_cast<std::int64_t>(P.n);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) P.f[static_cast<std::size_t>(k)].setZero();
}

// ---------------------------------------------------------------------------------------------
// Interaction pass: eqs. 3.34 (density), 3.35 (momentum) + Monaghan viscosity, 3.36 (energy)
// ---------------------------------------------------------------------------------------------

template <int D, class K, bool Renorm>
void System::interact_k() {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  const Real* X = P.x.data()->data();
  const Real* V = P.v.data()->data();
  const Real* M = P.mass.data();
  const Real* RHO = P.rho.data();
  const Real* PR = P.p.data();
  const Real* C = P.c.data();
  const Real* H = P.h.data();
  Real* F = P.f.data()->data();
  Real* DE = P.de.data();
  const Real alpha = alpha_, beta = beta_, kappa = kappa_;
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < na; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const Real xi = X[3 * ii], yi = X[3 * ii + 1], zi = X[3 * ii + 2];
    const Real vxi = V[3 * ii], vyi = V[3 * ii + 1], vzi = V[3 * ii + 2];
    const Real hi = H[ii], rhoi = RHO[ii], pi = PR[ii], ci = C[ii];
    const Real inv_rhoi = 1 / rhoi;
    Real de = 0, ax = 0, ay = 0, az = 0;
    const std::uint32_t* nb = I.nb.data() + I.nb_begin[ii];
    const auto cnt = static_cast<std::int32_t>(I.nb_begin[ii + 1] - I.nb_begin[ii]);
    // FORM = 1: renormalised gradient L_i grad W with L_i = [sum_j V_j (x_j - x_i) (x) grad_i W]^-1,
    // exact for linear fields; L_i is applied to the particle's summed force. Where the support
    // is badly truncated (det < 0.5, free surface) the plain gradient is kept.
    Eigen::Matrix<Real, D, D> L = Eigen::Matrix<Real, D, D>::Identity();
    if constexpr (Renorm) {
      Real a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
#pragma omp simd reduction(+ : a00, a01, a02, a11, a12, a22)
      for (std::int32_t k = 0; k < cnt; ++k) {
        const auto j = static_cast<std::size_t>(nb[k]);
        const Real dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
        const Real dz = D == 3 ? zi - X[3 * j + 2] : 0;
        const Real r2 = dx * dx + dy * dy + dz * dz;
        const Real w = -M[j] / RHO[j] * K::f_fast(std::sqrt(r2), 1 / (pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j])));
        a00 += w * dx * dx; a01 += w * dx * dy; a11 += w * dy * dy;
        a02 += w * dx * dz; a12 += w * dy * dz; a22 += w * dz * dz;
      }
      Eigen::Matrix<Real, D, D> A;
      if constexpr (D == 2) A << a00, a01, a01, a11;
      else A << a00, a01, a02, a01, a11, a12, a02, a12, a22;
      if (A.determinant() > 0.5) L = A.inverse();
    }
    // Pairs of the list (support + skin) beyond the support are skipped.
    for (std::int32_t k = 0; k < cnt; ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      const Real dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
      const Real dz = D == 3 ? zi - X[3 * j + 2] : 0;
      const Real r2 = dx * dx + dy * dy + dz * dz;
      const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
      if (r2 >= kappa * kappa * hij * hij) continue;
      const Real rhoj = RHO[j];
      // One division for the four reciprocals 1/h, 1/rho_j, 1/(viscosity denominator), 1/r.
      const Real r = std::max(std::sqrt(r2), Real(1e-12) * hij);
      const Real ca = hij, cb = rhoj, cc = (r2 + 0.01 * hij * hij) * (rhoi + rhoj), cd = r;
      const Real ab = ca * cb, cdp = cc * cd;
      const Real inv = 1 / (ab * cdp);
      const Real ih = inv * cb * cdp, inv_rhoj = inv * ca * cdp, inv_cc = inv * ab * cd, ir = inv * ab * cc;
      const Real fk = K::f_q(r * ih, ih, hij * ir);
      const Real s = M[j] * fk;
      const Real coef_p = (pi + PR[j]) * inv_rhoi * inv_rhoj;  // eq. 3.35 with sigma = -p I
      const Real vr = (vxi - V[3 * j]) * dx + (vyi - V[3 * j + 1]) * dy + (D == 3 ? (vzi - V[3 * j + 2]) * dz : 0);
      // Monaghan viscosity (approaching pairs only), alpha = Q2 (linear), beta = Q1 (quadratic).
      const Real vr_neg = vr < 0 ? vr : 0;
      // mu_ij = h v.r / E, E = r^2 + 0.01 h^2; Pi = (-alpha cbar mu_ij + beta mu_ij^2) / rhobar with
      // inv_cc = 1 / (E (rho_i + rho_j)) and 1/E = inv_cc (rho_i + rho_j).
      const Real mu = hij * vr_neg;
      const Real visc = inv_cc * (-alpha * (ci + C[j]) * mu + 2 * beta * mu * mu * inv_cc * (rhoi + rhoj));
      de += 0.5 * s * visc * vr;
      const Real sa = s * (coef_p + visc);
      ax -= sa * dx; ay -= sa * dy; az -= sa * dz;
    }
    if constexpr (Renorm) {
      Eigen::Matrix<Real, D, 1> a;
      if constexpr (D == 2) a << ax, ay; else a << ax, ay, az;
      a = L * a;
      ax = a[0]; ay = a[1];
      if constexpr (D == 3) az = a[2];
    }
    const Real mi = M[ii];
    F[3 * ii] += mi * ax; F[3 * ii + 1] += mi * ay;
    if constexpr (D == 3) F[3 * ii + 2] += mi * az;
    DE[ii] = de;
  }
}

/// Density rate (eq. 3.34) and the pressure-work part of the energy rate (eq. 3.36) from the
/// updated velocities v^{n+1/2} at x^n (LS-DYNA's order: strain rates from the new velocities).
template <int D, class K>
void System::density_k() {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  const Real* X = P.x.data()->data();
  const Real* V = P.v.data()->data();
  const Real* M = P.mass.data();
  const Real* RHO = P.rho.data();
  const Real* PR = P.p.data();
  const Real* H = P.h.data();
  Real* DRHO = P.drho.data();
  Real* DE = P.de.data();
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
  const Real kappa = kappa_;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < na; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const Real xi = X[3 * ii], yi = X[3 * ii + 1], zi = X[3 * ii + 2];
    const Real vxi = V[3 * ii], vyi = V[3 * ii + 1], vzi = V[3 * ii + 2];
    const Real hi = H[ii];
    const Real pri = PR[ii] / (RHO[ii] * RHO[ii]);
    Real drho = 0, de = 0;
    const std::uint32_t* nb = I.nb.data() + I.nb_begin[ii];
    const auto cnt = static_cast<std::int32_t>(I.nb_begin[ii + 1] - I.nb_begin[ii]);
    for (std::int32_t k = 0; k < cnt; ++k) {
      const auto j = static_cast<std::size_t>(nb[k]);
      const Real dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
      const Real dz = D == 3 ? zi - X[3 * j + 2] : 0;
      const Real r2 = dx * dx + dy * dy + dz * dz;
      const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
      if (r2 >= kappa * kappa * hij * hij) continue;
      const Real r = std::max(std::sqrt(r2), Real(1e-12) * hij);
      const Real rj = RHO[j];
      const Real rj2 = rj * rj;
      const Real inv = 1 / (hij * r * rj2);  // one division for 1/h, 1/r, 1/rho_j^2
      const Real ih = inv * r * rj2, ir = inv * hij * rj2, irj2 = inv * hij * r;
      const Real s = M[j] * K::f_q(r * ih, ih, hij * ir);
      const Real vr = (vxi - V[3 * j]) * dx + (vyi - V[3 * j + 1]) * dy + (D == 3 ? (vzi - V[3 * j + 2]) * dz : 0);
      drho += s * vr;
      de += s * vr * (pri + PR[j] * irj2);
    }
    DRHO[ii] = drho;
    DE[ii] += 0.5 * de;
  }
}

template <int D>
void System::interact_d() {
  switch (kernel_) {
    case 1: renorm_ ? interact_k<D, kernels::sph::QuinticSpline<D>, true>() : interact_k<D, kernels::sph::QuinticSpline<D>, false>(); break;
    case 4: renorm_ ? interact_k<D, kernels::sph::WendlandC2<D>, true>() : interact_k<D, kernels::sph::WendlandC2<D>, false>(); break;
    default: renorm_ ? interact_k<D, kernels::sph::CubicBSpline<D>, true>() : interact_k<D, kernels::sph::CubicBSpline<D>, false>(); break;
  }
}

void System::interact() {
  if (dim_ == 2) interact_d<2>(); else interact_d<3>();
}

template <int D>
void System::density_d() {
  switch (kernel_) {
    case 1: density_k<D, kernels::sph::QuinticSpline<D>>(); break;
    case 4: density_k<D, kernels::sph::WendlandC2<D>>(); break;
    default: density_k<D, kernels::sph::CubicBSpline<D>>(); break;
  }
}

// ---------------------------------------------------------------------------------------------
// Update
// ---------------------------------------------------------------------------------------------

template <int D>
void System::update_d(Real dt_v, Real dt_x, const Vec3& g, Real time) {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  if (time > control_death_) return;  // *CONTROL_SPH DT: SPH stops
  const Real maxv = maxv_;
  // 1. v^{n+1/2} = v^{n-1/2} + (f/m + g) dt (MAXV < 0 clips the speed).
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < na; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    Vec3 v = P.v[ii];
    const Real im = 1 / P.mass[ii];
    for (int d = 0; d < D; ++d) v[d] += (P.f[ii][d] * im + g[d]) * dt_v;
    if (maxv < 0) {
      const Real sp2 = v.squaredNorm();
      if (sp2 > maxv * maxv) v *= -maxv / std::sqrt(sp2);
    }
    P.v[ii] = v;
  }
  // 2. Ghost velocities follow, then density and energy rates from v^{n+1/2} at x^n.
  const auto ng = static_cast<std::int64_t>(I.gsrc.size());
  const std::size_t n = P.n;
#pragma omp parallel for schedule(static)
  for (std::int64_t gk = 0; gk < ng; ++gk) {
    const auto gi = n + static_cast<std::size_t>(gk);
    P.v[gi] = I.map_r[static_cast<std::size_t>(I.gmap[static_cast<std::size_t>(gk)])] * P.v[static_cast<std::size_t>(I.gsrc[static_cast<std::size_t>(gk)])];
    if (D == 2) P.v[gi][2] = 0;
  }
  density_d<D>();
  // 3. x, rho, e, h, p, c; walls; deactivation.
  const model::Box* box = nullptr;
  if (box_ >= 0 && box_ < static_cast<Index>(m_.boxes.size())) box = &m_.boxes[static_cast<std::size_t>(box_)];
  Real vmax2 = 0, dhmax = 0;
  std::int64_t deact = 0, corrections = 0;
  const PartParams* parts = parts_.data();
  const SymmetryPlane* planes = planes_.data();
  const int npl = static_cast<int>(planes_.size());
#pragma omp parallel for schedule(static) reduction(max : vmax2, dhmax) reduction(+ : deact, corrections)
  for (std::int64_t i = 0; i < na; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const PartParams& pp = parts[P.part[ii]];
    Vec3 v = P.v[ii];
    Vec3 x = P.x[ii];
    for (int d = 0; d < D; ++d) x[d] += v[d] * dt_x;
    for (int k = 0; k < npl; ++k) {
      const Real dist = (x - planes[k].point).dot(planes[k].normal);
      if (dist < 0) {  // safety net, counted: the ghosts should have kept the particle inside
        x -= 2 * dist * planes[k].normal;
        const Real vn = v.dot(planes[k].normal);
        if (vn < 0) v -= 2 * vn * planes[k].normal;
        ++corrections;
      }
    }
    P.v[ii] = v;
    P.x[ii] = x;
    const Real sp2 = v.squaredNorm();
    const Real rho = P.rho[ii] + P.drho[ii] * dt_x;
    const Real e = P.e[ii] + P.de[ii] * dt_x;
    // Eq. 4.5 with LS-DYNA's 1/d: dh/dt = (1/d) h div v, div v = -(1/rho) drho/dt; eq. 4.6 bounds.
    const Real hdot = -P.h[ii] * P.drho[ii] / (D * P.rho[ii]);
    const Real h = std::clamp(P.h[ii] + hdot * dt_x, pp.hmin, pp.hmax);
    dhmax = std::max(dhmax, h - P.h[ii]);
    P.rho[ii] = rho;
    P.e[ii] = e;
    P.h[ii] = h;
    P.p[ii] = kernels::material::null_pressure(pp.null, pp.eos.pressure(rho, e));
    P.c[ii] = std::sqrt(pp.eos.sound_speed2(rho, e));
    bool kill = maxv > 0 && sp2 > maxv * maxv;
    if (time + dt_x > pp.death) kill = true;
    if (box)
      for (int d = 0; d < D; ++d) if (x[d] < box->min[d] || x[d] > box->max[d]) kill = true;
    if (kill) { P.active[ii] = state::kParticleInactive; ++deact; }
    vmax2 = std::max(vmax2, sp2);
  }
  drift_ += std::sqrt(vmax2) * dt_x;
  h_growth_ += dhmax;
  stats_.wall_corrections += corrections;
  if (deact) { stats_.deactivated += deact; need_rebuild_ = true; }
}

void System::update(Real dt_v, Real dt_x, const Vec3& g, Real time) {
  g_ = g;
  if (dim_ == 2) g_[2] = 0;
  if (dim_ == 2) update_d<2>(dt_v, dt_x, g, time); else update_d<3>(dt_v, dt_x, g, time);
}

Real System::stable_dt(Id* id) const {
  const auto& P = *ps_;
  Real best = kInfinity;
  std::size_t arg = 0;
  for (std::size_t k = 0; k < P.n_active; ++k) {
    const Real dt = P.h[k] / (P.c[k] + P.v[k].norm());
    if (dt < best) { best = dt; arg = k; }
  }
  if (id && P.n_active) *id = P.id[arg];
  return best;
}

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------

Real System::kinetic_energy() const {
  const auto& P = *ps_;
  Real ke = 0;
  for (std::size_t k = 0; k < P.n; ++k) ke += 0.5 * P.mass[k] * P.v[k].squaredNorm();
  return ke;
}
Real System::internal_energy() const {
  const auto& P = *ps_;
  Real ie = 0;
  for (std::size_t k = 0; k < P.n; ++k) ie += P.mass[k] * P.e[k];
  return ie;
}
void System::part_energies(std::vector<Real>& internal, std::vector<Real>& kinetic) const {
  const auto& P = *ps_;
  internal.assign(parts_.size(), 0);
  kinetic.assign(parts_.size(), 0);
  for (std::size_t k = 0; k < P.n; ++k) {
    const auto pi = static_cast<std::size_t>(P.part[k]);
    internal[pi] += P.mass[k] * P.e[k];
    kinetic[pi] += 0.5 * P.mass[k] * P.v[k].squaredNorm();
  }
}

void System::frame(state::Frame& fr) const {
  const auto& P = *ps_;
  const std::size_t n = P.n;
  state::FrameBlock b;
  b.name = "sph";
  b.kind = state::FrameBlock::Kind::Points;
  b.points.resize(n);
  auto arr = [&](const char* name, int comp) {
    state::FrameArray a; a.name = name; a.components = comp; a.values.resize(n * static_cast<std::size_t>(comp));
    return a;
  };
  auto vel = arr("velocity", 3), pres = arr("pressure", 1), dens = arr("density", 1), sl = arr("smoothing_length", 1),
       mass = arr("mass", 1), ie = arr("internal_energy", 1), pid = arr("part_id", 1), act = arr("active", 1), ids = arr("id", 1);
  for (std::size_t k = 0; k < n; ++k) {
    const auto o = static_cast<std::size_t>(P.orig[k]);
    b.points[o] = P.x[k];
    for (int d = 0; d < 3; ++d) vel.values[3 * o + static_cast<std::size_t>(d)] = P.v[k][d];
    pres.values[o] = P.p[k]; dens.values[o] = P.rho[k]; sl.values[o] = P.h[k]; mass.values[o] = P.mass[k];
    ie.values[o] = P.e[k] * P.mass[k];
    pid.values[o] = static_cast<Real>(m_.parts[static_cast<std::size_t>(P.part[k])].id);
    act.values[o] = P.active[k] == state::kParticleActive ? 1 : 0;
    ids.values[o] = static_cast<Real>(P.id[k]);
  }
  b.point_data = {std::move(vel), std::move(pres), std::move(dens), std::move(sl), std::move(mass), std::move(ie),
                  std::move(pid), std::move(act), std::move(ids)};
  fr.blocks.push_back(std::move(b));
}

void System::history(state::HistorySample& h) const {
  const auto& P = *ps_;
  if (m_.output.history_sph.empty()) return;
  std::vector<std::size_t> where(P.n);
  for (std::size_t k = 0; k < P.n; ++k) where[static_cast<std::size_t>(P.orig[k])] = k;
  for (Index o : m_.output.history_sph) {
    if (o < 0 || static_cast<std::size_t>(o) >= P.n) continue;
    const auto k = where[static_cast<std::size_t>(o)];
    state::SphSummary s;
    s.particle = P.id[k];
    s.density = P.rho[k];
    s.pressure = P.p[k];
    s.smoothing_length = P.h[k];
    s.internal_energy = P.e[k] * P.mass[k];
    s.stress = Voigt6::Zero();
    s.stress.head<3>().setConstant(-P.p[k]);
    s.v = P.v[k];
    s.neighbours = neighbour_count(k);
    h.sph.push_back(s);
  }
}

std::string System::health() const {
  const auto& P = *ps_;
  for (std::size_t k = 0; k < P.n_active; ++k) {
    if (!std::isfinite(P.rho[k]) || !std::isfinite(P.x[k].squaredNorm()) || !(P.rho[k] > 0))
      return fmt::format("SPH particle {} (part {}): non-finite or non-positive state (rho = {})", P.id[k],
                         m_.parts[static_cast<std::size_t>(P.part[k])].id, P.rho[k]);
  }
  return {};
}

int System::neighbour_count(std::size_t k) const {
  return k + 1 < impl_->nb_begin.size() ? static_cast<int>(impl_->nb_begin[k + 1] - impl_->nb_begin[k]) : 0;
}

std::vector<std::int32_t> System::neighbour_list(std::size_t k) const {
  if (k + 1 >= impl_->nb_begin.size()) return {};
  // Only those within the true support (the stored list includes the skin).
  const auto& P = *ps_;
  std::vector<std::int32_t> out;
  for (auto a = impl_->nb_begin[k]; a < impl_->nb_begin[k + 1]; ++a) {
    const auto j = static_cast<std::size_t>(impl_->nb[a]);
    const Real rs = kappa_ * (pair_max_ ? std::max(P.h[k], P.h[j]) : 0.5 * (P.h[k] + P.h[j]));
    if ((P.x[k] - P.x[j]).squaredNorm() < rs * rs) out.push_back(static_cast<std::int32_t>(j));
  }
  return out;
}

std::size_t System::bytes() const {
  const auto& I = *impl_;
  std::size_t b = ps_->bytes();
  for (const auto& v : I.buf) b += v.capacity() * sizeof(std::uint32_t);
  b += I.nb.capacity() * sizeof(std::uint32_t) + I.nb_begin.capacity() * 4 + I.key.capacity() * 8;
  b += I.real_cells.bytes() + I.ghost_cells.bytes() + I.gsrc.capacity() * 4 + I.gmap.capacity() * 4;
  return b;
}

}  // namespace pontoon::sph
