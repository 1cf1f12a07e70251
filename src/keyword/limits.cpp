// SPDX-License-Identifier: MIT
/// @file
/// @brief Bounds on generated items and repeated includes, from the environment or the machine.
#include "keyword/limits.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>

#include <unistd.h>

namespace pontoon::keyword {

namespace {

std::uint64_t from_env(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  std::uint64_t v = 0;
  auto [p, ec] = std::from_chars(s, s + std::strlen(s), v);
  if (ec != std::errc() || *p != '\0' || v == 0) return fallback;
  return v;
}

}  // namespace

std::uint64_t max_generated_items() {
  constexpr std::uint64_t kFloor = 1'000'000;
  std::uint64_t by_memory = kFloor;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0)
    by_memory = static_cast<std::uint64_t>(pages) / 1024 * static_cast<std::uint64_t>(page);
  if (by_memory < kFloor) by_memory = kFloor;
  return from_env("PONTOON_MAX_ITEMS", by_memory);
}

std::uint64_t max_include_reads() { return from_env("PONTOON_MAX_INCLUDE_READS", 10'000); }

}  // namespace pontoon::keyword
