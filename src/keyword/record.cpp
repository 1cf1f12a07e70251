// SPDX-License-Identifier: MIT
/// @file
/// @brief Record, CardView and Deck accessors.
#include "keyword/record.hpp"

#include <cmath>
#include <fmt/format.h>

#include "keyword/deck.hpp"
#include "keyword/writer.hpp"

namespace pontoon::keyword {

const std::string& Record::keyword() const { return schema ? schema->name : written_as; }

bool Record::has_option(std::string_view opt) const {
  for (const auto& o : options)
    if (o == opt) return true;
  return false;
}

CardView::CardView(const Deck& deck, const Record& rec, std::size_t card)
    : deck_(&deck), rec_(&rec), card_(&rec.cards.at(card)) {}

SourceLoc CardView::loc() const { return {deck_->file(rec_->file), static_cast<int>(card_->line)}; }

int CardView::index(std::string_view field) const {
  const auto& fs = card_->schema->fields;
  for (std::size_t k = 0; k < fs.size(); ++k)
    if (!fs[k].unused && fs[k].name == field) return static_cast<int>(k);
  return -1;
}

const Value& CardView::value(std::string_view field) const {
  int k = index(field);
  if (k < 0)
    throw Error(fmt::format("{}: card {} has no field {}", rec_->keyword(), card_->schema->name, field));
  return rec_->values[card_->first + static_cast<std::size_t>(k)];
}

bool CardView::is_blank(std::string_view field) const { return value(field).kind == Value::Kind::Blank; }

bool CardView::was_blank(std::string_view field) const {
  const Value& v = value(field);
  return v.kind == Value::Kind::Blank || v.defaulted;
}

std::int64_t CardView::integer(std::string_view field, std::int64_t fallback) const {
  const Value& v = value(field);
  switch (v.kind) {
    case Value::Kind::Int: return v.i;
    case Value::Kind::Real: return static_cast<std::int64_t>(std::llround(v.r));
    default: return fallback;
  }
}

double CardView::real(std::string_view field, double fallback) const {
  const Value& v = value(field);
  switch (v.kind) {
    case Value::Kind::Int: return static_cast<double>(v.i);
    case Value::Kind::Real: return v.r;
    default: return fallback;
  }
}

std::string CardView::text(std::string_view field, std::string fallback) const {
  const Value& v = value(field);
  switch (v.kind) {
    case Value::Kind::String: return deck_->string(v.s);
    case Value::Kind::Int: return std::to_string(v.i);
    case Value::Kind::Real: return format_real(v.r, 0);
    default: return fallback;
  }
}

std::uint32_t Deck::add_file(std::string path) {
  files_.push_back(std::move(path));
  return static_cast<std::uint32_t>(files_.size() - 1);
}

std::uint32_t Deck::add_string(std::string s) {
  strings_.push_back(std::move(s));
  return static_cast<std::uint32_t>(strings_.size() - 1);
}

}  // namespace pontoon::keyword
