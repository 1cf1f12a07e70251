// SPDX-License-Identifier: MIT
/// @file
/// @brief `pontoon format DECK [--fixed|--long|--i10|--free] [-o OUT]`: write the deck back
/// normalised (includes expanded, parameters substituted); the result reads to the same model.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "keyword/writer.hpp"

namespace pontoon::app {

int cmd_format(int argc, char** argv) {
  const char* usage = "pontoon format DECK [--fixed|--long|--i10|--free] [-o OUT]";
  keyword::Format fmt = keyword::Format::Fixed;
  std::string path, out_path;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--fixed") fmt = keyword::Format::Fixed;
    else if (a == "--long") fmt = keyword::Format::Long;
    else if (a == "--i10") fmt = keyword::Format::I10;
    else if (a == "--free") fmt = keyword::Format::Free;
    else if (a == "-o" || a == "--output") {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "format: %s needs a file name\nusage: %s\n", a.c_str(), usage);
        return 2;
      }
      out_path = argv[++k];
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "format: unknown option %s\nusage: %s\n", a.c_str(), usage);
      return 2;
    } else if (path.empty()) {
      path = a;
    } else {
      std::fprintf(stderr, "format: more than one deck given\nusage: %s\n", usage);
      return 2;
    }
  }
  if (path.empty()) {
    std::fprintf(stderr, "format: no deck given\nusage: %s\n", usage);
    return 2;
  }
  Diagnostics diag;
  keyword::Deck deck = load_deck(path, diag);
  print_diagnostics(diag, stderr);
  if (diag.has_errors()) {
    std::fprintf(stderr, "format: %s has errors; nothing written\n", path.c_str());
    return 2;
  }
  if (out_path.empty() || out_path == "-") {
    std::ostringstream s;
    keyword::write_deck(deck, s, fmt);
    const std::string text = s.str();
    std::fwrite(text.data(), 1, text.size(), stdout);
    return 0;
  }
  std::ofstream f(out_path, std::ios::binary);
  if (!f) {
    std::fprintf(stderr, "format: cannot write %s\n", out_path.c_str());
    return 2;
  }
  keyword::write_deck(deck, f, fmt);
  f.close();
  if (!f) {
    std::fprintf(stderr, "format: error writing %s\n", out_path.c_str());
    return 2;
  }
  return 0;
}

}  // namespace pontoon::app
