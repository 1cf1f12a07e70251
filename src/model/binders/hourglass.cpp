// SPDX-License-Identifier: MIT
/// @file
/// @brief Binder of *HOURGLASS (IHQ 0 -> 1, QM 0 -> 0.1, Q1 0 -> 1.5, Q2 0 -> 0.06, QB/QW 0 -> QM).
#include <fmt/format.h>

#include "model/binders/common.hpp"

namespace pontoon::model::detail {

void bind_hourglass(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  if (!r.has("HGID")) {
    ctx.error(rec, r.line("HGID"), "HGID", "hourglass ID HGID is blank");
    return;
  }
  Hourglass h;
  h.id = r.i("HGID");
  h.ihq = static_cast<int>(zdef(r.i("IHQ", 1), std::int64_t{1}));
  h.qm = zdef(r.r("QM", 0.1), 0.1);
  h.ibq = static_cast<int>(r.i("IBQ"));
  h.q1 = zdef(r.r("Q1", 1.5), 1.5);
  h.q2 = zdef(r.r("Q2", 0.06), 0.06);
  h.qb = zdef(r.r_any({"QB/VDC", "QB", "VDC"}, 0.0), h.qm);
  h.qw = zdef(r.r("QW", 0.0), h.qm);
  if (h.ihq < 0 || h.ihq > 10)
    ctx.error(rec, r.line("IHQ"), "IHQ", fmt::format("hourglass {}: IHQ = {} is not a hourglass type (1..10)", h.id, h.ihq));
  const Index dense = static_cast<Index>(ctx.m.hourglass.size());
  if (!ctx.define(Space::Hourglass, ctx.m.hourglass_index, h.id, dense, rec, r.line("HGID"), "HGID")) return;
  ctx.m.hourglass.push_back(h);
}

}  // namespace pontoon::model::detail
