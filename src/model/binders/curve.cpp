// SPDX-License-Identifier: MIT
/// @file
/// @brief Binder of *DEFINE_CURVE: SFA/SFO (0 -> 1) and OFFA/OFFO applied to the points.
#include <fmt/format.h>

#include "model/binders/common.hpp"

namespace pontoon::model::detail {

void bind_define_curve(BuildContext& ctx, const Record& rec) {
  Row head;
  std::vector<Row> rows = table_rows(ctx, rec, &head);
  if (head.empty() || !head.find("LCID")) {
    // Schema without a repeat group: the first row is the header.
    if (rows.empty()) return;
    head = rows.front();
    rows.erase(rows.begin());
  }
  if (!head.has("LCID")) {
    ctx.error(rec, head.line("LCID"), "LCID", "curve ID LCID is blank");
    return;
  }
  Curve c;
  c.id = head.i("LCID");
  c.title = block_title(head);
  c.sidr = static_cast<int>(head.i("SIDR"));
  const double sfa = zdef(head.r("SFA", 1.0), 1.0), sfo = zdef(head.r("SFO", 1.0), 1.0);
  const double offa = head.r("OFFA"), offo = head.r("OFFO");
  const int dattyp = static_cast<int>(head.i("DATTYP"));
  for (const Row& r : rows) {
    const Value* a = r.find_any({"A1", "A"});
    const Value* o = r.find_any({"O1", "O"});
    if (!a && !o) continue;
    c.a.push_back(sfa * ((a ? as_real(*a) : 0.0) + offa));
    c.o.push_back(sfo * ((o ? as_real(*o) : 0.0) + offo));
    if (c.a.size() >= 2 && dattyp != 1 && c.a[c.a.size() - 1] < c.a[c.a.size() - 2]) {
      ctx.error(rec, r.line(), "A1",
                fmt::format("curve {}: abscissa {} is smaller than the previous point {} (abscissas must increase)",
                            c.id, c.a.back(), c.a[c.a.size() - 2]));
    }
  }
  if (c.a.empty()) ctx.error(rec, head.line("LCID"), "A1", fmt::format("curve {} has no points", c.id));
  const Index dense = static_cast<Index>(ctx.m.curves.size());
  if (!ctx.define(Space::Curve, ctx.m.curve_index, c.id, dense, rec, head.line("LCID"), "LCID")) return;
  ctx.m.curves.push_back(std::move(c));
}

}  // namespace pontoon::model::detail
