// SPDX-License-Identifier: MIT
/// @file
/// @brief Binders of *EOS_GRUNEISEN and *EOS_LINEAR_POLYNOMIAL.
#include <fmt/format.h>

#include "model/binders/common.hpp"

namespace pontoon::model::detail {
namespace {

void add_eos(BuildContext& ctx, const Record& rec, const Row& r, Eos&& e) {
  if (!r.has("EOSID")) {
    ctx.error(rec, r.line("EOSID"), "EOSID", "EOS ID EOSID is blank");
    return;
  }
  e.id = r.i("EOSID");
  e.title = block_title(r);
  e.loc = ctx.loc(rec, r.line("EOSID"));
  const Index dense = static_cast<Index>(ctx.m.eos.size());
  if (!ctx.define(Space::Eos, ctx.m.eos_index, e.id, dense, rec, r.line("EOSID"), "EOSID")) return;
  ctx.m.eos.push_back(std::move(e));
}

}  // namespace

void bind_eos_gruneisen(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  kernels::eos::GruneisenParams p;
  p.c = r.r("C");
  p.s1 = r.r("S1");
  p.s2 = r.r("S2");
  p.s3 = r.r("S3");
  p.gamma0 = r.r_any({"GAMAO", "GAMMA0", "GAMA0"});
  p.a = r.r("A");
  p.e0 = r.r("E0");
  p.v0 = zdef(r.r("V0", 1.0), 1.0);
  if (r.has("EOSID")) {
    if (!r.has("C") || p.c <= 0)
      ctx.error(rec, r.line("C"), "C", fmt::format("EOS {}: sound speed C must be given and positive", r.i("EOSID")));
    if (p.v0 <= 0)
      ctx.error(rec, r.line("V0"), "V0", fmt::format("EOS {}: V0 = {} must be positive", r.i("EOSID"), p.v0));
    if (r.i("LCID") != 0)
      ctx.ignored(rec, r.line("LCID"), "LCID", fmt::format("EOS {}: energy deposition curve LCID is not simulated", r.i("EOSID")));
  }
  Eos e;
  e.kind = EosKind::Gruneisen;
  e.params = p;
  add_eos(ctx, rec, r, std::move(e));
}

void bind_eos_linear_polynomial(BuildContext& ctx, const Record& rec) {
  Row r = whole_record(ctx, rec);
  kernels::eos::LinearPolynomialParams p;
  p.c0 = r.r("C0");
  p.c1 = r.r("C1");
  p.c2 = r.r("C2");
  p.c3 = r.r("C3");
  p.c4 = r.r("C4");
  p.c5 = r.r("C5");
  p.c6 = r.r("C6");
  p.e0 = r.r("E0");
  p.v0 = zdef(r.r("V0", 1.0), 1.0);
  if (r.has("EOSID") && p.v0 <= 0)
    ctx.error(rec, r.line("V0"), "V0", fmt::format("EOS {}: V0 = {} must be positive", r.i("EOSID"), p.v0));
  Eos e;
  e.kind = EosKind::LinearPolynomial;
  e.params = p;
  add_eos(ctx, rec, r, std::move(e));
}

}  // namespace pontoon::model::detail
