// SPDX-License-Identifier: MIT
/// @file
/// @brief Deck files as found in the field: include identity and repeat limits, files that are
/// not regular files, CR-only line endings, control characters, empty and Windows-style includes.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

#include "test_util.hpp"

using namespace pontoon;
using namespace pontoon::keyword;
using namespace pontoon::keyword::test;

namespace {

class DeckFiles : public SchemaFixture {
 protected:
  static const Diagnostic* with(const Diagnostics& d, const std::string& text) {
    for (const auto& x : d.items())
      if (x.message.find(text) != std::string::npos) return &x;
    return nullptr;
  }
  static std::size_t records(const Deck& deck, const std::string& kw) {
    std::size_t n = 0;
    for (const auto& r : deck.records) n += r.keyword() == kw;
    return n;
  }
};

struct EnvVar {
  EnvVar(const char* n, const char* v) : name(n) { setenv(n, v, 1); }
  ~EnvVar() { unsetenv(name); }
  const char* name;
};

}  // namespace

// A hard link to the including file is the same file: the cycle is found by (device, inode).
TEST_F(DeckFiles, IncludeCycleThroughHardLink) {
  dir_.write("a.k", "*NODE\n       1\n*INCLUDE\nlink.k\n");
  ASSERT_EQ(::link(dir_.file("a.k").c_str(), dir_.file("link.k").c_str()), 0);
  Diagnostics d;
  Deck deck = read("*INCLUDE\na.k\n", d);
  const Diagnostic* cyc = with(d, "include cycle");
  ASSERT_NE(cyc, nullptr) << all(d);
  EXPECT_EQ(cyc->severity, Severity::Error);
  EXPECT_EQ(cyc->loc.file, dir_.file("a.k"));
  EXPECT_EQ(cyc->loc.line, 4);
  EXPECT_EQ(records(deck, "*NODE"), 1u);
}

// The same file included twice side by side is not a cycle (a library file used twice).
TEST_F(DeckFiles, SameFileTwiceIsNoCycle) {
  dir_.write("n.k", "*NODE\n       1\n");
  Diagnostics d;
  Deck deck = read("*INCLUDE\nn.k\n*INCLUDE\nn.k\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(records(deck, "*NODE"), 2u);
}

// A tree that re-reads one file 2^20 times stops at the read limit with one clear error.
TEST_F(DeckFiles, RepeatedIncludesAreLimited) {
  const int depth = 20;
  auto name = [](int k) { return fmt::format("l{}.k", k); };
  for (int k = 0; k < depth; ++k) dir_.write(name(k), fmt::format("*INCLUDE\n{0}\n*INCLUDE\n{0}\n", name(k + 1)));
  dir_.write(name(depth), "*HOURGLASS\n         1\n");
  Diagnostics d;
  const auto t0 = std::chrono::steady_clock::now();
  Deck deck = read("*INCLUDE\nl0.k\n", d);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Diagnostic* e = with(d, "is read more than 10000 times");
  ASSERT_NE(e, nullptr) << d.items().size() << " diagnostics";
  EXPECT_EQ(e->severity, Severity::Error);
  EXPECT_EQ(e->keyword, "*INCLUDE");
  EXPECT_NE(e->message.find("PONTOON_MAX_INCLUDE_READS"), std::string::npos);
  EXPECT_EQ(records(deck, "*HOURGLASS"), 10000u);
  EXPECT_LT(s, 20.0) << "reading took " << s << " s";

  EnvVar env("PONTOON_MAX_INCLUDE_READS", "3");
  Diagnostics d2;
  Deck deck2 = read("*INCLUDE\nl18.k\n", d2);
  EXPECT_NE(with(d2, "is read more than 3 times"), nullptr) << all(d2);
  EXPECT_EQ(records(deck2, "*HOURGLASS"), 3u);
}

// A directory, a FIFO (never opened: reading it would block) and a device, as an include or as
// the deck: said what they are.
TEST_F(DeckFiles, NotRegularFiles) {
  std::filesystem::create_directories(dir_.file("adir"));
  ASSERT_EQ(::mkfifo(dir_.file("fifo.k").c_str(), 0600), 0);
  Diagnostics d;
  read("*INCLUDE\nadir\n*INCLUDE\nfifo.k\n*INCLUDE\n/dev/null\n", d);
  const Diagnostic* dir = with(d, "is a directory");
  ASSERT_NE(dir, nullptr) << all(d);
  EXPECT_EQ(dir->loc.line, 2);
  EXPECT_NE(dir->message.find("'adir'"), std::string::npos) << dir->message;
  const Diagnostic* fifo = with(d, "is not a regular file (a FIFO)");
  ASSERT_NE(fifo, nullptr) << all(d);
  EXPECT_EQ(fifo->loc.line, 4);
  const Diagnostic* dev = with(d, "is not a regular file (a device)");
  ASSERT_NE(dev, nullptr) << all(d);
  EXPECT_EQ(dev->loc.line, 6);
  EXPECT_EQ(with(d, "not found"), nullptr) << all(d);

  for (auto [path, what] : {std::pair<std::string, std::string>{dir_.file("adir"), "the deck file is a directory"},
                            {dir_.file("fifo.k"), "the deck file is not a regular file (a FIFO)"},
                            {dir_.file("none.k"), "the deck file does not exist"}}) {
    Diagnostics dm;
    read_deck(path, reg_, dm);
    ASSERT_EQ(dm.error_count(), 1u) << all(dm);
    EXPECT_EQ(dm.items()[0].message, what);
    EXPECT_EQ(dm.items()[0].loc.file, path);
  }
}

// CR-only (old Mac), CRLF and LF endings give the same lines and line numbers.
TEST_F(DeckFiles, LineEndings) {
  for (const char* eol : {"\r", "\r\n", "\n"}) {
    std::string text = std::string("*NODE") + eol + "       1     1.0" + eol + "       2     2.0" + eol +
                       "*NODE" + eol + "       x" + eol;
    Diagnostics d;
    Deck deck = read(text, d);
    ASSERT_EQ(records(deck, "*NODE"), 2u) << "EOL " << (eol[0] == '\r' ? (eol[1] ? "CRLF" : "CR") : "LF");
    const Record* n = find(deck, "*NODE");
    ASSERT_EQ(n->cards.size(), 2u);
    EXPECT_EQ(deck.card(*n, 1).loc().line, 3);
    EXPECT_DOUBLE_EQ(deck.card(*n, 1).real("X"), 2.0);
    const Diagnostic* e = with(d, "text 'x'");
    ASSERT_NE(e, nullptr) << all(d);
    EXPECT_EQ(e->loc.line, 5);
  }
}

// Control characters of the deck reach messages escaped (\x07), never raw.
TEST_F(DeckFiles, ControlCharactersEscaped) {
  Diagnostics d;
  read("*NODE\n       1   \x07\x1b[2J\n*UNKNOWN_\x07KEY\n", d);
  ASSERT_GE(d.items().size(), 2u) << all(d);
  for (const auto& x : d.items())
    for (const std::string* s : {&x.message, &x.keyword, &x.field, &x.loc.file})
      for (char c : *s) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') << x.to_string();
  EXPECT_NE(with(d, "\\x07\\x1b[2J"), nullptr) << all(d);
  bool kw = false;
  for (const auto& x : d.items()) kw = kw || x.keyword == "*UNKNOWN_\\x07KEY";
  EXPECT_TRUE(kw) << all(d);
}

// Failures outside deck reading (I/O errors naming a path from the deck) are escaped too.
TEST(Printable, ErrorMessagesEscapeControlCharacters) {
  const Error e(std::string("cannot create out/\x1b[2Jd3hsp: Permission denied\nline two\tend"));
  EXPECT_STREQ(e.what(), "cannot create out/\\x1b[2Jd3hsp: Permission denied\nline two\tend");
  EXPECT_EQ(printable("plain"), "plain");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
}

// An *INCLUDE whose file names are all commented out is an empty include (LS-DYNA reads it).
TEST_F(DeckFiles, IncludeWithOnlyComments) {
  Diagnostics d;
  Deck deck = read("*INCLUDE\n$ old.k\n$ older.k\n*NODE\n       1\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  const Diagnostic* w = with(d, "nothing is included");
  ASSERT_NE(w, nullptr) << all(d);
  EXPECT_EQ(w->severity, Severity::Warning);
  EXPECT_EQ(w->loc.line, 1);
  EXPECT_EQ(records(deck, "*NODE"), 1u);
}

// Windows separators in include names and include paths are read as '/'.
TEST_F(DeckFiles, BackslashIncludePaths) {
  dir_.write("sub/part.k", "*NODE\n       1\n");
  dir_.write("lib/inner/e.k", "*NODE\n       2\n");
  Diagnostics d;
  Deck deck = read("*INCLUDE\nsub\\part.k\n*INCLUDE_PATH_RELATIVE\nlib\\inner\n*INCLUDE\ne.k\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(records(deck, "*NODE"), 2u);
}
