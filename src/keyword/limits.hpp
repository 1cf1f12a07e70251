// SPDX-License-Identifier: MIT
/// @file
/// @brief Bounds on what one deck may ask for: generated items and repeated includes
///        (see docs/input-format.md, "Compatibility and limits").
#pragma once
#include <cstdint>

namespace pontoon::keyword {

/// The most items (nodes, particles, elements, set members) one generating card or range of a
/// deck may create: $PONTOON_MAX_ITEMS when set to a positive integer, else the machine's
/// physical memory divided by 1 KiB (at least 1,000,000).
std::uint64_t max_generated_items();

/// How often one file (by device and inode) may be read as an include in one deck:
/// $PONTOON_MAX_INCLUDE_READS when set to a positive integer, else 10,000.
std::uint64_t max_include_reads();

/// Number of IDs in the closed range [lo, hi] minus one, without overflow (hi >= lo).
inline std::uint64_t id_span(std::int64_t lo, std::int64_t hi) {
  return static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
}

}  // namespace pontoon::keyword
