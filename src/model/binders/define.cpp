// SPDX-License-Identifier: MIT
/// @file
/// @brief Binders of *DEFINE_BOX, *DEFINE_VECTOR, *DEFINE_ADAPTIVE_SOLID_TO_SPH,
/// *DEFINE_SPH_TO_SPH_COUPLING and *DEFINE_SPH_MESH_BOX.
#include <fmt/format.h>

#include <cstdlib>
#include <limits>

#include "keyword/limits.hpp"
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
      ctx.ignored(rec, r.line("CID"), "CID", fmt::format("vector {}: local coordinate system CID is not simulated (global used)", v.id));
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
  a.loc = ctx.loc(rec, r.line("IPID"));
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

void bind_define_sph_mesh_box(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  const Vec3 lo(r.r("XMIN"), r.r("YMIN"), r.r("ZMIN"));
  const Vec3 len(r.r("XLEN"), r.r("YLEN"), r.r("ZLEN"));
  const std::int64_t n_in[3] = {r.i("NX"), r.i("NY"), r.i("NZ")};
  const Id ipid = r.i("IPID");
  const std::uint32_t l1 = r.line("XMIN"), l2 = r.line("IPID");
  static const char* len_names[3] = {"XLEN", "YLEN", "ZLEN"};
  static const char* n_names[3] = {"NX", "NY", "NZ"};
  if (r.i("IDSEG") != 0)
    ctx.ignored(rec, l2, "IDSEG", fmt::format("IDSEG = {}: removing particles by a segment set is not simulated "
                                              "(every particle of the box is kept)", r.i("IDSEG")));
  if (!r.has("IPID") || ipid == 0) {
    ctx.error(rec, l2, "IPID", "IPID (part of the generated particles) is blank or 0");
    return;
  }
  // The dimension (*CONTROL_SPH IDIM) and the part's density are known after the first pass.
  ctx.generate([&ctx, &rec, lo, len, n_in, ipid, l1, l2] {
    const bool two_d = std::abs(ctx.m.sph_control.idim) == 2;
    std::int64_t n[3] = {n_in[0], n_in[1], n_in[2]};
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      if (k == 2 && two_d) {
        if (n[2] > 1)
          ctx.warning(rec, l2, "NZ", fmt::format("NZ = {}: a 2-D model (IDIM = {}) has one layer of particles; NZ is taken as 1",
                                                 n[2], ctx.m.sph_control.idim));
        if (n[2] < 0) {
          ctx.error(rec, l2, "NZ", fmt::format("NZ = {} is negative", n[2]));
          ok = false;
        }
        if (len[2] < 0) {
          ctx.error(rec, l1, "ZLEN", fmt::format("ZLEN = {} is negative", len[2]));
          ok = false;
        }
        n[2] = 1;
        continue;
      }
      if (n[k] < 1) {
        ctx.error(rec, l2, n_names[k], fmt::format("{} = {}: the number of particles must be at least 1", n_names[k], n[k]));
        ok = false;
      }
      if (!(len[k] > 0)) {
        ctx.error(rec, l1, len_names[k], fmt::format("{} = {}: the box length must be positive", len_names[k], len[k]));
        ok = false;
      }
    }
    if (!ok) return;
    const double total = static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]);
    const std::uint64_t limit = keyword::max_generated_items();
    if (total > static_cast<double>(limit)) {
      ctx.error(rec, l2, "NX",
                fmt::format("NX x NY x NZ = {:.0f} particles is more than the limit of {} generated items "
                            "(set PONTOON_MAX_ITEMS to change it)", total, limit));
      return;
    }
    const Index part = ctx.ref(Space::Part, ipid, rec, l2, "IPID", "", false);
    if (part == kInvalidIndex) return;
    Real rho = 0;
    if (auto mid = ctx.part_mid.find(part); mid != ctx.part_mid.end()) {
      const Index mat = ctx.m.material_index.find(mid->second);
      if (mat != kInvalidIndex) rho = ctx.m.materials[mat].density;
    }
    if (!(rho > 0)) {
      ctx.error(rec, l2, "IPID", fmt::format("IPID = {}: the part has no material with a positive density RO, "
                                             "so the particle mass (RO x cell volume) is unknown", ipid));
      return;
    }
    const Vec3 h(len[0] / static_cast<Real>(n[0]), len[1] / static_cast<Real>(n[1]),
                 len[2] / static_cast<Real>(n[2]));
    const Real mass = rho * h[0] * h[1] * (two_d ? 1.0 : h[2]);
    Nodes& nodes = ctx.m.nodes;
    SphParticles& p = ctx.m.sph;
    const std::size_t count = static_cast<std::size_t>(total);
    nodes.id.reserve(nodes.id.size() + count);
    nodes.x.reserve(nodes.x.size() + count);
    nodes.tc.reserve(nodes.tc.size() + count);
    nodes.rc.reserve(nodes.rc.size() + count);
    p.id.reserve(p.id.size() + count);
    p.node.reserve(p.node.size() + count);
    p.part.reserve(p.part.size() + count);
    p.mass.reserve(p.mass.size() + count);
    Id id = ctx.next_generated_id();
    if (count - 1 > keyword::id_span(id, std::numeric_limits<Id>::max())) {
      ctx.error(rec, l2, "IPID",
                fmt::format("the {} generated particles need IDs from {} on, past the largest ID {}: "
                            "lower the node and element IDs of the deck", count, id, std::numeric_limits<Id>::max()));
      return;
    }
    for (std::int64_t k = 0; k < n[2]; ++k)
      for (std::int64_t j = 0; j < n[1]; ++j)
        for (std::int64_t i = 0; i < n[0]; ++i, id = id == std::numeric_limits<Id>::max() ? id : id + 1) {
          const Index dn = static_cast<Index>(nodes.id.size());
          if (!ctx.define(Space::Node, nodes.index, id, dn, rec, l2, "IPID")) continue;
          nodes.id.push_back(id);
          nodes.x.emplace_back(lo[0] + (static_cast<Real>(i) + 0.5) * h[0], lo[1] + (static_cast<Real>(j) + 0.5) * h[1],
                               lo[2] + (static_cast<Real>(k) + 0.5) * h[2]);
          nodes.tc.push_back(0);
          nodes.rc.push_back(0);
          if (!ctx.define(Space::Sph, p.index, id, static_cast<Index>(p.id.size()), rec, l2, "IPID")) continue;
          p.id.push_back(id);
          p.node.push_back(dn);
          p.part.push_back(part);
          p.mass.push_back(mass);
        }
    ctx.generated_next = id;
  });
}

}  // namespace pontoon::model::detail
