// SPDX-License-Identifier: MIT
/// @file
/// @brief Binders of *DEFINE_BOX, *DEFINE_VECTOR, *DEFINE_ADAPTIVE_SOLID_TO_SPH and
/// *DEFINE_SPH_TO_SPH_COUPLING.
#include <fmt/format.h>

#include "model/binders/common.hpp"

namespace pontoon::model::detail {

void bind_define_box(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  if (!r.has("BOXID")) {
    ctx.error(rec, r.line("BOXID"), "BOXID", "box ID BOXID is blank");
    return;
  }
  Box b;
  b.id = r.i("BOXID");
  b.min = Vec3(r.r("XMN"), r.r("YMN"), r.r("ZMN"));
  b.max = Vec3(r.r("XMX"), r.r("YMX"), r.r("ZMX"));
  for (int k = 0; k < 3; ++k)
    if (b.min[k] > b.max[k])
      ctx.error(rec, r.line("XMN"), "XMN", fmt::format("box {}: minimum {} is larger than maximum {} along {}", b.id, b.min[k], b.max[k], "xyz"[k]));
  const Index dense = static_cast<Index>(ctx.m.boxes.size());
  if (!ctx.define(Space::Box, ctx.m.box_index, b.id, dense, rec, r.line("BOXID"), "BOXID")) return;
  ctx.m.boxes.push_back(b);
}

void bind_define_vector(BuildContext& ctx, const Record& rec) {
  for (const Row& r : table_rows(ctx, rec)) {
    if (!r.find("VID")) continue;
    if (!r.has("VID")) {
      ctx.error(rec, r.line("VID"), "VID", "vector ID VID is blank");
      continue;
    }
    Vector v;
    v.id = r.i("VID");
    v.tail = Vec3(r.r("XT"), r.r("YT"), r.r("ZT"));
    v.head = Vec3(r.r("XH"), r.r("YH"), r.r("ZH"));
    if ((v.head - v.tail).norm() == 0)
      ctx.error(rec, r.line("VID"), "XH", fmt::format("vector {} has zero length (head = tail)", v.id));
    if (r.i("CID") != 0)
      ctx.warning(rec, r.line("CID"), "CID", fmt::format("vector {}: local coordinate system CID is not simulated (global used)", v.id));
    const Index dense = static_cast<Index>(ctx.m.vectors.size());
    if (!ctx.define(Space::Vector, ctx.m.vector_index, v.id, dense, rec, r.line("VID"), "VID")) continue;
    ctx.m.vectors.push_back(v);
  }
}

void bind_define_adaptive_solid_to_sph(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  AdaptiveSolidToSph a;
  a.id = r.i_any({"DID", "ID"});
  const Id ipid = r.i("IPID");
  a.is_part_set = r.i("ITYPE") != 0;
  a.nq = static_cast<int>(zdef(r.i("NQ", 1), std::int64_t{1}));
  a.ipsph = r.i("IPSPH");
  a.issph = r.i("ISSPH");
  a.icpl = static_cast<int>(r.i("ICPL"));
  a.iopt = static_cast<int>(r.i("IOPT"));
  a.cpcd = r.r("CPCD");
  if (a.nq < 1 || a.nq > 3)
    ctx.error(rec, r.line("NQ"), "NQ", fmt::format("NQ = {} must be 1, 2 or 3", a.nq));
  if (a.ipsph == 0) ctx.error(rec, r.line("IPSPH"), "IPSPH", "IPSPH (part ID of the new SPH particles) is required");
  const std::size_t dense = ctx.m.adaptive_solid_to_sph.size();
  ctx.m.adaptive_solid_to_sph.push_back(a);
  const std::uint32_t l1 = r.line("IPID"), l2 = r.line("ISSPH");
  ctx.later([&ctx, &rec, dense, ipid, l1, l2] {
    auto& a_ = ctx.m.adaptive_solid_to_sph[dense];
    a_.target = ctx.ref(a_.is_part_set ? Space::PartSet : Space::Part, ipid, rec, l1, "IPID", "", false);
    const Index sec = ctx.ref(Space::Section, a_.issph, rec, l2, "ISSPH", "", false);
    if (sec != kInvalidIndex && !std::holds_alternative<SphSection>(ctx.m.sections[sec].data))
      ctx.error(rec, l2, "ISSPH", fmt::format("ISSPH = {} is not a_ *SECTION_SPH", a_.issph));
    if (ctx.m.part_index.contains(a_.ipsph))
      ctx.error(rec, l2, "IPSPH", fmt::format("IPSPH = {} is already the ID of a_ *PART", a_.ipsph));
  });
}

void bind_define_sph_to_sph_coupling(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  SphToSphCoupling c;
  const Id sida = r.i_any({"SIDA", "SSID"}), sidb = r.i_any({"SIDB", "MSID"});
  c.sstyp = static_cast<int>(r.i_any({"SATYP", "SSTYP"}));
  c.mstyp = static_cast<int>(r.i_any({"SBTYP", "MSTYP"}));
  c.pfact = zdef(r.r("PFACT", 1.0), 1.0);
  c.srad = zdef(r.r("SRAD", 1.0), 1.0);
  c.dfact = r.r("DFACT");
  c.isoft = static_cast<int>(r.i("ISOFT"));
  const Id ba = r.i("IBOXA"), bb = r.i("IBOXB");
  const std::size_t dense = ctx.m.sph_to_sph_couplings.size();
  ctx.m.sph_to_sph_couplings.push_back(c);
  const std::uint32_t line = r.line();
  ctx.later([&ctx, &rec, dense, sida, sidb, ba, bb, line] {
    auto& c_ = ctx.m.sph_to_sph_couplings[dense];
    c_.ssid = ctx.ref(c_.sstyp == 1 ? Space::Part : Space::PartSet, sida, rec, line, "SIDA", "", false);
    c_.msid = ctx.ref(c_.mstyp == 1 ? Space::Part : Space::PartSet, sidb, rec, line, "SIDB", "", false);
    c_.iboxa = ctx.ref(Space::Box, ba, rec, line, "IBOXA", "");
    c_.iboxb = ctx.ref(Space::Box, bb, rec, line, "IBOXB", "");
  });
}

}  // namespace pontoon::model::detail
