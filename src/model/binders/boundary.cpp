// SPDX-License-Identifier: MIT
/// @file
/// @brief Binders of *BOUNDARY_SPC_NODE/_SET, *BOUNDARY_PRESCRIBED_MOTION_NODE/_SET/_RIGID and
/// *BOUNDARY_SPH_SYMMETRY_PLANE.
#include <fmt/format.h>

#include "model/binders/common.hpp"

namespace pontoon::model::detail {
namespace {

std::uint8_t dof_bits(BuildContext& ctx, const Record& rec, const Row& r) {
  static const char* names[6] = {"DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"};
  std::uint8_t bits = 0;
  for (int k = 0; k < 6; ++k) {
    const std::int64_t v = r.i(names[k]);
    if (v != 0 && v != 1)
      ctx.error(rec, r.line(names[k]), names[k], fmt::format("{} = {} must be 0 (free) or 1 (fixed)", names[k], v));
    if (v == 1) bits |= static_cast<std::uint8_t>(1u << k);
  }
  return bits;
}

void bind_spc(BuildContext& ctx, const Record& rec, bool is_set) {
  Row head;
  std::vector<Row> rows = table_rows(ctx, rec, &head);
  const Id def_id = head.i("ID");
  const char* idf = is_set ? "NSID" : "NID";
  if (rec.has_option("BIRTH_DEATH"))
    ctx.ignored(rec, rec.line, "BIRTH", "the _BIRTH_DEATH times are read but not simulated (the constraint acts for the whole run)");
  for (const Row& r : rows) {
    if (!r.find(idf) && !r.find("ID") && !r.find("NID") && !r.find("NSID")) continue;
    const Id target = r.i_any({idf, "NID", "NSID"});
    if (!r.find_any({idf, "NID", "NSID"})) continue;
    SpcDefinition d;
    d.id = def_id;
    d.is_set = is_set;
    d.cid = r.i("CID");
    d.dof = dof_bits(ctx, rec, r);
    d.loc = ctx.loc(rec, r.line(idf));
    if (d.cid != 0)
      ctx.ignored(rec, r.line("CID"), "CID", "local coordinate system CID is not simulated (global DOFs used)");
    const std::size_t dense = ctx.m.spc_definitions.size();
    ctx.m.spc_definitions.push_back(d);
    const std::uint32_t line = r.line(idf);
    ctx.later([&ctx, &rec, dense, target, is_set, idf, line] {
      SpcDefinition& d_ = ctx.m.spc_definitions[dense];
      d_.target = ctx.ref(is_set ? Space::NodeSet : Space::Node, target, rec, line, idf, "", false);
      if (d_.target == kInvalidIndex) return;
      if (is_set) {
        for (Index n : ctx.m.node_sets[d_.target].nodes) ctx.m.spcs.push_back({n, d_.dof});
      } else {
        ctx.m.spcs.push_back({d_.target, d_.dof});
      }
    });
  }
}

/// What *BOUNDARY_PRESCRIBED_MOTION_NODE/_SET can impose on nodes that carry only translational
/// degrees of freedom (solid, SPH and rigid-body nodes): DOF 1-3 and +-4, VAD 0-2. Rotations
/// (DOF 5-8) have no DOF to act on, VAD 3 and 4 are defined for rigid bodies only (LS-DYNA),
/// DOF 9-11 (rotation about an axis through OFFSET1/OFFSET2) are not simulated and DOF 12
/// belongs to _SET_SEGMENT.
void check_nodal_motion(BuildContext& ctx, const Record& rec, const Row& r, const PrescribedMotion& pm) {
  const int adof = pm.dof < 0 ? -pm.dof : pm.dof;
  if (adof >= 5 && adof <= 8)
    ctx.error(rec, r.line("DOF"), "DOF",
              fmt::format("DOF = {} ({}) does not apply to nodes, which have only translational degrees of "
                          "freedom here; prescribe the motion of a rigid part with *BOUNDARY_PRESCRIBED_MOTION_RIGID",
                          pm.dof, adof == 8 ? "rotation about vector VID" : "rotation"));
  else if (adof >= 9 && adof <= 11)
    ctx.error(rec, r.line("DOF"), "DOF",
              fmt::format("DOF = {} (node rotating about an axis through OFFSET1, OFFSET2) is not simulated; "
                          "use DOF 1-4", pm.dof));
  else if (adof == 12)
    ctx.error(rec, r.line("DOF"), "DOF",
              "DOF = 12 (motion along segment normals) applies to *BOUNDARY_PRESCRIBED_MOTION_SET_SEGMENT only");
  if (pm.vad == 3 || pm.vad == 4)
    ctx.error(rec, r.line("VAD"), "VAD",
              fmt::format("VAD = {} ({}) applies to rigid bodies only (*BOUNDARY_PRESCRIBED_MOTION_RIGID); "
                          "nodes take VAD 0 (velocity), 1 (acceleration) or 2 (displacement)",
                          pm.vad, pm.vad == 3 ? "velocity versus displacement" : "relative displacement"));
}

void bind_motion(BuildContext& ctx, const Record& rec, MotionTarget target) {
  Row head;
  std::vector<Row> rows = table_rows(ctx, rec, &head);
  const char* idf = target == MotionTarget::Node ? "NID" : target == MotionTarget::NodeSet ? "NSID" : "PID";
  for (const Row& r : rows) {
    const Value* tv = r.find_any({idf, "TYPEID", "NID", "NSID", "PID"});
    if (!tv) continue;
    const Id tid = as_int(*tv);
    PrescribedMotion pm;
    pm.target = target;
    pm.dof = static_cast<int>(r.i("DOF"));
    pm.vad = static_cast<int>(r.i("VAD"));
    pm.sf = zdef(r.r("SF", 1.0), 1.0);
    pm.death = zdef(r.r("DEATH", 1e28), 1e28);
    pm.birth = r.r("BIRTH");
    pm.loc = ctx.loc(rec, r.line(idf));
    const int adof = pm.dof < 0 ? -pm.dof : pm.dof;
    if (adof < 1 || adof > 12 || (pm.dof < 0 && adof != 4 && adof != 8 && (adof < 9 || adof > 11)))
      ctx.error(rec, r.line("DOF"), "DOF", fmt::format("DOF = {} is not a valid degree of freedom code", pm.dof));
    else if (target != MotionTarget::RigidPart)
      check_nodal_motion(ctx, rec, r, pm);
    if (pm.vad < 0 || pm.vad > 4)
      ctx.error(rec, r.line("VAD"), "VAD", fmt::format("VAD = {} must be 0 (velocity), 1 (acceleration), 2 (displacement), 3 or 4", pm.vad));
    if (target == MotionTarget::RigidPart && pm.vad == 2 && adof >= 5 && adof <= 8)
      ctx.ignored(rec, r.line("VAD"), "VAD",
                  fmt::format("VAD = 2 (displacement) with the rotational DOF = {} is not simulated for rigid bodies", pm.dof));
    if (pm.birth > pm.death)
      ctx.error(rec, r.line("BIRTH"), "BIRTH", fmt::format("BIRTH = {} is after DEATH = {}", pm.birth, pm.death));
    const Id lcid = r.i("LCID"), vid = r.i("VID");
    const std::size_t dense = ctx.m.prescribed_motions.size();
    ctx.m.prescribed_motions.push_back(pm);
    const std::uint32_t line = r.line(idf);
    ctx.later([&ctx, &rec, dense, tid, lcid, vid, target, idf, line, adof] {
      PrescribedMotion& pm_ = ctx.m.prescribed_motions[dense];
      const Space sp = target == MotionTarget::Node ? Space::Node : target == MotionTarget::NodeSet ? Space::NodeSet : Space::Part;
      pm_.index = ctx.ref(sp, tid, rec, line, idf, "", false);
      pm_.curve = ctx.ref(Space::Curve, lcid, rec, line, "LCID", "", false);
      if (adof == 4 || adof == 8) {
        const Index v = ctx.ref(Space::Vector, vid, rec, line, "VID", fmt::format("DOF = {}", pm_.dof), false);
        if (v != kInvalidIndex) {
          const Vec3 d = ctx.m.vectors[v].head - ctx.m.vectors[v].tail;
          if (d.norm() > 0) pm_.direction = d / d.norm();
          else ctx.error(rec, line, "VID", fmt::format("VID = {}: vector {} has zero length", vid, vid));
        }
      } else if (vid < 0) {
        ctx.ignored(rec, line, "VID", "VID < 0 (local coordinate system) is not simulated; global axes used");
      }
    });
  }
}

}  // namespace

void bind_boundary_spc_node(BuildContext& ctx, const Record& rec) { bind_spc(ctx, rec, false); }
void bind_boundary_spc_set(BuildContext& ctx, const Record& rec) { bind_spc(ctx, rec, true); }

void bind_boundary_prescribed_motion_node(BuildContext& ctx, const Record& rec) { bind_motion(ctx, rec, MotionTarget::Node); }
void bind_boundary_prescribed_motion_set(BuildContext& ctx, const Record& rec) { bind_motion(ctx, rec, MotionTarget::NodeSet); }
void bind_boundary_prescribed_motion_rigid(BuildContext& ctx, const Record& rec) { bind_motion(ctx, rec, MotionTarget::RigidPart); }

void bind_boundary_sph_symmetry_plane(BuildContext& ctx, const Record& rec) {
  for (const Row& r : table_rows(ctx, rec)) {
    if (!r.find("VTX")) continue;
    SphSymmetryPlane p;
    p.tail = Vec3(r.r("VTX"), r.r("VTY"), r.r("VTZ"));
    p.head = Vec3(r.r("VHX"), r.r("VHY"), r.r("VHZ"));
    if ((p.head - p.tail).norm() == 0) {
      ctx.error(rec, r.line("VTX"), "VHX", "the plane normal (head - tail) has zero length");
      continue;
    }
    ctx.m.sph_symmetry_planes.push_back(p);
  }
}

}  // namespace pontoon::model::detail
