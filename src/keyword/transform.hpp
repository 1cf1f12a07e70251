// SPDX-License-Identifier: MIT
/// @file
/// @brief *INCLUDE_TRANSFORM: ID offsets, unit factors and a *DEFINE_TRANSFORMATION applied to
///        the records read from one include file (see docs/input-format.md).
#pragma once
#include <array>
#include <cstdint>

#include "core/diagnostics.hpp"
#include "keyword/deck.hpp"

namespace pontoon::keyword {

struct IncludeTransform {
  /// IDNOFF IDEOFF IDPOFF IDMOFF IDSOFF IDFOFF IDDOFF IDROFF.
  std::array<std::int64_t, 8> offset{};
  double fctmas = 1, fcttim = 1, fctlen = 1;
  bool affine = false;                       ///< a TRANID was given
  std::array<std::array<double, 4>, 3> a{};  ///< x' = A x + b, rows (A | b)
  SourceLoc where;                           ///< the *INCLUDE_TRANSFORM keyword line
};

/// Apply `t` to deck.records[first..]: offsets to every ID field known for its keyword, unit
/// factors to the fields with units, the transformation to node coordinates. Whatever cannot
/// be applied is reported (one warning per keyword) rather than left silently.
void apply_include_transform(Deck& deck, std::size_t first, const IncludeTransform& t, Diagnostics& diag);

}  // namespace pontoon::keyword
