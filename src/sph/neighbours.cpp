// SPDX-License-Identifier: MIT
/// @file
/// @brief SPH neighbour search: cell-sorted storage, half lists with a Verlet skin, slabs and their
/// colours, symmetry-plane ghosts; the neighbour queries of tests and tools.
#include "sph/system_impl.hpp"

#include <numeric>
#include <parallel/algorithm>

#include "model/model.hpp"

namespace pontoon::sph {

using namespace detail;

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
  // Multi-rate stepping in a scene of several h0 pins the particles listed by the interface band
  // at level 0: a shorter skin there (Options::skin_fraction_multirate).
  skin_ = (lmax_ > 0 && multires_ ? opt_.skin_fraction_multirate : opt_.skin_fraction) * kappa_ * hmax;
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
  const PairHRule ph = PairHRule::of(pair_max_);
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
            const Real hij = ph(hi, H[jj]);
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
  mr_pre_step();  // multi-rate: levels at a sync, row order after a build, the due level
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
    const Real rs = kappa_ * PairHRule::of(pair_max_)(P.h[k], P.h[j]);
    if ((P.x[k] - P.x[j]).squaredNorm() < rs * rs) out.push_back(static_cast<std::int32_t>(j));
  };
  for (auto a = I.rev_begin[k]; a < I.rev_begin[k + 1]; ++a) add(I.rev[a]);
  for (auto a = I.nb_begin[k]; a < I.nb_begin[k + 1]; ++a) add(I.nb[a]);
  return out;
}

}  // namespace pontoon::sph
