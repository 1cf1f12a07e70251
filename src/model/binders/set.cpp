// SPDX-License-Identifier: MIT
/// @file
/// @brief Binders of *SET_NODE_LIST(_GENERATE), *SET_PART_LIST(_GENERATE), *SET_SEGMENT and
/// *SET_SHELL_LIST. Members are resolved in the second pass; blank and 0 entries are skipped.
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <set>

#include "keyword/limits.hpp"
#include "model/binders/common.hpp"

namespace pontoon::model::detail {
namespace {

bool is_header_field(std::string_view n) {
  static const std::set<std::string, std::less<>> names = {"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER", "ITS",
                                                           "TITLE", "HEADING", "PID", "NSID"};
  return names.count(n) != 0;
}

struct Member { Id id; std::uint32_t line; std::string field; };

/// Header (SID ...) and member IDs of a list set block.
struct SetBlock {
  Row head;
  std::vector<Member> members;
};

SetBlock read_set(BuildContext& ctx, const Record& rec) {
  SetBlock out;
  std::vector<Row> rows = table_rows(ctx, rec, &out.head);
  if (out.head.empty()) out.head = rows.empty() ? Row{&ctx.deck, &rec, 0, 0} : rows.front();
  for (const Row& r : rows) {
    for (std::uint32_t k = r.first; k < r.end; ++k) {
      const keyword::Card& c = rec.cards[k];
      if (!c.schema) continue;
      for (std::size_t f = 0; f < c.schema->fields.size(); ++f) {
        const auto& fs = c.schema->fields[f];
        if (fs.unused || is_header_field(fs.name) || fs.type != keyword::FieldType::Int) continue;
        if (c.first + f >= rec.values.size()) continue;
        const Value& v = rec.values[c.first + f];
        if (v.kind == Value::Kind::Blank) continue;
        const Id id = as_int(v);
        if (id == 0) continue;
        out.members.push_back({id, c.line, fs.name});
      }
    }
  }
  return out;
}

/// Register the set ID of `head`; returns the set ID or 0 on failure.
template <class S>
Index add_set(BuildContext& ctx, const Record& rec, const Row& head, Space space, std::vector<S>& sets, IdMap& map) {
  if (!head.has("SID")) {
    ctx.error(rec, head.line("SID"), "SID", "set ID SID is blank");
    return kInvalidIndex;
  }
  S s;
  s.id = head.i("SID");
  s.title = block_title(head);
  const Index dense = static_cast<Index>(sets.size());
  if (!ctx.define(space, map, s.id, dense, rec, head.line("SID"), "SID")) return kInvalidIndex;
  sets.push_back(std::move(s));
  return dense;
}

/// Expand BEG/END pairs of a _GENERATE block into IDs that exist in `exists` (second pass).
template <class Exists, class AllIds>
std::vector<Id> expand_ranges(BuildContext& ctx, const Record& rec, const std::vector<Member>& m, Exists exists,
                              AllIds all_ids, const std::string& subj) {
  std::vector<Id> out;
  for (std::size_t k = 0; k + 1 < m.size(); k += 2) {
    const Id b = m[k].id, e = m[k + 1].id;
    if (e < b) {
      ctx.error(rec, m[k].line, m[k + 1].field, fmt::format("{}: range {}..{} ends before it begins", subj, b, e));
      continue;
    }
    const auto& ids = all_ids();
    // Unsigned span and counter: a range may reach the ends of the 64-bit range.
    const std::uint64_t span = keyword::id_span(b, e);
    if (span >= ids.size()) {
      for (Id id : ids)
        if (id >= b && id <= e) out.push_back(id);
    } else {
      for (std::uint64_t j = 0; j <= span; ++j) {
        const Id id = static_cast<Id>(static_cast<std::uint64_t>(b) + j);
        if (exists(id)) out.push_back(id);
      }
    }
  }
  if (m.size() % 2 == 1)
    ctx.error(rec, m.back().line, m.back().field, fmt::format("{}: range start {} has no end", subj, m.back().id));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

void bind_set_node_list(BuildContext& ctx, const Record& rec) {
  if (rec.has_option("GENERATE")) return bind_set_node_list_generate(ctx, rec);
  SetBlock sb = read_set(ctx, rec);
  const Index dense = add_set(ctx, rec, sb.head, Space::NodeSet, ctx.m.node_sets, ctx.m.node_set_index);
  if (dense == kInvalidIndex) return;
  auto members = std::make_shared<std::vector<Member>>(std::move(sb.members));
  ctx.early([&ctx, &rec, dense, members] {
    NodeSet& s = ctx.m.node_sets[dense];
    const std::string subj = fmt::format("node set {}", s.id);
    s.nodes.reserve(members->size());
    for (const auto& mb : *members) {
      const Index n = ctx.ref(Space::Node, mb.id, rec, mb.line, mb.field, subj);
      if (n != kInvalidIndex) s.nodes.push_back(n);
    }
  });
}

void bind_set_node_list_generate(BuildContext& ctx, const Record& rec) {
  SetBlock sb = read_set(ctx, rec);
  const Index dense = add_set(ctx, rec, sb.head, Space::NodeSet, ctx.m.node_sets, ctx.m.node_set_index);
  if (dense == kInvalidIndex) return;
  auto members = std::make_shared<std::vector<Member>>(std::move(sb.members));
  ctx.early([&ctx, &rec, dense, members] {
    NodeSet& s = ctx.m.node_sets[dense];
    auto ids = expand_ranges(
        ctx, rec, *members, [&](Id id) { return ctx.node(id) != kInvalidIndex; },
        [&]() -> const std::vector<Id>& { return ctx.m.nodes.id; }, fmt::format("node set {}", s.id));
    for (Id id : ids) s.nodes.push_back(ctx.node(id));
    if (s.nodes.empty()) ctx.warning(rec, rec.line, "", fmt::format("node set {} is empty: no node lies in its ranges", s.id));
  });
}

void bind_set_part_list(BuildContext& ctx, const Record& rec) {
  if (rec.has_option("GENERATE")) return bind_set_part_list_generate(ctx, rec);
  SetBlock sb = read_set(ctx, rec);
  const Index dense = add_set(ctx, rec, sb.head, Space::PartSet, ctx.m.part_sets, ctx.m.part_set_index);
  if (dense == kInvalidIndex) return;
  auto members = std::make_shared<std::vector<Member>>(std::move(sb.members));
  ctx.early([&ctx, &rec, dense, members] {
    PartSet& s = ctx.m.part_sets[dense];
    const std::string subj = fmt::format("part set {}", s.id);
    for (const auto& mb : *members) {
      const Index p = ctx.ref(Space::Part, mb.id, rec, mb.line, mb.field, subj);
      if (p != kInvalidIndex) s.parts.push_back(p);
    }
  });
}

void bind_set_part_list_generate(BuildContext& ctx, const Record& rec) {
  SetBlock sb = read_set(ctx, rec);
  const Index dense = add_set(ctx, rec, sb.head, Space::PartSet, ctx.m.part_sets, ctx.m.part_set_index);
  if (dense == kInvalidIndex) return;
  auto members = std::make_shared<std::vector<Member>>(std::move(sb.members));
  ctx.early([&ctx, &rec, dense, members] {
    PartSet& s = ctx.m.part_sets[dense];
    std::vector<Id> part_ids;
    for (const auto& p : ctx.m.parts) part_ids.push_back(p.id);
    auto ids = expand_ranges(
        ctx, rec, *members, [&](Id id) { return ctx.m.part_index.contains(id); },
        [&]() -> const std::vector<Id>& { return part_ids; }, fmt::format("part set {}", s.id));
    for (Id id : ids) s.parts.push_back(ctx.m.part_index.find(id));
  });
}

void bind_set_segment(BuildContext& ctx, const Record& rec) {
  Row head;
  std::vector<Row> rows = table_rows(ctx, rec, &head);
  if (head.empty() && !rows.empty()) head = rows.front(), rows.erase(rows.begin());
  const Index dense = add_set(ctx, rec, head, Space::SegmentSet, ctx.m.segment_sets, ctx.m.segment_set_index);
  if (dense == kInvalidIndex) return;
  struct Seg { std::array<Id, 4> n; std::uint32_t line; };
  auto segs = std::make_shared<std::vector<Seg>>();
  for (const Row& r : rows) {
    if (!r.find("N1")) continue;
    Seg s{{r.i("N1"), r.i("N2"), r.i("N3"), r.i("N4")}, r.line("N1")};
    if (s.n[0] == 0 && s.n[1] == 0 && s.n[2] == 0 && s.n[3] == 0) continue;
    segs->push_back(s);
  }
  ctx.early([&ctx, &rec, dense, segs] {
    SegmentSet& s = ctx.m.segment_sets[dense];
    const std::string subj = fmt::format("segment set {}", s.id);
    static const char* names[4] = {"N1", "N2", "N3", "N4"};
    for (const auto& sg : *segs) {
      std::array<Index, 4> n{};
      bool ok = true;
      for (int k = 0; k < 4; ++k) {
        if (sg.n[k] == 0 && k == 3) {
          n[3] = n[2];
          continue;
        }
        n[k] = ctx.ref(Space::Node, sg.n[k], rec, sg.line, names[k], subj, false);
        ok = ok && n[k] != kInvalidIndex;
      }
      if (ok) s.segments.push_back(n);
    }
  });
}

void bind_set_shell_list(BuildContext& ctx, const Record& rec) {
  SetBlock sb = read_set(ctx, rec);
  const Index dense = add_set(ctx, rec, sb.head, Space::ShellSet, ctx.m.shell_sets, ctx.m.shell_set_index);
  if (dense == kInvalidIndex) return;
  auto members = std::make_shared<std::vector<Member>>(std::move(sb.members));
  const bool generate = rec.has_option("GENERATE");
  ctx.early([&ctx, &rec, dense, members, generate] {
    ShellSet& s = ctx.m.shell_sets[dense];
    const std::string subj = fmt::format("shell set {}", s.id);
    if (generate) {
      auto ids = expand_ranges(
          ctx, rec, *members, [&](Id id) { return ctx.m.shells.index.contains(id); },
          [&]() -> const std::vector<Id>& { return ctx.m.shells.id; }, subj);
      for (Id id : ids) s.shells.push_back(ctx.m.shells.index.find(id));
      return;
    }
    for (const auto& mb : *members) {
      const Index e = ctx.ref(Space::Shell, mb.id, rec, mb.line, mb.field, subj);
      if (e != kInvalidIndex) s.shells.push_back(e);
    }
  });
}

void bind_set_solid(BuildContext& ctx, const Record& rec) {
  SetBlock sb = read_set(ctx, rec);
  const Index dense = add_set(ctx, rec, sb.head, Space::SolidSet, ctx.m.solid_sets, ctx.m.solid_set_index);
  if (dense == kInvalidIndex) return;
  auto members = std::make_shared<std::vector<Member>>(std::move(sb.members));
  ctx.early([&ctx, &rec, dense, members] {
    SolidSet& s = ctx.m.solid_sets[dense];
    const std::string subj = fmt::format("solid set {}", s.id);
    for (const auto& mb : *members) {
      const Index e = ctx.ref(Space::Solid, mb.id, rec, mb.line, mb.field, subj);
      if (e != kInvalidIndex) s.solids.push_back(e);
    }
  });
}

}  // namespace pontoon::model::detail
