// SPDX-License-Identifier: MIT
/// @file
/// @brief SPH solver core: setup, cell-sorted neighbour lists with a Verlet skin, symmetry-plane
/// ghosts, the interaction pass and the central-difference particle update.
#include "sph/system.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <immintrin.h>
#include <numeric>
#include <parallel/algorithm>
#include <type_traits>
#include <omp.h>
#include <stdexcept>
#include <variant>

#include <Eigen/Dense>

#include "kernels/sph/kernels.hpp"
#include "model/model.hpp"
#include "sph/stress.hpp"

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
  /// Same as range() for a caller whose `lo` never decreases between calls with the same cursor
  /// (cur < 0: not yet placed): the cursor walks forward instead of a binary search per call.
  std::pair<std::int32_t, std::int32_t> range_from(std::int64_t& cur, std::uint64_t lo, std::uint64_t hi) const {
    const auto nk = static_cast<std::int64_t>(keys.size());
    const std::uint64_t* k = keys.data();
    if (cur >= 0) {
      int steps = 0;
      while (cur < nk && k[cur] < lo && steps < 8) { ++cur; ++steps; }
      if (steps == 8) cur = -1;
    }
    if (cur < 0) cur = std::lower_bound(keys.begin(), keys.end(), lo) - keys.begin();
    auto e = cur;
    while (e < nk && k[e] <= hi) ++e;
    return {begin[static_cast<std::size_t>(cur)], begin[static_cast<std::size_t>(e)]};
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
  /// nb[nb_begin[i] .. nb_begin[i+1]) (storage indices; ghosts >= n), 4 bytes/entry; nb keeps
  /// some slack beyond nb_begin[na] between builds (rebuild(), step 4).
  std::vector<std::uint32_t> nb;
  std::vector<std::uint32_t> nb_begin;
  std::size_t nb_last = 0;                       ///< list entries of the last build
  std::vector<std::size_t> nb_thread_last;       ///< entries each thread wrote in the last build
  std::vector<std::uint64_t> scratch;
  /// Key axes: axis[0] varies fastest; the slowest (axis[1] in 2D, axis[2] in 3D) is the slab axis.
  int axis[3] = {0, 1, 2};
  /// Slabs: storage ranges [slab_begin[s], slab_begin[s+1]) of the active particles whose cells
  /// along the slab axis lie in one band of `cell_divisions` cells (at least the reach thick), so
  /// a half-list pair (i < j) of slab s has j in slab s or s + 1. colour[c]: the slabs of parity c
  /// of their band index; the slabs of one colour write disjoint particle sets.
  std::vector<std::uint32_t> slab_begin;
  std::vector<std::uint32_t> colour[2];
  /// FORM = 1 scratch: the moment matrix (upper triangle, 6 per particle) and the raw acceleration
  /// sums (3 per particle) of the active particles.
  std::vector<Real> ren_a, ren_acc;
  /// Multi-resolution scenes (interface_solve):
  std::vector<Real> gam;            ///< Gamma_i = sum_j V_j grad_i W_ij (3 per active particle)
  std::vector<std::uint8_t> mixed;  ///< 1: the particle has a neighbour of another h0 (the band)
  /// Interface correction vectors a_i (3 per storage entry; ghosts mirror their source) of the
  /// pair gradient G_ij = grad_i W_ij - (a_i - a_j) W_ij, the band's list and the asymmetric part of
  /// the FORM 1 moment matrix (9 per active particle).
  std::vector<Real> aa, aa_new, ren_c;
  std::vector<std::uint32_t> band;
  std::vector<std::uint8_t> inset;  ///< 1 for storage entries in the solve set (ghosts: their source's)
  /// The band-band pairs of one slab, row by row in storage order: rows row[r] with their pairs
  /// [row_end[r-1], row_end[r]) of neighbour j and kernel value W_ij (built once per step by
  /// interface_solve, used by its sweeps and by the FORM 0 band force pass).
  struct BandPairs {
    std::vector<std::uint32_t> row, row_end, j;
    std::vector<Real> w;
    void clear() { row.clear(); row_end.clear(); j.clear(); w.clear(); }
  };
  std::vector<BandPairs> band_pairs;  ///< one per slab
  std::vector<Real> work_blocks;      ///< update: body-force work per block of 4096 particles
  /// update: per thread and part, the largest Mach^2 of the thread's particles and its storage
  /// index (threads kMachStride(parts) apart, a cache line at least)
  struct MachCand { Real m2; std::size_t k; };
  std::vector<MachCand> mach_cand;
  std::vector<Real> shepard;          ///< interface_solve: sum_j V_j W_ij (self included) of the band
  std::vector<Real> band_sum;         ///< interface_solve: sum of V_j W_ij over each particle's band pairs
  /// interface_solve: union-find parents (per active particle), the connected part of each band
  /// entry, a scratch map from root to part, per-part sums (3 + volume) and the number of parts.
  std::vector<std::uint32_t> comp, comp_of, comp_root;
  std::vector<Real> comp_sum;
  std::uint32_t ncomp = 0;
  /// SIMD pair loops: (x, y, z, h) and (vx, vy, vz, m) of every storage entry, 4 doubles each,
  /// packed by the forces pass (v again before the density pass).
  std::vector<Real> xh, vm, acc;
  /// Reverse lists (the pairs (i, k) with i < k, by k), built on demand for neighbour_list().
  mutable std::vector<std::uint32_t> rev, rev_begin;

  std::uint64_t key_of(const Vec3& x, int dim) const {
    const Real inv = 1 / cell;
    const auto ix = clamp_cell((x[axis[0]] - origin[axis[0]]) * inv);
    const auto iy = clamp_cell((x[axis[1]] - origin[axis[1]]) * inv);
    const auto iz = dim == 3 ? clamp_cell((x[axis[2]] - origin[axis[2]]) * inv) : 0;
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
    const Real c0sq = pp.eos.reference_c2();
    pp.inv_c0_sq = c0sq > 0 ? 1 / c0sq : 0;
    if (part.hourglass >= 0 && part.hourglass < static_cast<Index>(m.hourglass.size()) && !av_from_part) {
      alpha_ = m.hourglass[static_cast<std::size_t>(part.hourglass)].q2;
      beta_ = m.hourglass[static_cast<std::size_t>(part.hourglass)].q1;
      av_from_part = true;
    }
  }
  stress_ = StressPass::create(m, parts_, dim_);  // MU > 0 or strength materials only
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
    // The part's spacing is the median nearest-neighbour distance: the lattice spacing of a
    // regular distribution, and not set by a few stray particles (the largest distance was).
    std::vector<Real> d;
    d.reserve(idx.size());
    for (auto k : idx)
      if (std::isfinite(nn[static_cast<std::size_t>(k)])) d.push_back(nn[static_cast<std::size_t>(k)]);
    Real spacing = 0;
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
      spacing = d[d.size() / 2];
    }
    parts_[pi].spacing = spacing;
    // Isolated particles: the nearest neighbour farther than kIsolated spacings.
    constexpr Real kIsolated = 3;
    std::vector<std::int64_t> lonely;
    for (auto k : idx)
      if (spacing > 0 && nn[static_cast<std::size_t>(k)] > kIsolated * spacing) lonely.push_back(k);
    if (!lonely.empty()) {
      std::string ids;
      for (std::size_t a = 0; a < lonely.size() && a < 10; ++a)
        ids += fmt::format("{}{}", a ? ", " : "", P.id[static_cast<std::size_t>(lonely[a])]);
      if (lonely.size() > 10) ids += fmt::format(" and {} more", lonely.size() - 10);
      const auto k0 = static_cast<std::size_t>(lonely[0]);
      warnings_.push_back(fmt::format(
          "SPH part {}: {} isolated particle(s) (nearest neighbour more than {} x the spacing {:.4g} away): "
          "particle {} at ({:.6g}, {:.6g}, {:.6g}) is {:.4g} from its nearest neighbour; particles {}",
          m_.parts[pi].id, lonely.size(), kIsolated, spacing, P.id[k0], P.x[k0][0], P.x[k0][1], P.x[k0][2],
          nn[k0], ids));
    }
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
  hydro_level_ = common;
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
  // Multi-resolution: CONT = 0 parts of different h0 (the interface correction of interact_k).
  part_h0_.assign(parts_.size(), 0);
  std::vector<char> used(parts_.size(), 0);
  // Particles bound to solids (ParticleSet::driven, docs/coupling.md) are no resolution of the fluid.
  for (std::size_t k = 0; k < P.n; ++k)
    if (!P.driven[k]) used[static_cast<std::size_t>(P.part[k])] = 1;
  // h0 within a relative 1e-6 of an earlier part's counts as the same resolution.
  Real h0_lo = kInfinity, h0_hi = 0;
  for (std::size_t pi = 0; pi < parts_.size(); ++pi) {
    if (!parts_[pi].is_sph) continue;
    part_h0_[pi] = parts_[pi].h0;
    for (std::size_t pj = 0; pj < pi; ++pj)
      if (parts_[pj].is_sph && std::abs(parts_[pj].h0 - parts_[pi].h0) <= 1e-6 * std::max(parts_[pj].h0, parts_[pi].h0)) {
        part_h0_[pi] = part_h0_[pj];
        break;
      }
    if (!used[pi]) continue;
    h0_lo = std::min(h0_lo, part_h0_[pi]);
    h0_hi = std::max(h0_hi, part_h0_[pi]);
  }
  multires_ = opt_.interface_correction && !cont_apart_ && h0_hi > h0_lo;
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
    P.driven[g] = P.driven[s];
    P.orig[g] = P.orig[s]; P.id[g] = P.id[s];
  }
}

template <int D>
void System::rebuild() {
  auto& P = *ps_;
  auto& I = *impl_;
  const std::size_t n = P.n;
  bool aa_carried = false;
  // 1. Grid from the active particles' bounding box and the largest h.
  Vec3 lo = Vec3::Constant(kInfinity), up = Vec3::Constant(-kInfinity);
  Real hmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (P.active[k] != state::kParticleActive) continue;
    lo = lo.cwiseMin(P.x[k]);
    up = up.cwiseMax(P.x[k]);
    hmax = std::max(hmax, P.h[k]);
  }
  if (!(hmax > 0)) hmax = 1;
  skin_ = opt_.skin_fraction * kappa_ * hmax;
  const Real reach = kappa_ * hmax + skin_;
  I.cell = reach / opt_.cell_divisions;
  I.origin = (lo.array().isFinite().all() ? lo : Vec3::Zero()) - Vec3::Constant(2 * reach);
  // The slab axis (slowest in the key) is the longest side of the box: the most slabs to share
  // among the threads.
  {
    int slow = D - 1;
    for (int d = 0; d < D; ++d)
      if (up[d] - lo[d] > up[slow] - lo[slow]) slow = d;
    int a = 0;
    for (int d = 0; d < D; ++d) if (d != slow) I.axis[a++] = d;
    I.axis[D - 1] = slow;
    if (D == 2) I.axis[2] = 2;
  }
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
    // (key, NID) is a total order, so the parallel sort gives the same permutation for any
    // thread count.
    __gnu_parallel::sort(items.begin(), items.end(), [ids](const SortItem& a, const SortItem& b) {
      return a.key != b.key ? a.key < b.key : ids[a.idx] < ids[b.idx];
    });
    bool identity = true;
    for (std::size_t k = 0; k < n && identity; ++k) identity = items[k].idx == static_cast<std::int64_t>(k);
    std::size_t na = 0;
    while (na < n && items[na].key != kNoKey) ++na;
    P.n_active = na;
    P.resize_storage(n);  // drop old ghosts before permuting
    if (!identity) P.permute(ItemPerm{&items}, I.scratch);
    // The interface vectors a_i follow their particles, so the band solve starts warm after a
    // rebuild as it does between rebuilds (ghost entries are mirrored again by the solve).
    aa_carried = multires_ && aa_build_ == stats_.rebuilds && I.aa.size() >= 3 * n;
    if (aa_carried && !identity) {
      std::vector<Real> moved(3 * n);
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t d = 0; d < 3; ++d) moved[3 * k + d] = I.aa[3 * static_cast<std::size_t>(items[k].idx) + d];
      I.aa.swap(moved);
    }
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
  // 4. Half neighbour lists: particle i lists the real j > i and every ghost within reach (fixed
  // order); the pair loops add each pair's share to both ends (see interact_k).
  const int nt = omp_get_max_threads();
  // Every thread writes its lists straight into nb, into a region of its own sized from its share
  // of the previous build (+1/32); the static schedule gives thread t a contiguous cell range, so
  // closing the gaps afterwards (in thread order) yields the lists in storage order. A thread that
  // outgrows its region continues in a local overflow buffer. nb keeps its size between builds:
  // no allocation, no page faults, no shared header written per entry.
  const auto tn = static_cast<std::size_t>(nt);
  if (I.nb_thread_last.size() != tn) I.nb_thread_last.assign(tn, I.nb_last / tn);
  std::vector<std::size_t> region(tn + 1, 0), count(tn, 0);
  for (std::size_t t = 0; t < tn; ++t) region[t + 1] = region[t] + I.nb_thread_last[t] + I.nb_thread_last[t] / 32 + 1024;
  if (I.nb.size() < region[tn] || I.nb.size() > 2 * region[tn] + 4096) {
    std::vector<std::uint32_t>().swap(I.nb);
    I.nb.resize(region[tn] + region[tn] / 32);  // room to grow before the next reallocation
  }
  I.nb_begin.assign(na + 1, 0);
  std::vector<std::vector<std::uint32_t>> overflow(tn);
  std::vector<std::pair<std::int64_t, std::int64_t>> thread_range(tn, {0, 0});
  const Real* X = P.x.data()->data();
  const Real* H = P.h.data();
  const std::int32_t* PART = P.part.data();
  const std::uint8_t* DRIVEN = P.driven.data();  // two driven particles: no pair (docs/coupling.md)
  const Real kappa_h = kappa_;
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
  const Real skin = skin_;
  const bool apart = cont_apart_;
  const std::int64_t R = opt_.cell_divisions;
  const std::int64_t ncell = static_cast<std::int64_t>(I.real_cells.keys.size());
  std::uint32_t* const NBB = I.nb_begin.data();
  std::uint32_t* const NB = I.nb.data();
  const CellIndex& RC = I.real_cells;
  const CellIndex& GC = I.ghost_cells;
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    const auto tt = static_cast<std::size_t>(t);
    std::uint32_t* const base = NB + region[tt];
    const std::size_t room = region[tt + 1] - region[tt];
    std::vector<std::uint32_t>& over = overflow[tt];
    std::size_t m = 0;  // entries written by this thread
    auto emit = [&](std::uint32_t j) {
      if (m < room) base[m] = j;
      else over.push_back(j);
      ++m;
    };
    std::int64_t first = -1, last = -1;
    std::pair<std::int32_t, std::int32_t> ranges[64];
    std::vector<std::uint32_t> mid, tail;  // entries with h <= r < kappa h, and in the skin only
    // Cell-index cursors per stencil row (real, ghost): this thread's cells come in key order.
    std::vector<std::int64_t> cursor(static_cast<std::size_t>(2 * (2 * R + 1) * (2 * R + 1)), -1);
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < ncell; ++c) {
      const std::uint64_t key = RC.keys[static_cast<std::size_t>(c)];
      const std::int64_t ix = std::int64_t(key & kMask), iy = std::int64_t((key >> kBits) & kMask), iz = std::int64_t(key >> (2 * kBits));
      int nr = 0;
      const std::int64_t zr = D == 3 ? R : 0;
      for (std::int64_t dz = -zr; dz <= zr; ++dz) {
        if (iz + dz < 0 || iz + dz > std::int64_t(kMask)) continue;
        for (std::int64_t dy = -R; dy <= R; ++dy) {
          if (iy + dy < 0 || iy + dy > std::int64_t(kMask)) continue;
          const std::uint64_t klo = pack(std::max<std::int64_t>(ix - R, 0), iy + dy, iz + dz);
          const std::uint64_t khi = pack(std::min<std::int64_t>(ix + R, std::int64_t(kMask)), iy + dy, iz + dz);
          const auto row = static_cast<std::size_t>(2 * ((dz + zr) * (2 * R + 1) + dy + R));
          if (dz > 0 || (dz == 0 && dy >= 0)) {  // rows below hold no real j > i
            auto rr = RC.range_from(cursor[row], klo, khi);
            if (rr.first < rr.second) ranges[nr++] = rr;
          }
          if (ng) {
            auto gr = GC.range_from(cursor[row + 1], klo, khi);
            if (gr.first < gr.second) ranges[nr++] = {static_cast<std::int32_t>(n) + gr.first, static_cast<std::int32_t>(n) + gr.second};
          }
        }
      }
      const auto b = RC.begin[static_cast<std::size_t>(c)], e = RC.begin[static_cast<std::size_t>(c) + 1];
      for (auto i = b; i < e; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const Real xi = X[3 * ii], yi = X[3 * ii + 1], zi = X[3 * ii + 2];
        const Real hi = H[ii];
        const std::int32_t pi = PART[ii];
        NBB[ii] = static_cast<std::uint32_t>(m);  // local; made global below
        if (first < 0) first = i;
        last = i;
        // Each list holds the pairs with r < h_ij first, then those with r < kappa h_ij, then the
        // skin: the branches of the pair loops then mostly go the same way as the previous pair.
        mid.clear(); tail.clear();
        for (int r = 0; r < nr; ++r) {
          for (auto j = std::max(ranges[r].first, i + 1); j < ranges[r].second; ++j) {
            const auto jj = static_cast<std::size_t>(j);
            const Real dx = xi - X[3 * jj], dy = yi - X[3 * jj + 1];
            Real d2 = dx * dx + dy * dy;
            if constexpr (D == 3) { const Real dz = zi - X[3 * jj + 2]; d2 += dz * dz; }
            const Real hij = pw_mean * (hi + H[jj]) + pw_max * std::max(hi, H[jj]);
            const Real rc = kappa_h * hij + skin;
            if (d2 < rc * rc && (!apart || PART[jj] == pi) && !(DRIVEN[ii] & DRIVEN[jj])) {
              if (d2 < hij * hij) emit(static_cast<std::uint32_t>(j));
              else if (d2 < kappa_h * kappa_h * hij * hij) mid.push_back(static_cast<std::uint32_t>(j));
              else tail.push_back(static_cast<std::uint32_t>(j));
            }
          }
        }
        for (const auto j : mid) emit(j);
        for (const auto j : tail) emit(j);
      }
    }
    thread_range[tt] = first < 0 ? std::pair<std::int64_t, std::int64_t>{0, 0}
                                 : std::pair<std::int64_t, std::int64_t>{first, last + 1};
    count[tt] = m;
  }
  // Close the gaps in thread order and make the offsets global. Moving down is safe while no
  // earlier thread overflowed (dest <= region start); otherwise copy through a fresh array.
  std::size_t total = 0;
  for (std::size_t t = 0; t < tn; ++t) total += count[t];
  if (total >= std::size_t(0xffffffffu)) throw std::runtime_error("SPH: more than 2^32 neighbour-list entries");
  bool overflowed = false;
  for (std::size_t t = 0; t < tn; ++t) overflowed = overflowed || count[t] > region[t + 1] - region[t];
  std::vector<std::uint32_t> fresh;
  if (overflowed) fresh.resize(total + total / 16 + 1024 * tn);
  std::uint32_t* const dst0 = overflowed ? fresh.data() : NB;
  std::size_t dest = 0;
  for (std::size_t t = 0; t < tn; ++t) {
    const std::size_t in_region = std::min(count[t], region[t + 1] - region[t]);
    if (dst0 + dest != NB + region[t] && in_region) std::memmove(dst0 + dest, NB + region[t], in_region * 4);
    if (!overflow[t].empty()) std::memcpy(dst0 + dest + in_region, overflow[t].data(), overflow[t].size() * 4);
    const auto off = static_cast<std::uint32_t>(dest);
    if (off)
      for (auto k = thread_range[t].first; k < thread_range[t].second; ++k) NBB[static_cast<std::size_t>(k)] += off;
    dest += count[t];
    I.nb_thread_last[t] = count[t];
  }
  if (overflowed) I.nb.swap(fresh);
  I.nb_begin[na] = static_cast<std::uint32_t>(total);
  // 5. Slabs: bands of R cells along the slab axis (the slowest key component), contiguous in
  // storage. A pair spans at most R cells, so slab s only writes to slabs s and s + 1.
  I.slab_begin.clear();
  I.colour[0].clear(); I.colour[1].clear();
  {
    const int shift = D == 3 ? 2 * kBits : kBits;
    std::uint64_t prev = kNoKey;
    for (std::size_t k = 0; k < na; ++k) {
      const std::uint64_t band = ((I.key[k] >> shift) & kMask) / static_cast<std::uint64_t>(R);
      if (band != prev) {
        I.colour[band & 1].push_back(static_cast<std::uint32_t>(I.slab_begin.size()));
        I.slab_begin.push_back(static_cast<std::uint32_t>(k));
        prev = band;
      }
    }
    I.slab_begin.push_back(static_cast<std::uint32_t>(na));
  }
  std::vector<std::uint32_t>().swap(I.rev);
  std::vector<std::uint32_t>().swap(I.rev_begin);
  // The cell index and keys are only needed while building.
  std::vector<std::uint64_t>().swap(I.key);
  I.real_cells = CellIndex{};
  I.ghost_cells = CellIndex{};
  stats_.neighbour_entries = total;
  I.nb_last = total;
  stats_.rebuilds++;
  if (aa_carried) {
    I.aa.resize(3 * P.storage_size(), 0);
    aa_build_ = stats_.rebuilds;
  }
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
  drift_ += P.driven_drift;  // displacement of the driven particles (ParticleSet::driven_drift)
  P.driven_drift = 0;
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

namespace {

/// Runs body(begin, end) over the storage ranges of the slabs, colour by colour. The slabs of one
/// colour write disjoint sets of particles and each slab runs its rows in storage order, so every
/// accumulator receives its terms in the same order for any schedule and any thread count.
/// Thread t runs the slabs whose middle lies in the t-th of equal storage ranges, the range that
/// schedule(static) gives it in the loops over the particles: the records it packs and updates
/// there stay in its own cache (handing them from core to core made small 2-D scenes slower on
/// two threads than on one).
template <class Body>
void for_each_slab(const std::vector<std::uint32_t>& slab_begin, const std::vector<std::uint32_t> (&colour)[2],
                   const Body& body, bool parallel = true) {
  // parallel = false runs the same slabs in the same order on one thread: the sums are the same.
  // A body taking (b, e, slab) is also given the slab's index.
  const std::uint64_t na = slab_begin.empty() ? 0 : slab_begin.back();
  for (int c = 0; c < 2; ++c) {
    const std::uint32_t* sl = colour[c].data();
    const std::size_t ns = colour[c].size();
#pragma omp parallel if (parallel)
    {
      const auto nt = static_cast<std::uint64_t>(omp_get_num_threads());
      const auto t = static_cast<std::uint64_t>(omp_get_thread_num());
      const std::uint64_t q = (na + nt - 1) / nt;
      for (std::size_t s = 0; s < ns; ++s) {
        const std::uint32_t b = slab_begin[sl[s]], e = slab_begin[sl[s] + 1];
        const std::uint64_t mid = (std::uint64_t(b) + e) / 2;
        if (q == 0 ? t != 0 : std::min<std::uint64_t>(mid / q, nt - 1) != t) continue;
        if constexpr (std::is_invocable_v<const Body&, std::uint32_t, std::uint32_t, std::uint32_t>)
          body(b, e, sl[s]);
        else
          body(b, e);
      }
    }
  }
}

/// Read-only particle arrays of the pair loops (copied into each slab task's locals).
struct PairArrays {
  const Real *x, *v, *m, *rho, *p, *c, *h;
  const std::uint32_t *nb, *nbb;
  std::uint32_t n;
  const Real *xh = nullptr, *vm = nullptr;  ///< packed (x, y, z, h) and (vx, vy, vz, m) records (SIMD)
  Real* acc = nullptr;  ///< SIMD: 4 accumulators per real particle (+ one spare) for the shares of j
};

PairArrays pair_arrays(const state::ParticleSet& P, const System::Impl& I) {
  return {P.x.data()->data(), P.v.data()->data(), P.mass.data(), P.rho.data(), P.p.data(), P.c.data(),
          P.h.data(), I.nb.data(), I.nb_begin.data(), static_cast<std::uint32_t>(P.n)};
}

/// Distance and pair smoothing length of a listed pair, false beyond the kernel support (the
/// same tests and floor on r as the pair loops).
template <int D>
inline bool band_pair(const Real* X, const Real* H, std::uint32_t i, std::uint32_t j, Real hi, Real kappa2,
                      Real pw_mean, Real pw_max, Real& r, Real& hij) {
  const Real dx = X[3 * i] - X[3 * j], dy = X[3 * i + 1] - X[3 * j + 1];
  const Real dz = D == 3 ? X[3 * i + 2] - X[3 * j + 2] : 0;
  const Real r2 = dx * dx + dy * dy + dz * dz;
  hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
  if (r2 >= kappa2 * hij * hij) return false;
  r = std::max(std::sqrt(r2), Real(1e-12) * hij);
  return true;
}

/// Interface-band share of the pressure term under FORM 0: the pairs with both ends in the band
/// add -coef_p (a_i - a_j) W_ij to G_ij (see interact_k). Run after a pass with the plain grad W
/// (the AVX-512 loops), it gives the same sums as the fused scalar loop up to rounding; it walks
/// the slab's band pairs of interface_solve, so its cost is the band's.
template <int D, class BP>
void band_force_rows(const PairArrays& a, const Real* AA, const BP& bp, Real* T) {
  const Real *M = a.m, *RHO = a.rho, *PR = a.p;
  std::uint32_t k = 0;
  for (std::size_t r = 0; r < bp.row.size(); ++r) {
    const std::uint32_t i = bp.row[r];
    const Real pi = PR[i], mi = M[i], inv_rhoi = 1 / RHO[i];
    Real cx = 0, cy = 0, cz = 0;
    for (; k < bp.row_end[r]; ++k) {
      const std::uint32_t j = bp.j[k];
      const Real s = mi * M[j] * (pi + PR[j]) * inv_rhoi / RHO[j] * bp.w[k];
      const Real ux = s * (AA[3 * i] - AA[3 * j]), uy = s * (AA[3 * i + 1] - AA[3 * j + 1]);
      const Real uz = D == 3 ? s * (AA[3 * i + 2] - AA[3 * j + 2]) : 0;
      cx += ux; cy += uy; cz += uz;
      if (j < a.n) {
        T[3 * j] -= ux; T[3 * j + 1] -= uy;
        if constexpr (D == 3) T[3 * j + 2] -= uz;
      }
    }
    T[3 * i] += cx; T[3 * i + 1] += cy;
    if constexpr (D == 3) T[3 * i + 2] += cz;
  }
}

/// Interface-band share of the density rate: -W_ij (a_i - a_j) . v_ij for band-band pairs.
template <int D, class K>
void band_density_rows(const PairArrays& a, const Real* AA, const std::uint8_t* SF, Real* DRHO, std::uint32_t b,
                       std::uint32_t e, Real kappa2, Real pw_mean, Real pw_max) {
  const Real *X = a.x, *V = a.v, *M = a.m, *H = a.h;
  for (std::uint32_t i = b; i < e; ++i) {
    if (!SF[i]) continue;
    const Real hi = H[i], mi = M[i];
    Real drho = 0;
    for (std::uint32_t k = a.nbb[i]; k < a.nbb[i + 1]; ++k) {
      const std::uint32_t j = a.nb[k];
      Real r, hij;
      if (!SF[j] || !band_pair<D>(X, H, i, j, hi, kappa2, pw_mean, pw_max, r, hij)) continue;
      Real dav = 0;
      for (int d = 0; d < D; ++d) dav += (AA[3 * i + d] - AA[3 * j + d]) * (V[3 * i + d] - V[3 * j + d]);
      const Real w = -K::w(r, hij) * dav;
      drho += M[j] * w;
      if (j < a.n) DRHO[j] += mi * w;
    }
    DRHO[i] += drho;
  }
}

/// AVX-512 pair loops (cubic B-spline, FORM 0), chosen at run time where the CPU has AVX-512F
/// (builds target generic x86-64); PONTOON_SPH_SIMD=0 selects the scalar loops. Eight list
/// entries per vector: the same per-pair arithmetic as the scalar loops (no FMA), the particle's
/// own sums kept per lane and reduced at the end of the row (a fixed order for a given build),
/// the shares of j gathered, added and scattered (the entries of one row are distinct, so the
/// lanes never collide).
// GCC 12's AVX-512 headers trip -Wmaybe-uninitialized (their _mm512_undefined_* placeholders).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
bool use_simd512() {
  static const bool on = [] {
    const char* env = std::getenv("PONTOON_SPH_SIMD");
    if (env && env[0] == '0') return false;
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return on;
}

struct PairCoefs {
  Real alpha, beta, kappa2, pw_mean, pw_max;
};

/// F = sigma / h^(D+2) theta'(q)/q of the cubic B-spline from q, 1/h and 1/q (CubicBSpline::f_q).
template <int D>
__attribute__((target("avx512f"))) inline __m512d cubic_f_q(__m512d q, __m512d ih, __m512d iq) {
  const __m512d t = _mm512_max_pd(_mm512_sub_pd(_mm512_set1_pd(2.0), q), _mm512_setzero_pd());
  const __m512d inner = _mm512_add_pd(_mm512_set1_pd(-3.0), _mm512_mul_pd(_mm512_set1_pd(2.25), q));
  const __m512d outer = _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(-0.75), t), t), iq);
  const __mmask8 in = _mm512_cmp_pd_mask(q, _mm512_set1_pd(1.0), _CMP_LT_OQ);
  const __m512d th = _mm512_mask_blend_pd(in, outer, inner);
  __m512d p = ih;
  for (int k = 1; k < D + 2; ++k) p = _mm512_mul_pd(p, ih);
  return _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(kernels::sph::CubicBSpline<D>::sigma), p), th);
}

__attribute__((target("avx512f"))) inline __m512d gather(__mmask8 m, __m256i idx, const Real* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, idx, base, 8);
}

/// The four components of the 4-double records jj[0..7] of `rec` as four vectors (eight 32-byte
/// loads and a transpose: cheaper than four gathers).
__attribute__((target("avx512f"))) inline void load_rec8(const Real* rec, const std::uint32_t* jj, __m512d& a,
                                                         __m512d& b, __m512d& c, __m512d& d) {
  __m512d z[4];
  for (int l = 0; l < 4; ++l)
    z[l] = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(rec + 4 * std::size_t(jj[2 * l]))),
                              _mm256_loadu_pd(rec + 4 * std::size_t(jj[2 * l + 1])), 1);
  const __m512d z01 = z[0], z23 = z[1], z45 = z[2], z67 = z[3];
  const __m512i ab = _mm512_set_epi64(13, 9, 5, 1, 12, 8, 4, 0), cd = _mm512_set_epi64(15, 11, 7, 3, 14, 10, 6, 2);
  const __m512d t0 = _mm512_permutex2var_pd(z01, ab, z23), t1 = _mm512_permutex2var_pd(z01, cd, z23);
  const __m512d t2 = _mm512_permutex2var_pd(z45, ab, z67), t3 = _mm512_permutex2var_pd(z45, cd, z67);
  a = _mm512_shuffle_f64x2(t0, t2, 0x44);
  b = _mm512_shuffle_f64x2(t0, t2, 0xEE);
  c = _mm512_shuffle_f64x2(t1, t3, 0x44);
  d = _mm512_shuffle_f64x2(t1, t3, 0xEE);
}

/// acc[4 j + 0..3] += (a, b, c, d) of lane l for the eight indices j16 (distinct; j >= n, whose
/// terms are zero, go to the spare record n): the inverse transpose of load_rec8 and eight 32-byte
/// read-modify-writes instead of four gathers and four scatters.
__attribute__((target("avx512f"))) inline void add_rec8(Real* acc, __m512i j16, __m512i vn, __m512d a, __m512d b,
                                                        __m512d c, __m512d d) {
  const __m512i jr = _mm512_mask_blend_epi32(_mm512_cmpge_epu32_mask(j16, vn), j16, vn);
  alignas(64) std::uint32_t ja[16];
  _mm512_store_si512(ja, jr);
  const __m512d u0 = _mm512_unpacklo_pd(a, b), u1 = _mm512_unpackhi_pd(a, b);
  const __m512d v0 = _mm512_unpacklo_pd(c, d), v1 = _mm512_unpackhi_pd(c, d);
  const __m512i lo = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0), hi = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
  const __m512d r02 = _mm512_permutex2var_pd(u0, lo, v0), r46 = _mm512_permutex2var_pd(u0, hi, v0);
  const __m512d r13 = _mm512_permutex2var_pd(u1, lo, v1), r57 = _mm512_permutex2var_pd(u1, hi, v1);
  const __m256d rec[8] = {_mm512_castpd512_pd256(r02), _mm512_castpd512_pd256(r13), _mm512_extractf64x4_pd(r02, 1),
                          _mm512_extractf64x4_pd(r13, 1), _mm512_castpd512_pd256(r46), _mm512_castpd512_pd256(r57),
                          _mm512_extractf64x4_pd(r46, 1), _mm512_extractf64x4_pd(r57, 1)};
  for (int l = 0; l < 8; ++l) {
    Real* q = acc + 4 * std::size_t(ja[l]);
    _mm256_storeu_pd(q, _mm256_add_pd(_mm256_loadu_pd(q), rec[l]));
  }
}

/// Rows [b, e) of the forces pass (interact_k, FORM 0, cubic B-spline).
/// One batch of up to eight neighbours k .. k+7 of a particle (both pair passes): the indices,
/// the separation from the particle, the pair smoothing length and the mask of the pairs inside
/// the support.
struct Batch8 {
  __m512i j16;
  __m256i j;
  alignas(64) std::uint32_t jj[16];
  __m512d dx, dy, dz, r2, hij;
  __mmask8 m;
};

template <int D>
__attribute__((target("avx512f"))) inline void load_batch8(Batch8& bt, const std::uint32_t* NB, std::uint32_t k,
                                                           std::uint32_t end, const Real* XH, __m512d xi, __m512d yi,
                                                           __m512d zi, __m512d hi, __m512d kappa2, __m512d pwm,
                                                           __m512d pwx) {
  const unsigned cnt = end - k < 8 ? end - k : 8;
  const __mmask8 lm = static_cast<__mmask8>((1u << cnt) - 1);
  bt.j16 = _mm512_maskz_loadu_epi32(static_cast<__mmask16>(lm), NB + k);
  bt.j = _mm512_castsi512_si256(bt.j16);
  _mm512_store_si512(bt.jj, bt.j16);
  __m512d gx, gy, gz, hj;
  load_rec8(XH, bt.jj, gx, gy, gz, hj);
  bt.dx = _mm512_sub_pd(xi, gx);
  bt.dy = _mm512_sub_pd(yi, gy);
  bt.dz = D == 3 ? _mm512_sub_pd(zi, gz) : _mm512_setzero_pd();
  bt.r2 = _mm512_fmadd_pd(bt.dz, bt.dz, _mm512_fmadd_pd(bt.dy, bt.dy, _mm512_mul_pd(bt.dx, bt.dx)));
  bt.hij = _mm512_fmadd_pd(pwm, _mm512_add_pd(hi, hj), _mm512_mul_pd(pwx, _mm512_max_pd(hi, hj)));
  bt.m = _mm512_mask_cmp_pd_mask(lm, bt.r2, _mm512_mul_pd(_mm512_mul_pd(kappa2, bt.hij), bt.hij), _CMP_LT_OQ);
}

template <int D>
__attribute__((target("avx512f"))) void force_rows_simd(const PairArrays& a, Real* T, Real* DE, std::uint32_t b,
                                                         std::uint32_t e, const PairCoefs& pc) {
  const Real *X = a.x, *V = a.v, *M = a.m, *RHO = a.rho, *PR = a.p, *C = a.c, *H = a.h;
  const Real *XH = a.xh, *VM = a.vm;
  Real* const ACC = a.acc;
  const std::uint32_t *NB = a.nb, *NBB = a.nbb;
  const __m512i vn = _mm512_set1_epi32(static_cast<int>(a.n));
  const __m512d kappa2 = _mm512_set1_pd(pc.kappa2), pwm = _mm512_set1_pd(pc.pw_mean), pwx = _mm512_set1_pd(pc.pw_max);
  const __m512d zero = _mm512_setzero_pd();
  const __m512d malpha = _mm512_set1_pd(-pc.alpha), beta2 = _mm512_set1_pd(2 * pc.beta);
  for (std::uint32_t i = b; i < e; ++i) {
    const __m512d xi = _mm512_set1_pd(X[3 * i]), yi = _mm512_set1_pd(X[3 * i + 1]), zi = _mm512_set1_pd(X[3 * i + 2]);
    const __m512d vxi = _mm512_set1_pd(V[3 * i]), vyi = _mm512_set1_pd(V[3 * i + 1]), vzi = _mm512_set1_pd(V[3 * i + 2]);
    const Real mi_s = M[i];
    const __m512d hi = _mm512_set1_pd(H[i]), rhoi = _mm512_set1_pd(RHO[i]), pi = _mm512_set1_pd(PR[i]);
    const __m512d ci = _mm512_set1_pd(C[i]), mi = _mm512_set1_pd(mi_s);
    const __m512d inv_rhoi = _mm512_set1_pd(1 / RHO[i]);
    __m512d de = zero, ax = zero, ay = zero, az = zero;
    const std::uint32_t end = NBB[i + 1];
    for (std::uint32_t k = NBB[i]; k < end; k += 8) {
      Batch8 bt;
      load_batch8<D>(bt, NB, k, end, XH, xi, yi, zi, hi, kappa2, pwm, pwx);
      const __mmask8 m = bt.m;
      if (!m) continue;
      const __m512i j16 = bt.j16;
      const __m256i j = bt.j;
      const std::uint32_t* jj = bt.jj;
      const __m512d dx = bt.dx, dy = bt.dy, dz = bt.dz, r2 = bt.r2, hij = bt.hij;
      const __m512d one = _mm512_set1_pd(1.0);
      const __m512d rhoj = _mm512_mask_i32gather_pd(one, m, j, RHO, 8);
      const __m512d r = _mm512_max_pd(_mm512_sqrt_pd(r2), _mm512_mul_pd(_mm512_set1_pd(1e-12), hij));
      const __m512d rhos = _mm512_add_pd(rhoi, rhoj);
      const __m512d cc = _mm512_mul_pd(_mm512_fmadd_pd(_mm512_mul_pd(_mm512_set1_pd(0.01), hij), hij, r2), rhos);
      const __m512d ab = _mm512_mul_pd(hij, rhoj), cdp = _mm512_mul_pd(cc, r);
      const __m512d inv = _mm512_div_pd(one, _mm512_mul_pd(ab, cdp));
      const __m512d ih = _mm512_mul_pd(_mm512_mul_pd(inv, rhoj), cdp);
      const __m512d inv_rhoj = _mm512_mul_pd(_mm512_mul_pd(inv, hij), cdp);
      const __m512d inv_cc = _mm512_mul_pd(_mm512_mul_pd(inv, ab), r);
      const __m512d ir = _mm512_mul_pd(_mm512_mul_pd(inv, ab), cc);
      const __m512d fk = cubic_f_q<D>(_mm512_mul_pd(r, ih), ih, _mm512_mul_pd(hij, ir));
      const __m512d coef_p = _mm512_mul_pd(_mm512_mul_pd(_mm512_add_pd(pi, gather(m, j, PR)), inv_rhoi), inv_rhoj);
      __m512d gvx, gvy, gvz, mj;
      load_rec8(VM, jj, gvx, gvy, gvz, mj);
      __m512d vr = _mm512_fmadd_pd(_mm512_sub_pd(vyi, gvy), dy, _mm512_mul_pd(_mm512_sub_pd(vxi, gvx), dx));
      if constexpr (D == 3) vr = _mm512_fmadd_pd(_mm512_sub_pd(vzi, gvz), dz, vr);
      const __m512d mu = _mm512_mul_pd(hij, _mm512_min_pd(vr, zero));
      const __m512d lin = _mm512_mul_pd(_mm512_mul_pd(malpha, _mm512_add_pd(ci, gather(m, j, C))), mu);
      const __m512d quad = _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(beta2, mu), mu), inv_cc), rhos);
      const __m512d visc = _mm512_mul_pd(inv_cc, _mm512_add_pd(lin, quad));
      const __m512d g = _mm512_mul_pd(fk, _mm512_add_pd(coef_p, visc));
      const __m512d q = _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(0.5), fk), visc), vr);
      de = _mm512_mask3_fmadd_pd(mj, q, de, m);
      const __m512d sa = _mm512_mul_pd(mj, g);
      ax = _mm512_mask3_fnmadd_pd(sa, dx, ax, m);
      ay = _mm512_mask3_fnmadd_pd(sa, dy, ay, m);
      if constexpr (D == 3) az = _mm512_mask3_fnmadd_pd(sa, dz, az, m);
      const __mmask8 sm = m & static_cast<__mmask8>(_mm512_cmplt_epu32_mask(j16, vn));
      if (sm) {
        const __m512d sb = _mm512_mul_pd(_mm512_mul_pd(mi, mj), g);
        add_rec8(ACC, j16, vn, _mm512_maskz_mul_pd(sm, sb, dx), _mm512_maskz_mul_pd(sm, sb, dy),
                 D == 3 ? _mm512_maskz_mul_pd(sm, sb, dz) : zero, _mm512_maskz_mul_pd(sm, mi, q));
      }
    }
    (void)az;
    T[3 * i] += mi_s * _mm512_reduce_add_pd(ax);
    T[3 * i + 1] += mi_s * _mm512_reduce_add_pd(ay);
    if constexpr (D == 3) T[3 * i + 2] += mi_s * _mm512_reduce_add_pd(az);
    DE[i] += _mm512_reduce_add_pd(de);
  }
}

/// Rows [b, e) of the density pass (density_k, cubic B-spline). The shares of j go straight to
/// DRHO[j] (one double each; the slab colouring keeps them race-free and in row order), as in the
/// scalar loop.
template <int D>
__attribute__((target("avx512f"))) void density_rows_simd(const PairArrays& a, Real* DRHO, std::uint32_t b,
                                                           std::uint32_t e, const PairCoefs& pc) {
  const Real *X = a.x, *V = a.v, *M = a.m, *H = a.h;
  const Real *XH = a.xh, *VM = a.vm;
  const std::uint32_t *NB = a.nb, *NBB = a.nbb;
  const __m512i vn = _mm512_set1_epi32(static_cast<int>(a.n));
  const __m512d kappa2 = _mm512_set1_pd(pc.kappa2), pwm = _mm512_set1_pd(pc.pw_mean), pwx = _mm512_set1_pd(pc.pw_max);
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  alignas(64) Real share[8];
  for (std::uint32_t i = b; i < e; ++i) {
    const __m512d xi = _mm512_set1_pd(X[3 * i]), yi = _mm512_set1_pd(X[3 * i + 1]), zi = _mm512_set1_pd(X[3 * i + 2]);
    const __m512d vxi = _mm512_set1_pd(V[3 * i]), vyi = _mm512_set1_pd(V[3 * i + 1]), vzi = _mm512_set1_pd(V[3 * i + 2]);
    const __m512d hi = _mm512_set1_pd(H[i]), mi = _mm512_set1_pd(M[i]);
    __m512d drho = zero;
    const std::uint32_t end = NBB[i + 1];
    for (std::uint32_t k = NBB[i]; k < end; k += 8) {
      Batch8 bt;
      load_batch8<D>(bt, NB, k, end, XH, xi, yi, zi, hi, kappa2, pwm, pwx);
      const __mmask8 m = bt.m;
      if (!m) continue;
      const std::uint32_t* jj = bt.jj;
      const __m512d dx = bt.dx, dy = bt.dy, dz = bt.dz, r2 = bt.r2, hij = bt.hij;
      const __m512d r = _mm512_max_pd(_mm512_sqrt_pd(r2), _mm512_mul_pd(_mm512_set1_pd(1e-12), hij));
      const __m512d inv = _mm512_div_pd(one, _mm512_mul_pd(hij, r));  // one division for 1/h and 1/r
      const __m512d ih = _mm512_mul_pd(inv, r), ir = _mm512_mul_pd(inv, hij);
      const __m512d fk = cubic_f_q<D>(_mm512_mul_pd(r, ih), ih, _mm512_mul_pd(hij, ir));
      __m512d gvx, gvy, gvz, mj;
      load_rec8(VM, jj, gvx, gvy, gvz, mj);
      __m512d vr = _mm512_fmadd_pd(_mm512_sub_pd(vyi, gvy), dy, _mm512_mul_pd(_mm512_sub_pd(vxi, gvx), dx));
      if constexpr (D == 3) vr = _mm512_fmadd_pd(_mm512_sub_pd(vzi, gvz), dz, vr);
      const __m512d w = _mm512_mul_pd(fk, vr);
      drho = _mm512_mask3_fmadd_pd(mj, w, drho, m);
      unsigned sm = m & static_cast<__mmask8>(_mm512_cmplt_epu32_mask(bt.j16, vn));
      if (sm) {
        _mm512_store_pd(share, _mm512_mul_pd(mi, w));
        for (; sm; sm &= sm - 1) {
          const int l = __builtin_ctz(sm);
          DRHO[jj[l]] += share[l];
        }
      }
    }
    DRHO[i] += _mm512_reduce_add_pd(drho);
  }
}
#pragma GCC diagnostic pop

}  // namespace

/// Multi-resolution interface (docs/sph.md): the vectors a_i of the antisymmetric pair gradient
/// G_ij = grad_i W_ij - (a_i - a_j) W_ij (pairs with both ends in the interface band, i.e. the
/// particles with a neighbour of another h0; G_ij = grad_i W_ij for all other pairs) that make
/// sum_j V_j G_ij = 0 for every band particle. Jacobi iterations of
/// a_i = (Gamma_i + sum_j V_j W_ij a_j) / S_i, Gamma_i = sum_j V_j grad_i W_ij, S_i = sum_j V_j W_ij
/// (j != i, j in the band), warm-started from the previous step while the lists are unchanged.
/// Momentum, the FORM 1 matrix and the density rate all use G_ij, so the pair forces stay equal
/// and opposite and the density rate stays the pressure work's conjugate (energy conserved).
template <int D, class K>
void System::interface_solve() {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  const std::size_t ns = P.storage_size();
  const PairArrays arr = pair_arrays(P, I);
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
  const Real kappa2 = kappa_ * kappa_;
  const bool warm = aa_build_ == stats_.rebuilds && I.aa.size() == 3 * ns;
  if (!warm) I.aa.assign(3 * ns, 0);
  aa_build_ = stats_.rebuilds;
  I.gam.assign(static_cast<std::size_t>(3 * na), 0);
  I.mixed.assign(static_cast<std::size_t>(na), 0);
  const Real* const H0 = part_h0_.data();
  const std::int32_t* const PART = P.part.data();
  const std::uint8_t* const DRIVEN = P.driven.data();
  Real* const GS0 = I.gam.data();
  std::uint8_t* const MIX0 = I.mixed.data();
  // 1. The band: particles with a neighbour of another h0 within the support. Pairs of one h0
  // (nearly all) are passed over after one comparison.
  for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t b, std::uint32_t e) {
    const PairArrays a = arr;
    const Real *X = a.x, *H = a.h;
    const std::uint32_t *NB = a.nb, *NBB = a.nbb;
    const std::uint32_t n = a.n;
    std::uint8_t* const MIX = MIX0;
    for (std::uint32_t i = b; i < e; ++i) {
      const Real hi = H[i], h0i = H0[PART[i]];
      std::uint8_t mix = 0;
      for (std::uint32_t k = NBB[i]; k < NBB[i + 1]; ++k) {
        const std::uint32_t j = NB[k];
        // Bound (driven) particles never join the band.
        if (H0[PART[j]] == h0i || DRIVEN[i] || DRIVEN[j]) continue;
        const Real dx = X[3 * i] - X[3 * j], dy = X[3 * i + 1] - X[3 * j + 1];
        const Real dz = D == 3 ? X[3 * i + 2] - X[3 * j + 2] : 0;
        const Real r2 = dx * dx + dy * dy + dz * dz;
        const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
        if (r2 >= kappa2 * hij * hij) continue;
        mix = 1;
        if (j < n) MIX[j] = 1;
      }
      MIX[i] |= mix;
    }
  });
  I.band.clear();
  for (std::int64_t i = 0; i < na; ++i) if (MIX0[i]) I.band.push_back(static_cast<std::uint32_t>(i));
  I.inset.assign(ns, 0);
  for (std::int64_t i = 0; i < na; ++i) I.inset[static_cast<std::size_t>(i)] = MIX0[i] != 0;
  for (std::size_t gk = 0; gk < I.gsrc.size(); ++gk)
    I.inset[P.n + gk] = I.inset[static_cast<std::size_t>(I.gsrc[gk])];
  const std::uint8_t* const SF0 = I.inset.data();
  // 2. Gamma_i = sum_j V_j grad_i W_ij of the band particles (all their neighbours), and the
  // band-band pairs with W_ij for the sweeps. Rows outside the band only add their share to band
  // neighbours; the sums reaching a band particle come in the same order as over all pairs.
  I.band_pairs.resize(I.slab_begin.size() - 1);
  I.shepard.assign(static_cast<std::size_t>(na), 0);
  Real* const SH0 = I.shepard.data();
  for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t b, std::uint32_t e, std::uint32_t slab) {
    const PairArrays a = arr;
    const Real *X = a.x, *M = a.m, *RHO = a.rho, *H = a.h;
    const std::uint32_t *NB = a.nb, *NBB = a.nbb;
    const std::uint32_t n = a.n;
    const std::uint8_t* const SF = SF0;
    Real* const GS = GS0;
    Real* const SH = SH0;
    auto& bp = I.band_pairs[slab];
    bp.clear();
    for (std::uint32_t i = b; i < e; ++i) {
      const Real hi = H[i], voli = M[i] / RHO[i];
      const bool in = SF[i];
      Real gx = 0, gy = 0, gz = 0, sh = in ? voli * K::w(0, hi) : 0;
      const std::size_t first = bp.j.size();
      for (std::uint32_t k = NBB[i]; k < NBB[i + 1]; ++k) {
        const std::uint32_t j = NB[k];
        if (!in && (j >= n || !SF[j])) continue;
        const Real dx = X[3 * i] - X[3 * j], dy = X[3 * i + 1] - X[3 * j + 1];
        const Real dz = D == 3 ? X[3 * i + 2] - X[3 * j + 2] : 0;
        const Real r2 = dx * dx + dy * dy + dz * dz;
        const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
        if (r2 >= kappa2 * hij * hij) continue;
        const Real r = std::sqrt(r2);
        const Real fk = K::f_fast(r, 1 / hij);
        const Real wk = K::w(r, hij);
        if (in) {
          const Real vj = M[j] / RHO[j];
          gx += vj * fk * dx; gy += vj * fk * dy; gz += vj * fk * dz;
          sh += vj * wk;
        }
        if (j < n && SF[j]) {
          Real* g = GS + 3 * std::size_t(j);
          g[0] -= voli * fk * dx; g[1] -= voli * fk * dy; g[2] -= voli * fk * dz;
          SH[j] += voli * wk;
        }
        if (in && SF[j]) {
          bp.j.push_back(j);
          bp.w.push_back(wk);
        }
      }
      if (!in) continue;
      Real* g = GS + 3 * std::size_t(i);
      g[0] += gx; g[1] += gy; g[2] += gz;
      SH[i] += sh;
      if (bp.j.size() > first) {
        bp.row.push_back(i);
        bp.row_end.push_back(static_cast<std::uint32_t>(bp.j.size()));
      }
    }
  });
  // Particles leave the set where the solve has no well-posed solution; their pairs are dropped
  // from the lists, so they and their partners keep the plain gradient there:
  //  * a truncated support (free surface, splash, corner: sum_j V_j W_ij, self included, below
  //    interface_min_shepard), where the truncation is the surface condition;
  //  * a weak tie to the rest of the band (S_i = sum of V_j W_ij over its band pairs below
  //    interface_min_band_sum), where a_i = (...) / S_i has no bound; repeated, since a
  //    particle that leaves weakens its partners.
  auto drop_from_set = [&] {
    I.band.clear();
    for (std::int64_t i = 0; i < na; ++i) if (MIX0[i]) I.band.push_back(static_cast<std::uint32_t>(i));
    for (std::int64_t i = 0; i < na; ++i) I.inset[static_cast<std::size_t>(i)] = MIX0[i] != 0;
    for (std::size_t gk = 0; gk < I.gsrc.size(); ++gk)
      I.inset[P.n + gk] = I.inset[static_cast<std::size_t>(I.gsrc[gk])];
    for (auto& bp : I.band_pairs) {
      std::size_t out = 0, kk = 0, rows = 0;
      for (std::size_t r = 0; r < bp.row.size(); ++r) {
        const std::uint32_t i = bp.row[r];
        const std::size_t first = out;
        for (; kk < bp.row_end[r]; ++kk)
          if (SF0[i] && SF0[bp.j[kk]]) { bp.j[out] = bp.j[kk]; bp.w[out] = bp.w[kk]; ++out; }
        if (out > first) { bp.row[rows] = i; bp.row_end[rows] = static_cast<std::uint32_t>(out); ++rows; }
      }
      bp.row.resize(rows); bp.row_end.resize(rows); bp.j.resize(out); bp.w.resize(out);
    }
  };
  {
    bool dropped = false;
    for (std::int64_t i = 0; i < na; ++i)
      if (MIX0[i] && I.shepard[static_cast<std::size_t>(i)] < opt_.interface_min_shepard) { MIX0[i] = 0; dropped = true; }
    if (dropped) drop_from_set();
    for (int pass = 0; pass < 16 && !I.band.empty(); ++pass) {
      I.band_sum.assign(static_cast<std::size_t>(na), 0);
      Real* const BS = I.band_sum.data();
      const std::size_t nr = P.n;
      for (const auto& bp : I.band_pairs) {
        std::uint32_t kk = 0;
        for (std::size_t r = 0; r < bp.row.size(); ++r) {
          const std::uint32_t i = bp.row[r];
          const Real vi = P.mass[i] / P.rho[i];
          for (; kk < bp.row_end[r]; ++kk) {
            const std::uint32_t j = bp.j[kk];
            BS[i] += P.mass[j] / P.rho[j] * bp.w[kk];
            if (j < nr) BS[j] += vi * bp.w[kk];
          }
        }
      }
      dropped = false;
      for (const std::uint32_t i : I.band)
        if (BS[i] < opt_.interface_min_band_sum) { MIX0[i] = 0; dropped = true; }
      if (!dropped) break;
      drop_from_set();
    }
  }
  // Connected parts of the band (particles joined by band pairs; a ghost stands for its
  // source): the iteration's null space is one constant per part, so each part's mean is removed
  // on its own (a part left to drift, e.g. where two free blocks meet, grows step after step).
  {
    I.comp.assign(static_cast<std::size_t>(na), 0);
    std::uint32_t* const C = I.comp.data();
    for (const std::uint32_t i : I.band) C[i] = i;
    auto find = [C](std::uint32_t x) {
      while (C[x] != x) { C[x] = C[C[x]]; x = C[x]; }
      return x;
    };
    const std::size_t nr = P.n;
    for (const auto& bp : I.band_pairs) {
      std::uint32_t kk = 0;
      for (std::size_t r = 0; r < bp.row.size(); ++r)
        for (; kk < bp.row_end[r]; ++kk) {
          std::uint32_t j = bp.j[kk];
          if (j >= nr) j = static_cast<std::uint32_t>(I.gsrc[j - nr]);
          const std::uint32_t a = find(bp.row[r]), b = find(j);
          if (a != b) C[std::max(a, b)] = std::min(a, b);
        }
    }
    // component index per band particle, numbered in band order
    I.comp_of.assign(I.band.size(), 0);
    std::uint32_t ncomp = 0;
    for (std::size_t k = 0; k < I.band.size(); ++k) {
      const std::uint32_t i = I.band[k], root = find(i);
      if (root == i) I.comp_of[k] = ncomp++;
    }
    std::vector<std::uint32_t>& root_id = I.comp_root;
    root_id.assign(static_cast<std::size_t>(na), 0);
    for (std::size_t k = 0; k < I.band.size(); ++k)
      if (find(I.band[k]) == I.band[k]) root_id[I.band[k]] = I.comp_of[k];
    for (std::size_t k = 0; k < I.band.size(); ++k) I.comp_of[k] = root_id[find(I.band[k])];
    I.ncomp = ncomp;
  }
  // Particles that left the band keep a = 0.
  for (std::int64_t i = 0; i < na; ++i)
    if (!MIX0[i]) for (int d = 0; d < 3; ++d) I.aa[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(d)] = 0;
  // 3. Jacobi iterations over the band: a_i = (Gamma_i + sum_j V_j W_ij a_j) / sum_j V_j W_ij, both
  // sums over the pairs with both ends in the band (G_ij = grad_i W_ij for the others), so that
  // sum_j V_j G_ij = 0 in the band and nothing changes outside it.
  const int iters = warm ? opt_.interface_iterations : opt_.interface_iterations_cold;
  I.aa_new.assign(static_cast<std::size_t>(4 * na), 0);
  Real* const AA0 = I.aa.data();
  Real* const T0 = I.aa_new.data();
  const std::size_t n = P.n;
  const auto ng = static_cast<std::int64_t>(I.gsrc.size());
  // A band of a few thousand particles is swept on one thread (the same sums in the same order):
  // the parallel regions would cost more than the work.
  const bool par = I.band.size() > 8192;
  auto mirror = [&] {
#pragma omp parallel for schedule(static) if (par)
    for (std::int64_t gk = 0; gk < ng; ++gk) {
      const auto gi = n + static_cast<std::size_t>(gk);
      const auto src = static_cast<std::size_t>(I.gsrc[static_cast<std::size_t>(gk)]);
      const Mat3& R = I.map_r[static_cast<std::size_t>(I.gmap[static_cast<std::size_t>(gk)])];
      const Vec3 as(AA0[3 * src], AA0[3 * src + 1], AA0[3 * src + 2]);
      const Vec3 ag = R * as;
      for (int d = 0; d < 3; ++d) AA0[3 * gi + static_cast<std::size_t>(d)] = D == 2 && d == 2 ? 0 : ag[d];
    }
  };
  mirror();
  for (int it = 0; it < iters && !I.band.empty(); ++it) {
    for (const std::uint32_t i : I.band) for (int d = 0; d < 4; ++d) I.aa_new[4 * std::size_t(i) + std::size_t(d)] = 0;
    for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t, std::uint32_t, std::uint32_t slab) {
      const Real *M = arr.m, *RHO = arr.rho;
      const std::uint32_t nr = arr.n;
      const Real* const AA = AA0;
      Real* const T = T0;
      const auto& bp = I.band_pairs[slab];
      std::uint32_t k = 0;
      for (std::size_t r = 0; r < bp.row.size(); ++r) {
        const std::uint32_t i = bp.row[r];
        const Real voli = M[i] / RHO[i];
        Real tx = 0, ty = 0, tz = 0, ts = 0;
        for (; k < bp.row_end[r]; ++k) {
          const std::uint32_t j = bp.j[k];
          const Real wk = bp.w[k];
          const Real vj = M[j] / RHO[j] * wk;
          tx += vj * AA[3 * j]; ty += vj * AA[3 * j + 1]; tz += vj * AA[3 * j + 2]; ts += vj;
          if (j < nr) {
            const Real vi = voli * wk;
            T[4 * j] += vi * AA[3 * i]; T[4 * j + 1] += vi * AA[3 * i + 1]; T[4 * j + 2] += vi * AA[3 * i + 2];
            T[4 * j + 3] += vi;
          }
        }
        T[4 * i] += tx; T[4 * i + 1] += ty; T[4 * i + 2] += tz; T[4 * i + 3] += ts;
      }
    }, par);
    const auto nb = static_cast<std::int64_t>(I.band.size());
    const std::uint32_t* band = I.band.data();
#pragma omp parallel for schedule(static) if (par)
    for (std::int64_t k = 0; k < nb; ++k) {
      const std::size_t i = band[k];
      const Real* g = GS0 + 3 * i;
      const Real* t = T0 + 4 * i;
      for (int d = 0; d < D; ++d) AA0[3 * i + static_cast<std::size_t>(d)] = t[3] > 0 ? (g[d] + t[d]) / t[3] : 0;
      // guard: |a_i| h_i at most interface_max_ah (G_ij stays of the order of grad W)
      Real a2 = 0;
      for (int d = 0; d < D; ++d) a2 += AA0[3 * i + static_cast<std::size_t>(d)] * AA0[3 * i + static_cast<std::size_t>(d)];
      const Real amax = opt_.interface_max_ah / P.h[i];
      if (a2 > amax * amax) {
        const Real f = amax / std::sqrt(a2);
        for (int d = 0; d < D; ++d) AA0[3 * i + static_cast<std::size_t>(d)] *= f;
      }
    }
    // Only differences of a within a connected part act; each part's volume-weighted mean is
    // removed (the constants are the null space of the iteration).
    I.comp_sum.assign(4 * static_cast<std::size_t>(I.ncomp), 0);
    Real* const CS = I.comp_sum.data();
    for (std::int64_t k = 0; k < nb; ++k) {
      const std::size_t i = band[k];
      Real* c = CS + 4 * std::size_t(I.comp_of[static_cast<std::size_t>(k)]);
      const Real vi = P.mass[i] / P.rho[i];
      c[3] += vi;
      for (int d = 0; d < D; ++d) c[d] += vi * AA0[3 * i + static_cast<std::size_t>(d)];
    }
    for (std::int64_t k = 0; k < nb; ++k) {
      const Real* c = CS + 4 * std::size_t(I.comp_of[static_cast<std::size_t>(k)]);
      for (int d = 0; d < D; ++d) AA0[3 * band[k] + static_cast<std::size_t>(d)] -= c[d] / c[3];
    }
    mirror();
  }
}

/// Forces (eq. 3.35 with sigma = -p I, Monaghan viscosity) and viscous heating (eq. 3.36) over the
/// half lists: each pair is evaluated once and its equal and opposite shares go to both ends
/// (ghosts, j >= n, only act on i).
template <int D, class K, bool Renorm, bool Multi>
void System::interact_k() {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  const PairArrays arr = pair_arrays(P, I);
  Real* F = P.f.data()->data();
  Real* const DE0 = P.de.data();
  const Real* M0 = P.mass.data();
  const Real alpha = alpha_, beta = beta_, kappa2 = kappa_ * kappa_;
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
  // FORM = 1: renormalised gradient L_i grad W with L_i = [sum_j V_j (x_j - x_i) (x) grad_i W]^-1,
  // exact for linear fields; L_i is applied to the particle's summed acceleration, so the pair
  // terms go to raw sums first. Where the support is badly truncated (det < 0.5, free surface)
  // the plain gradient is kept.
  if constexpr (Multi) interface_solve<D, K>();
  Real* target = F;  // where the pair terms go: forces (FORM 0) or raw accelerations (FORM 1)
  if constexpr (Renorm) {
    I.ren_a.assign(static_cast<std::size_t>(6 * na), 0);
    I.ren_acc.assign(static_cast<std::size_t>(3 * na), 0);
    if constexpr (Multi) I.ren_c.assign(static_cast<std::size_t>(9 * na), 0);
    Real* const A0 = I.ren_a.data();
    Real* const C0 = Multi ? I.ren_c.data() : nullptr;
    const Real* const AA0 = Multi ? I.aa.data() : nullptr;
    const std::uint8_t* const SF0 = Multi ? I.inset.data() : nullptr;
    for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t b, std::uint32_t e) {
      const PairArrays a = arr;  // local copy: the pointers stay in registers
      const Real *X = a.x, *M = a.m, *RHO = a.rho, *H = a.h;
      const std::uint32_t *NB = a.nb, *NBB = a.nbb;
      const std::uint32_t n = a.n;
      Real* const A = A0;
      Real* const C = C0;
      const Real* const AA = AA0;
      const std::uint8_t* const SF = SF0;
      for (std::uint32_t i = b; i < e; ++i) {
        const Real xi = X[3 * i], yi = X[3 * i + 1], zi = X[3 * i + 2];
        const Real hi = H[i], voli = M[i] / RHO[i];
        Real a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
        for (std::uint32_t k = NBB[i]; k < NBB[i + 1]; ++k) {
          const std::uint32_t j = NB[k];
          const Real dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
          const Real dz = D == 3 ? zi - X[3 * j + 2] : 0;
          const Real r2 = dx * dx + dy * dy + dz * dz;
          const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
          if (r2 >= kappa2 * hij * hij) continue;
          const Real fk = K::f_fast(std::sqrt(r2), 1 / hij);
          const Real w = -M[j] / RHO[j] * fk;
          a00 += w * dx * dx; a01 += w * dx * dy; a11 += w * dy * dy;
          a02 += w * dx * dz; a12 += w * dy * dz; a22 += w * dz * dz;
          if (j < n) {
            Real* Aj = A + 6 * std::size_t(j);
            const Real wj = -voli * fk;
            Aj[0] += wj * dx * dx; Aj[1] += wj * dx * dy; Aj[2] += wj * dx * dz;
            Aj[3] += wj * dy * dy; Aj[4] += wj * dy * dz; Aj[5] += wj * dz * dz;
          }
          if (Multi && (SF[i] & SF[j])) {
            // Asymmetric part of sum_j V_j G_ij (x) (x_j - x_i): + V_j W_ij (a_i - a_j) (x) (x_i - x_j),
            // the same for j's row.
            const Real wk = K::w(std::sqrt(r2), hij);
            const Real da[3] = {AA[3 * i] - AA[3 * j], AA[3 * i + 1] - AA[3 * j + 1], AA[3 * i + 2] - AA[3 * j + 2]};
            const Real dd[3] = {dx, dy, dz};
            const Real vi = M[j] / RHO[j] * wk, vj = voli * wk;
            Real* Ci = C + 9 * std::size_t(i);
            for (int p = 0; p < D; ++p)
              for (int q = 0; q < D; ++q) Ci[3 * p + q] += vi * da[p] * dd[q];
            if (j < n) {
              Real* Cj = C + 9 * std::size_t(j);
              for (int p = 0; p < D; ++p)
                for (int q = 0; q < D; ++q) Cj[3 * p + q] += vj * da[p] * dd[q];
            }
          }
        }
        Real* Ai = A + 6 * std::size_t(i);
        Ai[0] += a00; Ai[1] += a01; Ai[2] += a02; Ai[3] += a11; Ai[4] += a12; Ai[5] += a22;
      }
    });
    target = I.ren_acc.data();
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < na; ++i) DE0[i] = 0;
  Real* const T0 = target;
  const Real* const AA0 = Multi ? I.aa.data() : nullptr;
  const std::uint8_t* const SF0 = Multi ? I.inset.data() : nullptr;
  if constexpr (!Renorm && std::is_same_v<K, kernels::sph::CubicBSpline<D>>) {
    if (use_simd512()) {
      const PairCoefs pc{alpha, beta, kappa2, pw_mean, pw_max};
      const std::size_t ns = P.storage_size();
      I.xh.resize(4 * ns);
      I.vm.resize(4 * ns);
      Real* const xh = I.xh.data();
      Real* const vm = I.vm.data();
      // Packed and cleared in two static loops, the active particles and then the rest, so that
      // each thread touches the records of the storage range whose slabs it runs (for_each_slab).
      I.acc.resize(4 * (P.n + 1));
      Real* const acc0 = I.acc.data();
      const std::size_t nacc = P.n + 1;
      auto pack = [&](std::size_t kk) {
        for (int d = 0; d < 3; ++d) { xh[4 * kk + d] = P.x[kk][d]; vm[4 * kk + d] = P.v[kk][d]; }
        xh[4 * kk + 3] = P.h[kk];
        vm[4 * kk + 3] = P.mass[kk];
        if (kk < nacc)
          for (int d = 0; d < 4; ++d) acc0[4 * kk + d] = 0;
      };
#pragma omp parallel for schedule(static)
      for (std::int64_t k = 0; k < na; ++k) pack(static_cast<std::size_t>(k));
#pragma omp parallel for schedule(static)
      for (std::int64_t k = na; k < static_cast<std::int64_t>(std::max(ns, nacc)); ++k) {
        const auto kk = static_cast<std::size_t>(k);
        if (kk < ns) pack(kk);
        else for (int d = 0; d < 4; ++d) acc0[4 * kk + d] = 0;
      }
      PairArrays packed = arr;
      packed.xh = xh;
      packed.vm = vm;
      packed.acc = I.acc.data();
      for_each_slab(I.slab_begin, I.colour,
                    [&](std::uint32_t b, std::uint32_t e) { force_rows_simd<D>(packed, T0, DE0, b, e, pc); });
      const Real* acc = I.acc.data();
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < na; ++i) {
        for (int d = 0; d < D; ++d) T0[3 * i + d] += acc[4 * i + d];
        DE0[i] += acc[4 * i + 3];
      }
      if constexpr (Multi)
        for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t, std::uint32_t, std::uint32_t slab) {
          band_force_rows<D>(arr, AA0, I.band_pairs[slab], T0);
        });
      return;
    }
  }
  for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t b, std::uint32_t e) {
    const PairArrays a = arr;  // local copy: the pointers stay in registers
    const Real *X = a.x, *V = a.v, *M = a.m, *RHO = a.rho, *PR = a.p, *C = a.c, *H = a.h;
    const std::uint32_t *NB = a.nb, *NBB = a.nbb;
    const std::uint32_t n = a.n;
    Real* const T = T0;
    Real* const DE = DE0;
    const Real* const AA = AA0;
    const std::uint8_t* const SF = SF0;
    (void)AA; (void)SF;
    for (std::uint32_t i = b; i < e; ++i) {
      const Real xi = X[3 * i], yi = X[3 * i + 1], zi = X[3 * i + 2];
      const Real vxi = V[3 * i], vyi = V[3 * i + 1], vzi = V[3 * i + 2];
      const Real hi = H[i], rhoi = RHO[i], pi = PR[i], ci = C[i], mi = M[i];
      const Real inv_rhoi = 1 / rhoi;
      Real de = 0, ax = 0, ay = 0, az = 0;
      const Real aix = Multi ? AA[3 * i] : 0, aiy = Multi ? AA[3 * i + 1] : 0, aiz = Multi ? AA[3 * i + 2] : 0;
      // Pairs of the list (support + skin) beyond the support are skipped.
      for (std::uint32_t k = NBB[i]; k < NBB[i + 1]; ++k) {
        const std::uint32_t j = NB[k];
        const Real dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
        const Real dz = D == 3 ? zi - X[3 * j + 2] : 0;
        const Real r2 = dx * dx + dy * dy + dz * dz;
        const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
        if (r2 >= kappa2 * hij * hij) continue;
        const Real rhoj = RHO[j];
        // One division for the four reciprocals 1/h, 1/rho_j, 1/(viscosity denominator), 1/r.
        const Real r = std::max(std::sqrt(r2), Real(1e-12) * hij);
        const Real ca = hij, cb = rhoj, cc = (r2 + 0.01 * hij * hij) * (rhoi + rhoj), cd = r;
        const Real ab = ca * cb, cdp = cc * cd;
        const Real inv = 1 / (ab * cdp);
        const Real ih = inv * cb * cdp, inv_rhoj = inv * ca * cdp, inv_cc = inv * ab * cd, ir = inv * ab * cc;
        const Real fk = K::f_q(r * ih, ih, hij * ir);
        const Real coef_p = (pi + PR[j]) * inv_rhoi * inv_rhoj;  // eq. 3.35 with sigma = -p I
        const Real vr = (vxi - V[3 * j]) * dx + (vyi - V[3 * j + 1]) * dy + (D == 3 ? (vzi - V[3 * j + 2]) * dz : 0);
        // Monaghan viscosity (approaching pairs only), alpha = Q2 (linear), beta = Q1 (quadratic).
        const Real vr_neg = vr < 0 ? vr : 0;
        // mu_ij = h v.r / E, E = r^2 + 0.01 h^2; Pi = (-alpha cbar mu_ij + beta mu_ij^2) / rhobar with
        // inv_cc = 1 / (E (rho_i + rho_j)) and 1/E = inv_cc (rho_i + rho_j).
        const Real mu = hij * vr_neg;
        const Real visc = inv_cc * (-alpha * (ci + C[j]) * mu + 2 * beta * mu * mu * inv_cc * (rhoi + rhoj));
        // Symmetric pair terms (no masses): a_i -= m_j g dx, a_j += m_i g dx; de_i += m_j q, de_j += m_i q.
        const Real g = fk * (coef_p + visc);
        const Real q = 0.5 * fk * visc * vr;
        const Real mj = M[j];
        de += mj * q;
        const Real sa = mj * g;
        ax -= sa * dx; ay -= sa * dy; az -= sa * dz;
        // Interface: the pressure term uses G_ij = grad_i W_ij - (a_i - a_j) W_ij (antisymmetric).
        Real cx = 0, cy = 0, cz = 0;
        if (Multi && (SF[i] & SF[j])) {
          const Real pw = coef_p * K::w(r, hij);
          cx = pw * (aix - AA[3 * j]); cy = pw * (aiy - AA[3 * j + 1]); cz = pw * (aiz - AA[3 * j + 2]);
          ax += mj * cx; ay += mj * cy; az += mj * cz;
        }
        if (j < n) {
          const Real sb = Renorm ? mi * g : mi * mj * g;
          if constexpr (Multi) {
            const Real sc = Renorm ? mi : mi * mj;
            T[3 * j] += sb * dx - sc * cx; T[3 * j + 1] += sb * dy - sc * cy;
            if constexpr (D == 3) T[3 * j + 2] += sb * dz - sc * cz;
          } else {
            T[3 * j] += sb * dx; T[3 * j + 1] += sb * dy;
            if constexpr (D == 3) T[3 * j + 2] += sb * dz;
          }
          DE[j] += mi * q;
        }
        (void)cz;
      }
      const Real s = Renorm ? Real(1) : mi;
      T[3 * i] += s * ax; T[3 * i + 1] += s * ay;
      if constexpr (D == 3) T[3 * i + 2] += s * az;
      DE[i] += de;
      (void)aix; (void)aiy; (void)aiz;
    }
  });
  if constexpr (Renorm) {
    const Real* A = I.ren_a.data();
    const Real* ACC = I.ren_acc.data();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < na; ++i) {
      const Real* Ai = A + 6 * i;
      Eigen::Matrix<Real, D, D> Am;
      if constexpr (D == 2) Am << Ai[0], Ai[1], Ai[1], Ai[3];
      else Am << Ai[0], Ai[1], Ai[2], Ai[1], Ai[3], Ai[4], Ai[2], Ai[4], Ai[5];
      if constexpr (Multi) {
        const Real* Ci = I.ren_c.data() + 9 * i;
        for (int p = 0; p < D; ++p)
          for (int q = 0; q < D; ++q) Am(p, q) += Ci[3 * p + q];
      }
      Eigen::Matrix<Real, D, 1> a;
      if constexpr (D == 2) a << ACC[3 * i], ACC[3 * i + 1]; else a << ACC[3 * i], ACC[3 * i + 1], ACC[3 * i + 2];
      if (Am.determinant() > 0.5) a = Am.inverse() * a;
      const Real mi = M0[i];
      for (int d = 0; d < D; ++d) F[3 * i + d] += mi * a[d];
    }
  }
}

/// Density rate (eq. 3.34) from the updated velocities v^{n+1/2} at x^n (LS-DYNA's order: strain
/// rates from the new velocities), over the half lists like interact_k. The pressure work of
/// eq. 3.36 follows from it in update_d (trapezoidal rule, per particle).
template <int D, class K, bool Multi>
void System::density_k() {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  const PairArrays arr = pair_arrays(P, I);
  Real* const DRHO0 = P.drho.data();
  const Real pw_mean = pair_max_ ? 0.0 : 0.5, pw_max = pair_max_ ? 1.0 : 0.0;
  const Real kappa2 = kappa_ * kappa_;
  const Real* const AA0 = Multi ? I.aa.data() : nullptr;
  const std::uint8_t* const SF0 = Multi ? I.inset.data() : nullptr;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < na; ++i) DRHO0[i] = 0;
  if constexpr (std::is_same_v<K, kernels::sph::CubicBSpline<D>>) {
    if (use_simd512() && I.xh.size() == 4 * P.storage_size()) {
      // x, h, m as packed by the forces pass of this step; v is v^{n+1/2} now.
      const PairCoefs pc{0, 0, kappa2, pw_mean, pw_max};
      const std::size_t ns = P.storage_size();
      Real* const vm = I.vm.data();
      // Active particles, then the rest, as in the forces pass (same thread per record).
#pragma omp parallel for schedule(static)
      for (std::int64_t k = 0; k < na; ++k)
        for (int d = 0; d < 3; ++d) vm[4 * std::size_t(k) + d] = P.v[std::size_t(k)][d];
#pragma omp parallel for schedule(static)
      for (std::int64_t k = na; k < static_cast<std::int64_t>(ns); ++k)
        for (int d = 0; d < 3; ++d) vm[4 * std::size_t(k) + d] = P.v[std::size_t(k)][d];
      PairArrays packed = arr;
      packed.xh = I.xh.data();
      packed.vm = vm;
      for_each_slab(I.slab_begin, I.colour,
                    [&](std::uint32_t b, std::uint32_t e) { density_rows_simd<D>(packed, DRHO0, b, e, pc); });
      if constexpr (Multi)
        for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t b, std::uint32_t e) {
          band_density_rows<D, K>(arr, AA0, SF0, DRHO0, b, e, kappa2, pw_mean, pw_max);
        });
      return;
    }
  }
  for_each_slab(I.slab_begin, I.colour, [&](std::uint32_t b, std::uint32_t e) {
    const PairArrays a = arr;  // local copy: the pointers stay in registers
    const Real *X = a.x, *V = a.v, *M = a.m, *H = a.h;
    const std::uint32_t *NB = a.nb, *NBB = a.nbb;
    const std::uint32_t n = a.n;
    Real* const DRHO = DRHO0;
    const Real* const AA = AA0;
    const std::uint8_t* const SF = SF0;
    (void)AA; (void)SF;
    for (std::uint32_t i = b; i < e; ++i) {
      const Real xi = X[3 * i], yi = X[3 * i + 1], zi = X[3 * i + 2];
      const Real vxi = V[3 * i], vyi = V[3 * i + 1], vzi = V[3 * i + 2];
      const Real hi = H[i], mi = M[i];
      Real drho = 0;
      for (std::uint32_t k = NBB[i]; k < NBB[i + 1]; ++k) {
        const std::uint32_t j = NB[k];
        const Real dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
        const Real dz = D == 3 ? zi - X[3 * j + 2] : 0;
        const Real r2 = dx * dx + dy * dy + dz * dz;
        const Real hij = pw_mean * (hi + H[j]) + pw_max * std::max(hi, H[j]);
        if (r2 >= kappa2 * hij * hij) continue;
        const Real r = std::max(std::sqrt(r2), Real(1e-12) * hij);
        const Real inv = 1 / (hij * r);  // one division for 1/h and 1/r
        const Real ih = inv * r, ir = inv * hij;
        const Real fk = K::f_q(r * ih, ih, hij * ir);
        const Real vr = (vxi - V[3 * j]) * dx + (vyi - V[3 * j + 1]) * dy + (D == 3 ? (vzi - V[3 * j + 2]) * dz : 0);
        // Symmetric pair terms: drho_i += m_j w, drho_j += m_i w.
        Real w = fk * vr;
        if (Multi && (SF[i] & SF[j])) {  // v_ij . G_ij, G_ij = grad_i W_ij - (a_i - a_j) W_ij
          Real dav = 0;
          for (int d = 0; d < D; ++d) dav += (AA[3 * i + d] - AA[3 * j + d]) * (V[3 * i + d] - V[3 * j + d]);
          w -= K::w(r, hij) * dav;
        }
        drho += M[j] * w;
        if (j < n) DRHO[j] += mi * w;
      }
      DRHO[i] += drho;
    }
  });
}

template <int D, class K>
void System::interact_r() {
  // The multi-resolution instantiation only where the scene has CONT = 0 parts of different h0.
  if (multires_) renorm_ ? interact_k<D, K, true, true>() : interact_k<D, K, false, true>();
  else renorm_ ? interact_k<D, K, true, false>() : interact_k<D, K, false, false>();
}

template <int D>
void System::interact_d() {
  switch (kernel_) {
    case 1: interact_r<D, kernels::sph::QuinticSpline<D>>(); break;
    case 4: interact_r<D, kernels::sph::WendlandC2<D>>(); break;
    default: interact_r<D, kernels::sph::CubicBSpline<D>>(); break;
  }
}

void System::interact() {
  if (dim_ == 2) interact_d<2>(); else interact_d<3>();
  if (stress_) stress_->forces(*this, *ps_);  // deviatoric tensor force (sph/stress.cpp)
}

template <int D>
void System::density_d() {
  switch (kernel_) {
    case 1: multires_ ? density_k<D, kernels::sph::QuinticSpline<D>, true>() : density_k<D, kernels::sph::QuinticSpline<D>, false>(); break;
    case 4: multires_ ? density_k<D, kernels::sph::WendlandC2<D>, true>() : density_k<D, kernels::sph::WendlandC2<D>, false>(); break;
    default: multires_ ? density_k<D, kernels::sph::CubicBSpline<D>, true>() : density_k<D, kernels::sph::CubicBSpline<D>, false>(); break;
  }
}

// ---------------------------------------------------------------------------------------------
// Update
// ---------------------------------------------------------------------------------------------

template <int D>
void System::update_d(Real dt_v, Real dt_x, const Vec3& g, Real time, std::int64_t cycle) {
  auto& P = *ps_;
  auto& I = *impl_;
  const auto na = static_cast<std::int64_t>(P.n_active);
  if (time > control_death_) return;  // *CONTROL_SPH DT: SPH stops
  const Real maxv = maxv_;
  const std::uint8_t* driven = P.driven.data();  // driven particles: moved by their own stage
  // 1. v^{n+1/2} = v^{n-1/2} + (f/m + g) dt (MAXV < 0 clips the speed), and the work of g over
  // the step, m g . (v^{n-1/2} + v^{n+1/2}) / 2 dt, summed in fixed blocks (the same sum for any
  // thread count).
  constexpr std::int64_t kBlock = 4096;
  const std::int64_t nblk = (na + kBlock - 1) / kBlock;
  I.work_blocks.assign(static_cast<std::size_t>(nblk), 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < nblk; ++b) {
    Real w = 0;
    for (std::int64_t i = b * kBlock; i < std::min(na, (b + 1) * kBlock); ++i) {
      const auto ii = static_cast<std::size_t>(i);
      if (driven[ii]) continue;
      const Vec3 v0 = P.v[ii];
      Vec3 v = v0;
      const Real im = 1 / P.mass[ii];
      for (int d = 0; d < D; ++d) v[d] += (P.f[ii][d] * im + g[d]) * dt_v;
      if (maxv < 0) {
        const Real sp2 = v.squaredNorm();
        if (sp2 > maxv * maxv) v *= -maxv / std::sqrt(sp2);
      }
      P.v[ii] = v;
      Real gv = 0;
      for (int d = 0; d < D; ++d) gv += g[d] * (v0[d] + v[d]);
      w += P.mass[ii] * gv;
    }
    I.work_blocks[static_cast<std::size_t>(b)] = w;
  }
  for (const Real w : I.work_blocks) body_work_ += 0.5 * dt_v * w;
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
  if (stress_) stress_->rates(*this, P, dt_x);  // velocity gradient, stress, deviatoric work
  // 3. x, rho, e, h, p, c; walls; deactivation.
  const model::Box* box = nullptr;
  if (box_ >= 0 && box_ < static_cast<Index>(m_.boxes.size())) box = &m_.boxes[static_cast<std::size_t>(box_)];
  Real vmax2 = 0, dhmax = 0;
  std::int64_t deact = 0, corrections = 0;
  const PartParams* parts = parts_.data();
  const SymmetryPlane* planes = planes_.data();
  const int npl = static_cast<int>(planes_.size());
  // Largest Mach^2 per part and thread, ties to the lowest storage index (static schedule:
  // each thread's indices ascend), merged below in thread order: the same for any thread count.
  const std::size_t np = parts_.size();
  const std::size_t mstride = np + 4;  // 16-byte entries: threads a cache line apart
  const auto nthreads = static_cast<std::size_t>(omp_get_max_threads());
  I.mach_cand.assign(nthreads * mstride, Impl::MachCand{-1, 0});
  Impl::MachCand* const mach_cand = I.mach_cand.data();
#pragma omp parallel reduction(max : vmax2, dhmax) reduction(+ : deact, corrections)
  {
  Impl::MachCand* const mc = mach_cand + static_cast<std::size_t>(omp_get_thread_num()) * mstride;
#pragma omp for schedule(static) nowait
  for (std::int64_t i = 0; i < na; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    if (driven[ii]) continue;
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
    // Pressure work of the particle's own volume change with the trapezoidal rule, implicit in
    // the energy-dependent EOS term (the closed form the MAT_NULL solids use): summed over the
    // particles it equals the pair form of eq. 3.36, without its first-order drift in time.
    // P.de holds the viscous heating only.
    const Real rho0e = pp.eos.rho0;
    const auto eu = pp.eos.update_energy(P.rho[ii], rho, rho0e * P.e[ii], P.p[ii],
                                         rho0e * P.de[ii] * dt_x, pp.null.pc);
    const Real e = eu.e / rho0e;
    // Eq. 4.5 with LS-DYNA's 1/d: dh/dt = (1/d) h div v, div v = -(1/rho) drho/dt; eq. 4.6 bounds.
    const Real hdot = -P.h[ii] * P.drho[ii] / (D * P.rho[ii]);
    const Real h = std::clamp(P.h[ii] + hdot * dt_x, pp.hmin, pp.hmax);
    dhmax = std::max(dhmax, h - P.h[ii]);
    P.rho[ii] = rho;
    P.e[ii] = e;
    P.h[ii] = h;
    P.p[ii] = kernels::material::null_pressure(pp.null, eu.p);
    P.c[ii] = std::sqrt(pp.eos.sound_speed2(rho, e));
    bool kill = maxv > 0 && sp2 > maxv * maxv;
    if (time + dt_x > pp.death) kill = true;
    if (box)
      for (int d = 0; d < D; ++d) if (x[d] < box->min[d] || x[d] > box->max[d]) kill = true;
    if (kill) { P.active[ii] = state::kParticleInactive; ++deact; }
    vmax2 = std::max(vmax2, sp2);
    const Real m2 = sp2 * pp.inv_c0_sq;
    Impl::MachCand& cand = mc[P.part[ii]];
    if (m2 > cand.m2) cand = {m2, ii};
  }
  }
  if (mach_.size() != np) mach_.assign(np, MachRecord{});
  for (std::size_t pi = 0; pi < np; ++pi) {
    Impl::MachCand best{-1, 0};
    for (std::size_t t = 0; t < nthreads; ++t) {
      const Impl::MachCand& c = mach_cand[t * mstride + pi];
      if (c.m2 > best.m2 || (c.m2 == best.m2 && c.m2 >= 0 && c.k < best.k)) best = c;
    }
    if (best.m2 < 0) continue;  // no free particle of this part was updated
    MachRecord& r = mach_[pi];
    const Real mach = std::sqrt(best.m2);
    if (r.cycle < 0 || mach > r.mach)
      r = {mach, P.v[best.k].norm(), P.id[best.k], time, cycle};
  }
  drift_ += std::sqrt(vmax2) * dt_x;
  h_growth_ += dhmax;
  stats_.wall_corrections += corrections;
  if (stress_) deact += stress_->post_update(P);  // IEROD
  if (deact) { stats_.deactivated += deact; need_rebuild_ = true; }
}

void System::update(Real dt_v, Real dt_x, const Vec3& g, Real time, std::int64_t cycle) {
  g_ = g;
  if (dim_ == 2) g_[2] = 0;
  if (dim_ == 2) update_d<2>(dt_v, dt_x, g, time, cycle); else update_d<3>(dt_v, dt_x, g, time, cycle);
}

Real System::stable_dt(Id* id) const {
  const auto& P = *ps_;
  Real best = kInfinity;
  std::size_t arg = 0;
  // The smallest bound, ties to the lowest storage index: the same answer for any thread count.
  const auto na = static_cast<std::int64_t>(P.n_active);
#pragma omp parallel if (na > 16384)
  {
    Real b = kInfinity;
    std::size_t a = 0;
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < na; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Real dt = P.h[k] / (P.c[k] + P.v[k].norm());
      if (dt < b) { b = dt; a = k; }
    }
#pragma omp critical(pontoon_sph_stable_dt)
    if (b < best || (b == best && a < arg)) { best = b; arg = a; }
  }
  if (stress_) {  // MU: the viscous diffusion bound
    std::size_t k = 0;
    const Real dv = stress_->viscous_dt(P, &k);
    if (dv < best) { best = dv; arg = k; }
  }
  if (id && P.n_active) *id = P.id[arg];
  return best;
}

PairView System::pair_view() const {
  const auto& I = *impl_;
  PairView v;
  v.nb = I.nb.data();
  v.nb_begin = I.nb_begin.data();
  v.slab_begin = &I.slab_begin;
  v.colour = I.colour;
  v.gsrc = I.gsrc.data();
  v.gmap = I.gmap.data();
  v.map_r = I.map_r.data();
  v.ghosts = I.gsrc.size();
  v.kernel = kernel_;
  v.kappa = kappa_;
  v.pair_max = pair_max_;
  v.renorm = renorm_;
  v.ren_a = renorm_ && I.ren_a.size() == 6 * ps_->n_active ? I.ren_a.data() : nullptr;
  return v;
}

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------

Real System::kinetic_energy() const {
  const auto& P = *ps_;
  Real ke = 0;
  for (std::size_t k = 0; k < P.n; ++k)
    if (!P.driven[k]) ke += 0.5 * P.mass[k] * P.v[k].squaredNorm();
  return ke;
}
Real System::internal_energy() const {
  const auto& P = *ps_;
  Real ie = 0;
  for (std::size_t k = 0; k < P.n; ++k)
    if (!P.driven[k]) ie += P.mass[k] * P.e[k];
  return ie;
}
void System::part_energies(std::vector<Real>& internal, std::vector<Real>& kinetic, Real* mass,
                           Vec3* momentum) const {
  const auto& P = *ps_;
  const std::size_t np = parts_.size();
  const std::size_t stride = 2 * np + 4;  // per block: internal and kinetic per part, mass, momentum
  internal.assign(np, 0);
  kinetic.assign(np, 0);
  // Summed in fixed blocks of 4096 particles, the blocks in order: the same sums for any thread
  // count (called every cycle for the energy balance, so not left on one thread).
  constexpr std::int64_t kBlock = 4096;
  const auto n = static_cast<std::int64_t>(P.n);
  const std::int64_t nblk = (n + kBlock - 1) / kBlock;
  std::vector<Real> part(static_cast<std::size_t>(nblk) * stride, 0);
#pragma omp parallel for schedule(static) if (nblk > 4)
  for (std::int64_t b = 0; b < nblk; ++b) {
    Real* ie = part.data() + static_cast<std::size_t>(b) * stride;
    Real* ke = ie + np;
    Real* mm = ke + np;  // mass, momentum x, y, z
    for (std::int64_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (P.driven[k]) continue;  // counted by the parent solids
      const auto pi = static_cast<std::size_t>(P.part[k]);
      ie[pi] += P.mass[k] * P.e[k];
      ke[pi] += 0.5 * P.mass[k] * P.v[k].squaredNorm();
      mm[0] += P.mass[k];
      for (int d = 0; d < 3; ++d) mm[1 + d] += P.mass[k] * P.v[k][d];
    }
  }
  Real m = 0;
  Vec3 mom = Vec3::Zero();
  for (std::int64_t b = 0; b < nblk; ++b) {
    const Real* blk = part.data() + static_cast<std::size_t>(b) * stride;
    for (std::size_t p = 0; p < np; ++p) {
      internal[p] += blk[p];
      kinetic[p] += blk[np + p];
    }
    m += blk[2 * np];
    for (int d = 0; d < 3; ++d) mom[d] += blk[2 * np + 1 + static_cast<std::size_t>(d)];
  }
  if (mass) *mass = m;
  if (momentum) *momentum = mom;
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
  if (stress_) stress_->contribute_frame(P, b);  // "stress" (6), "plastic_strain"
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
    s.stress = stress_ ? stress_->stress(P.orig[k]) : Voigt6::Zero();
    s.stress.head<3>().array() -= P.p[k];
    s.v = P.v[k];
    s.neighbours = neighbour_count(k);
    h.sph.push_back(s);
  }
}

std::string System::health() const {
  const auto& P = *ps_;
  // Checked every cycle: in parallel, reporting the first bad particle in storage order.
  const auto na = static_cast<std::int64_t>(P.n_active);
  std::int64_t bad = na;
#pragma omp parallel for schedule(static) reduction(min : bad) if (na > 16384)
  for (std::int64_t i = 0; i < na; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!std::isfinite(P.rho[k]) || !std::isfinite(P.x[k].squaredNorm()) || !(P.rho[k] > 0)) bad = std::min(bad, i);
  }
  if (bad == na) return {};
  const auto k = static_cast<std::size_t>(bad);
  return fmt::format("SPH particle {} (part {}): non-finite or non-positive state (rho = {})", P.id[k],
                     m_.parts[static_cast<std::size_t>(P.part[k])].id, P.rho[k]);
}

int System::neighbour_count(std::size_t k) const { return static_cast<int>(neighbour_list(k).size()); }

std::vector<std::int32_t> System::neighbour_list(std::size_t k) const {
  const auto& I = *impl_;
  if (k + 1 >= I.nb_begin.size()) return {};
  const std::size_t na = I.nb_begin.size() - 1;
  if (I.rev_begin.size() != na + 1) {  // reverse of the half lists (real j < na), once per build
    I.rev_begin.assign(na + 1, 0);
    for (std::size_t a = 0; a < I.nb_begin[na]; ++a)
      if (I.nb[a] < na) I.rev_begin[I.nb[a] + 1]++;
    for (std::size_t i = 0; i < na; ++i) I.rev_begin[i + 1] += I.rev_begin[i];
    I.rev.resize(I.rev_begin[na]);
    std::vector<std::uint32_t> fill(I.rev_begin.begin(), I.rev_begin.end() - 1);
    for (std::size_t i = 0; i < na; ++i)
      for (auto a = I.nb_begin[i]; a < I.nb_begin[i + 1]; ++a)
        if (I.nb[a] < na) I.rev[fill[I.nb[a]]++] = static_cast<std::uint32_t>(i);
  }
  // Only those within the true support (the stored list includes the skin).
  const auto& P = *ps_;
  std::vector<std::int32_t> out;
  auto add = [&](std::size_t j) {
    const Real rs = kappa_ * (pair_max_ ? std::max(P.h[k], P.h[j]) : 0.5 * (P.h[k] + P.h[j]));
    if ((P.x[k] - P.x[j]).squaredNorm() < rs * rs) out.push_back(static_cast<std::int32_t>(j));
  };
  for (auto a = I.rev_begin[k]; a < I.rev_begin[k + 1]; ++a) add(I.rev[a]);
  for (auto a = I.nb_begin[k]; a < I.nb_begin[k + 1]; ++a) add(I.nb[a]);
  return out;
}

std::size_t System::bytes() const {
  const auto& I = *impl_;
  std::size_t b = ps_->bytes();
  b += I.nb.capacity() * sizeof(std::uint32_t) + I.nb_begin.capacity() * 4 + I.key.capacity() * 8;
  b += I.real_cells.bytes() + I.ghost_cells.bytes() + I.gsrc.capacity() * 4 + I.gmap.capacity() * 4;
  b += (I.slab_begin.capacity() + I.colour[0].capacity() + I.colour[1].capacity()) * 4;
  b += (I.ren_a.capacity() + I.ren_acc.capacity() + I.xh.capacity() + I.vm.capacity() + I.acc.capacity()) * sizeof(Real);
  b += (I.rev.capacity() + I.rev_begin.capacity()) * 4;  // only after neighbour_list() calls
  b += (I.gam.capacity() + I.aa.capacity() + I.aa_new.capacity() + I.ren_c.capacity()) * sizeof(Real);
  b += I.band.capacity() * 4 + I.mixed.capacity() + I.inset.capacity();  // multi-resolution only
  for (const auto& bp : I.band_pairs)
    b += (bp.row.capacity() + bp.row_end.capacity() + bp.j.capacity()) * 4 + bp.w.capacity() * sizeof(Real);
  b += (I.shepard.capacity() + I.band_sum.capacity() + I.comp_sum.capacity() + I.work_blocks.capacity()) * sizeof(Real) +
       (I.comp.capacity() + I.comp_of.capacity() + I.comp_root.capacity()) * 4;
  return b;
}

}  // namespace pontoon::sph
