// SPDX-License-Identifier: MIT
#include "core/diagnostics.hpp"

#include <fmt/format.h>

namespace pontoon {

std::string Diagnostic::to_string() const {
  std::string out;
  if (!loc.file.empty()) {
    out += loc.line > 0 ? fmt::format("{}:{}: ", loc.file, loc.line) : fmt::format("{}: ", loc.file);
  }
  if (severity == Severity::Warning) out += "warning: ";
  if (!keyword.empty()) out += keyword + ": ";
  out += message;
  return out;
}

void Diagnostics::error(SourceLoc loc, std::string keyword, std::string field, std::string message) {
  add(Diagnostic{Severity::Error, std::move(loc), std::move(keyword), std::move(field), std::move(message)});
}

void Diagnostics::warning(SourceLoc loc, std::string keyword, std::string field, std::string message) {
  add(Diagnostic{Severity::Warning, std::move(loc), std::move(keyword), std::move(field), std::move(message)});
}

std::string printable(std::string s) {
  bool any = false;
  for (unsigned char c : s) any = any || ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f);
  if (!any) return s;
  std::string out;
  out.reserve(s.size() + 8);
  for (unsigned char c : s) {
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) out += fmt::format("\\x{:02x}", c);
    else out += static_cast<char>(c);
  }
  return out;
}

void Diagnostics::ignored(SourceLoc loc, std::string keyword, std::string field, std::string message) {
  Diagnostic d{Severity::Warning, std::move(loc), std::move(keyword), std::move(field), std::move(message)};
  d.ignored = true;
  add(std::move(d));
}

void Diagnostics::add(Diagnostic d) {
  d.loc.file = printable(std::move(d.loc.file));
  d.keyword = printable(std::move(d.keyword));
  d.field = printable(std::move(d.field));
  d.message = printable(std::move(d.message));
  if (d.severity == Severity::Error) ++n_errors_;
  else if (d.ignored) ++n_ignored_;
  items_.push_back(std::move(d));
}

void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items_) add(d);
}

void Diagnostics::promote_warnings() {
  for (auto& d : items_) d.severity = Severity::Error;
  n_errors_ = items_.size();
  n_ignored_ = 0;
}

}  // namespace pontoon
