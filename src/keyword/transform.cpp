// SPDX-License-Identifier: MIT
/// @file
/// @brief *INCLUDE_TRANSFORM offsets and scaling. The table below names, per keyword, the fields
///        that hold IDs (with the offset that applies) and the fields with units.
#include "keyword/transform.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>

namespace pontoon::keyword {

namespace {

// Roles: offsets by index into IncludeTransform::offset, then unit kinds.
enum Role : int {
  kNode = 0, kElem = 1, kPart = 2, kMat = 3, kSet = 4, kCurve = 5, kDefine = 6, kOther = 7,
  kLength = 10, kMass = 11, kDensity = 12, kStress = 13, kVelocity = 14, kTime = 15, kRate = 16, kViscosity = 17,
  kSphMass = 18,  ///< *ELEMENT_SPH MASS: > 0 a mass, < 0 a volume
  kCoord = 19,    ///< a length that is also a coordinate (transformed by TRANID)
};

struct Spec {
  const char* fields;   ///< "NAME:role NAME:role ..."
  bool geometry_ok;     ///< coordinates handled (or none): TRANID applies correctly
};

// Keywords whose every ID field and unit field is listed. Keywords not listed are reported.
const std::unordered_map<std::string_view, Spec>& table() {
  static const std::unordered_map<std::string_view, Spec> t = {
      {"*NODE", {"NID:0 X:19 Y:19 Z:19", true}},
      {"*ELEMENT_SOLID", {"EID:1 PID:2 N1:0 N2:0 N3:0 N4:0 N5:0 N6:0 N7:0 N8:0", true}},
      {"*ELEMENT_SHELL", {"EID:1 PID:2 N1:0 N2:0 N3:0 N4:0 N5:0 N6:0 N7:0 N8:0 THIC1:10 THIC2:10 THIC3:10 THIC4:10", true}},
      {"*ELEMENT_SPH", {"NID:0 PID:2 NEND:0 MASS:18", true}},
      {"*PART", {"PID:2 SECID:7 MID:3 EOSID:7 HGID:7", true}},
      {"*SECTION_SOLID", {"SECID:7", true}},
      {"*SECTION_SHELL", {"SECID:7 T1:10 T2:10 T3:10 T4:10", true}},
      {"*SECTION_SPH", {"SECID:7", true}},
      {"*MAT_ELASTIC", {"MID:3 RO:12 E:13", true}},
      {"*MAT_NULL", {"MID:3 RO:12 PC:13 MU:17 YM:13", true}},
      {"*HOURGLASS", {"HGID:7", true}},
      {"*SET_NODE_LIST", {"SID:4 NID1:0 NID2:0 NID3:0 NID4:0 NID5:0 NID6:0 NID7:0 NID8:0", true}},
      {"*SET_PART_LIST", {"SID:4 PID1:2 PID2:2 PID3:2 PID4:2 PID5:2 PID6:2 PID7:2 PID8:2", true}},
      {"*SET_SHELL_LIST", {"SID:4 EID1:1 EID2:1 EID3:1 EID4:1 EID5:1 EID6:1 EID7:1 EID8:1", true}},
      {"*SET_SOLID", {"SID:4 K1:1 K2:1 K3:1 K4:1 K5:1 K6:1 K7:1 K8:1", true}},
      {"*SET_SEGMENT", {"SID:4 N1:0 N2:0 N3:0 N4:0", true}},
      {"*BOUNDARY_SPC_NODE", {"NID:0 BIRTH:15 DEATH:15", true}},
      {"*BOUNDARY_SPC_SET", {"NSID:4 BIRTH:15 DEATH:15", true}},
      {"*INITIAL_VELOCITY_NODE", {"NID:0 VX:14 VY:14 VZ:14 VXR:16 VYR:16 VZR:16", false}},
      {"*DEFINE_CURVE", {"LCID:5", true}},
      {"*DEFINE_BOX", {"BOXID:6 XMN:10 XMX:10 YMN:10 YMX:10 ZMN:10 ZMX:10", false}},
      {"*DEFINE_VECTOR", {"VID:6 XT:10 YT:10 ZT:10 XH:10 YH:10 ZH:10", false}},
  };
  return t;
}

/// Keywords without IDs or units that a transformed include may hold.
bool neutral(const std::string& kw) {
  return kw == "*KEYWORD" || kw == "*TITLE" || kw == "*COMMENT" || kw == "*END" || kw.rfind("*PARAMETER", 0) == 0 ||
         kw.rfind("*INCLUDE", 0) == 0;
}

struct Parsed {
  std::unordered_map<std::string, int> roles;
  bool geometry_ok = true;
};

const Parsed* spec(const Record& rec) {
  static std::unordered_map<std::string_view, Parsed> cache;
  const auto& t = table();
  auto find = [&](const std::string& k) -> const Parsed* {
    auto it = t.find(k);
    if (it == t.end()) return nullptr;
    auto [c, fresh] = cache.try_emplace(it->first);
    if (fresh) {
      c->second.geometry_ok = it->second.geometry_ok;
      std::string_view s = it->second.fields;
      while (!s.empty()) {
        const std::size_t sp = s.find(' ');
        std::string_view item = s.substr(0, sp);
        const std::size_t colon = item.find(':');
        c->second.roles.emplace(std::string(item.substr(0, colon)), std::stoi(std::string(item.substr(colon + 1))));
        s = sp == std::string_view::npos ? std::string_view{} : s.substr(sp + 1);
      }
    }
    return &c->second;
  };
  if (const Parsed* p = find(rec.keyword())) return p;
  if (rec.schema)
    for (const auto& a : rec.schema->aliases)
      if (const Parsed* p = find(a)) return p;
  return nullptr;
}

}  // namespace

void apply_include_transform(Deck& deck, std::size_t first, const IncludeTransform& t, Diagnostics& diag) {
  const double L = t.fctlen, M = t.fctmas, T = t.fcttim;
  const bool offsets = [&] {
    for (auto o : t.offset)
      if (o != 0) return true;
    return false;
  }();
  const bool units = L != 1 || M != 1 || T != 1;
  auto factor = [&](int role, double v) {
    switch (role) {
      case kLength: case kCoord: return L;
      case kMass: return M;
      case kDensity: return M / (L * L * L);
      case kStress: return M / (L * T * T);
      case kVelocity: return L / T;
      case kTime: return T;
      case kRate: return 1 / T;
      case kViscosity: return M / (L * T);
      case kSphMass: return v < 0 ? L * L * L : M;
      default: return 1.0;
    }
  };
  std::set<std::string> told;
  auto tell = [&](const Record& rec, const std::string& what) {
    if (!told.insert(rec.keyword() + what).second) return;
    diag.ignored(t.where, "*INCLUDE_TRANSFORM", "",
                 fmt::format("{} (first at {}:{}) {}", rec.keyword(), deck.file(rec.file), rec.line, what));
  };
  for (std::size_t r = first; r < deck.records.size(); ++r) {
    Record& rec = deck.records[r];
    if (rec.directive || neutral(rec.keyword())) continue;
    const Parsed* p = spec(rec);
    if (!p) {
      if (offsets) tell(rec, "is not offset: its ID fields are not known to *INCLUDE_TRANSFORM");
      if (units) tell(rec, "is not scaled: FCTMAS, FCTTIM and FCTLEN are not applied to its fields");
      if (t.affine) tell(rec, "is not transformed by TRANID");
      continue;
    }
    if (t.affine && !p->geometry_ok) tell(rec, "is not transformed by TRANID (its vectors keep their directions)");
    for (Card& card : rec.cards) {
      if (!card.schema) continue;
      const auto& fs = card.schema->fields;
      double xyz[3] = {0, 0, 0};
      int coord[3] = {-1, -1, -1};
      for (std::size_t k = 0; k < fs.size(); ++k) {
        if (fs[k].unused) continue;
        auto it = p->roles.find(fs[k].name);
        if (it == p->roles.end()) continue;
        Value& v = rec.values[card.first + k];
        const int role = it->second;
        if (role < 8) {
          const std::int64_t off = t.offset[static_cast<std::size_t>(role)];
          if (off == 0 || v.kind != Value::Kind::Int || v.i <= 0) continue;
          if ((off > 0 && v.i > std::numeric_limits<std::int64_t>::max() - off) ||
              (off < 0 && v.i + off <= 0)) {
            diag.error({deck.file(rec.file), static_cast<int>(card.line)}, rec.keyword(), fs[k].name,
                       fmt::format("field {}: ID {} with the *INCLUDE_TRANSFORM offset {} (at {}:{}) leaves the range of IDs",
                                   fs[k].name, v.i, off, t.where.file, t.where.line));
            continue;
          }
          v.i += off;
          continue;
        }
        if (v.kind != Value::Kind::Real) continue;
        v.r *= factor(role, v.r);
        if (role == kCoord) {
          const int axis = fs[k].name == "X" ? 0 : fs[k].name == "Y" ? 1 : 2;
          xyz[axis] = v.r;
          coord[axis] = static_cast<int>(k);
        }
      }
      if (t.affine && (coord[0] >= 0 || coord[1] >= 0 || coord[2] >= 0)) {
        for (int i = 0; i < 3; ++i) {
          const double x = t.a[i][0] * xyz[0] + t.a[i][1] * xyz[1] + t.a[i][2] * xyz[2] + t.a[i][3];
          if (coord[i] >= 0) {
            rec.values[card.first + static_cast<std::size_t>(coord[i])].r = x;
          } else {
            // A blank coordinate (0 by default) that the transformation moves: give it the value.
            for (std::size_t k = 0; k < fs.size(); ++k)
              if (!fs[k].unused && fs[k].name == (i == 0 ? "X" : i == 1 ? "Y" : "Z")) {
                Value& v = rec.values[card.first + k];
                v.kind = Value::Kind::Real;
                v.r = x;
                v.defaulted = false;
              }
          }
        }
      }
    }
  }
}

}  // namespace pontoon::keyword
