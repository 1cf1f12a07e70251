// SPDX-License-Identifier: MIT
/// @file
/// @brief Binders of *LOAD_BODY_X/Y/Z and *LOAD_BODY_PARTS.
#include <fmt/format.h>

#include "model/binders/common.hpp"

namespace pontoon::model::detail {
namespace {

void bind_body(BuildContext& ctx, const Record& rec, int axis) {
  Row r = whole_record(ctx, rec);
  BodyLoad b;
  b.axis = axis;
  b.sf = zdef(r.r("SF", 1.0), 1.0);
  b.center = Vec3(r.r("XC"), r.r("YC"), r.r("ZC"));
  b.cid = r.i("CID");
  if (b.cid != 0) ctx.ignored(rec, r.line("CID"), "CID", "local coordinate system CID is not simulated (global axis used)");
  const Id lcid = r.i("LCID"), lciddr = r.i("LCIDDR");
  const std::size_t dense = ctx.m.body_loads.size();
  ctx.m.body_loads.push_back(b);
  const std::uint32_t line = r.line("LCID");
  ctx.later([&ctx, &rec, dense, lcid, lciddr, line] {
    BodyLoad& b_ = ctx.m.body_loads[dense];
    b_.curve = ctx.ref(Space::Curve, lcid, rec, line, "LCID", "", false);
    b_.curve_dr = ctx.ref(Space::Curve, lciddr, rec, line, "LCIDDR", "");
  });
}

}  // namespace

void bind_load_body_x(BuildContext& ctx, const Record& rec) { bind_body(ctx, rec, 0); }
void bind_load_body_y(BuildContext& ctx, const Record& rec) { bind_body(ctx, rec, 1); }
void bind_load_body_z(BuildContext& ctx, const Record& rec) { bind_body(ctx, rec, 2); }

void bind_load_body_parts(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  const Id psid = r.i("PSID");
  const std::uint32_t line = r.line("PSID");
  // Applies to every *LOAD_BODY of the deck: resolved after all of them are bound.
  ctx.later([&ctx, &rec, psid, line] {
    const Index ps = ctx.ref(Space::PartSet, psid, rec, line, "PSID", "", false);
    for (auto& b : ctx.m.body_loads) b.part_set = ps;
  });
}

}  // namespace pontoon::model::detail
