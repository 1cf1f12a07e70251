// SPDX-License-Identifier: MIT
/// @file
/// @brief libFuzzer harness: the input bytes are a deck; read it from memory and build the model.
///
/// read_deck_text() and build_model() never throw for bad input (deck.hpp, builder.hpp): every
/// problem is a diagnostic. So nothing is caught here: an exception that escapes (std::bad_alloc
/// included), a crash, a leak, a hang or a sanitizer report is a finding. The deck is named
/// `fuzz.k` in an empty private directory, so relative includes are "not found" and a deck that
/// includes itself exercises the cycle check without touching other files.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/diagnostics.hpp"
#include "keyword/deck.hpp"
#include "keyword/schema.hpp"
#include "model/builder.hpp"

namespace {

const pontoon::keyword::SchemaRegistry* g_schemas = nullptr;
std::string g_dir;
std::string g_name;

void remove_dir() { rmdir(g_dir.c_str()); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  g_schemas = &pontoon::keyword::SchemaRegistry::builtin();
  const char* tmp = std::getenv("TMPDIR");
  std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/pontoon-fuzz-XXXXXX";
  if (!mkdtemp(tmpl.data())) {
    std::perror("fuzz_deck: mkdtemp");
    std::abort();
  }
  g_dir = tmpl;
  g_name = g_dir + "/fuzz.k";
  std::atexit(remove_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pontoon::Diagnostics diag;
  const pontoon::keyword::Deck deck = pontoon::keyword::read_deck_text(text, g_name, *g_schemas, diag);
  const pontoon::model::Model model = pontoon::model::build_model(deck, diag);
  (void)model;
  return 0;
}
