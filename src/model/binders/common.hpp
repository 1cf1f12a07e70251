// SPDX-License-Identifier: MIT
/// @file
/// @brief Small helpers shared by several binder files.
#pragma once
#include "model/binders/binder.hpp"

namespace pontoon::model::detail {

/// The whole record as one row (header and every card): for keywords with one definition per block.
inline Row whole_record(BuildContext& ctx, const Record& rec) {
  Row r{&ctx.deck, &rec, 0, static_cast<std::uint32_t>(rec.cards.size())};
  return r;
}

/// The repeated rows of a table keyword, or the header as the only row when the schema has no
/// repeated group. Option pre-cards (_ID) stay in `Layout::header`.
inline std::vector<Row> table_rows(BuildContext& ctx, const Record& rec, Row* header = nullptr) {
  Layout lay = ctx.layout(rec);
  if (header) *header = lay.header;
  if (!lay.rows.empty()) return lay.rows;
  if (header) *header = Row{&ctx.deck, &rec, 0, 0};
  return {lay.header};
}

}  // namespace pontoon::model::detail
