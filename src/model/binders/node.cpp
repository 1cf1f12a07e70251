// SPDX-License-Identifier: MIT
/// @file
/// @brief Binder of *NODE: coordinates and TC/RC constraint codes.
#include <fmt/format.h>

#include "model/binders/binder.hpp"

namespace pontoon::model::detail {

void bind_node(BuildContext& ctx, const Record& rec) {
  Nodes& nodes = ctx.m.nodes;
  FieldCache cache{"NID", "X", "Y", "Z", "TC", "RC"};
  const std::size_t n0 = nodes.id.size();
  nodes.id.reserve(n0 + rec.cards.size());
  nodes.x.reserve(n0 + rec.cards.size());
  nodes.tc.reserve(n0 + rec.cards.size());
  nodes.rc.reserve(n0 + rec.cards.size());
  if (n0 == 0) nodes.index.reserve(rec.cards.size());
  for (const keyword::Card& card : rec.cards) {
    const auto& ix = cache.indices(card.schema);
    if (ix[0] < 0) continue;  // not a node row
    const Value* v = rec.values.data() + card.first;
    auto get_r = [&](int k) { return ix[k] < 0 ? 0.0 : as_real(v[ix[k]], 0.0); };
    auto get_i = [&](int k) { return ix[k] < 0 ? std::int64_t{0} : as_int(v[ix[k]], 0); };
    const Id id = get_i(0);
    if (v[ix[0]].kind == Value::Kind::Blank) {
      ctx.error(rec, card.line, "NID", "node ID is blank");
      continue;
    }
    const Index dense = static_cast<Index>(nodes.id.size());
    if (!ctx.define(Space::Node, nodes.index, id, dense, rec, card.line, "NID")) continue;
    std::int64_t tc = get_i(4), rc = get_i(5);
    if (tc < 0 || tc > 7) {
      ctx.error(rec, card.line, "TC", fmt::format("node {}: TC = {} is not a constraint code (0..7)", id, tc));
      tc = 0;
    }
    if (rc < 0 || rc > 7) {
      ctx.error(rec, card.line, "RC", fmt::format("node {}: RC = {} is not a constraint code (0..7)", id, rc));
      rc = 0;
    }
    nodes.id.push_back(id);
    nodes.x.emplace_back(get_r(1), get_r(2), get_r(3));
    nodes.tc.push_back(static_cast<std::uint8_t>(tc));
    nodes.rc.push_back(static_cast<std::uint8_t>(rc));
  }
}

}  // namespace pontoon::model::detail
