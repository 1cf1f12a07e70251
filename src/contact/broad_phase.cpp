// SPDX-License-Identifier: MIT
/// @file
/// @brief Construction of the sort-based segment grid.
#include "contact/broad_phase.hpp"

#include "core/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace pontoon::contact {

void SegmentGrid::build(const std::vector<Aabb>& boxes, bool two_d) {
  two_d_ = two_d;
  boxes_ = boxes;
  keys_.clear();
  box_.clear();
  all_ = Aabb{};
  if (boxes.empty()) return;
  const int nd = two_d ? 2 : 3;
  Real mean = 0;
  for (const auto& b : boxes) {
    all_.add(b.lo);
    all_.add(b.hi);
    Real ext = 0;
    for (int d = 0; d < nd; ++d) ext = std::max(ext, b.hi[d] - b.lo[d]);
    mean += ext;
  }
  mean /= static_cast<Real>(boxes.size());
  Real span = 0;
  for (int d = 0; d < nd; ++d) span = std::max(span, all_.hi[d] - all_.lo[d]);
  // A non-finite position (a blown-up node or particle) would make the cell doubling below run
  // for ever: stop with a diagnosis instead (the engine keeps the last good state written).
  if (!std::isfinite(span) || !std::isfinite(mean))
    throw Error("contact search: a segment or a tracked particle has a non-finite position");
  cell_ = mean > 0 ? mean : (span > 0 ? span : Real(1));
  const std::size_t budget = 8 * boxes.size() + 1024;
  for (;;) {
    bool ok = true;
    long double cells = 1;
    for (int d = 0; d < 3; ++d) {
      n_[d] = d < nd ? static_cast<std::int64_t>(std::floor((all_.hi[d] - all_.lo[d]) / cell_)) + 1 : 1;
      cells *= static_cast<long double>(n_[d]);
    }
    if (cells > 4.0e18L) ok = false;
    std::size_t total = 0;
    if (ok)
      for (const auto& b : boxes) {
        std::size_t c = 1;
        for (int d = 0; d < nd; ++d)
          c *= static_cast<std::size_t>(cell_coord(b.hi[d], d) - cell_coord(b.lo[d], d) + 1);
        total += c;
        if (total > budget) { ok = false; break; }
      }
    if (ok) break;
    cell_ *= 2;
  }
  std::vector<std::pair<std::uint64_t, std::int32_t>> entries;
  for (std::size_t s = 0; s < boxes.size(); ++s) {
    const auto& b = boxes[s];
    const std::int64_t i0 = cell_coord(b.lo[0], 0), i1 = cell_coord(b.hi[0], 0);
    const std::int64_t j0 = cell_coord(b.lo[1], 1), j1 = cell_coord(b.hi[1], 1);
    const std::int64_t k0 = two_d ? 0 : cell_coord(b.lo[2], 2), k1 = two_d ? 0 : cell_coord(b.hi[2], 2);
    for (std::int64_t k = k0; k <= k1; ++k)
      for (std::int64_t j = j0; j <= j1; ++j)
        for (std::int64_t i = i0; i <= i1; ++i)
          entries.emplace_back(static_cast<std::uint64_t>(i + n_[0] * (j + n_[1] * k)), static_cast<std::int32_t>(s));
  }
  std::sort(entries.begin(), entries.end());
  keys_.resize(entries.size());
  box_.resize(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    keys_[e] = entries[e].first;
    box_[e] = entries[e].second;
  }
}

}  // namespace pontoon::contact
