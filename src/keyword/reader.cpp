// SPDX-License-Identifier: MIT
/// @file
/// @brief The generic keyword reader: splits a deck into blocks, expands includes and
///        parameters, and reads every card against its XML schema (see docs/input-format.md).
///
/// The only keywords known by name here are the reader directives *KEYWORD, *TITLE,
/// *INCLUDE*, *PARAMETER*, *COMMENT and *END; every other layout comes from the registry.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fmt/format.h>
#include <unordered_map>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "keyword/deck.hpp"
#include "keyword/expression.hpp"
#include "keyword/lexer.hpp"
#include "keyword/limits.hpp"
#include "keyword/predicate.hpp"
#include "keyword/transform.hpp"
#include "keyword/writer.hpp"

namespace pontoon::keyword {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 64;

struct LineRef {
  std::string_view text;
  std::uint32_t no = 0;
};

/// One keyword block as found in the text: its keyword line and data lines (comments removed).
struct Block {
  std::string name;     ///< upper case, without '*' and format suffix
  std::string written;  ///< "*NAME"
  Format format = Format::Fixed;
  bool suffix = false;  ///< a '+', '-' or '%' suffix was given
  std::vector<std::string> tokens;  ///< further tokens of the keyword line
  std::uint32_t line = 0;
  std::vector<LineRef> lines;
};

/// The file being read.
struct FileCtx {
  std::uint32_t index = 0;
  std::string path;  ///< as shown in messages
  std::string dir;   ///< directory for relative includes
  Format format = Format::Fixed;
  bool master = false;
  int depth = 0;
};

/// The bytes of a file: memory-mapped when possible (no copy, no zero fill), else read.
class FileText {
 public:
  FileText() = default;
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;
  ~FileText() {
    if (map_) ::munmap(map_, size_);
  }
  bool open(const std::string& path);
  std::string_view view() const { return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(buf_); }

 private:
  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string buf_;
};

bool read_whole_fd(int fd, std::string& out);

/// Ask for transparent huge pages on a large, not yet touched buffer: a million-row table
/// otherwise spends much of its time in page faults. A hint only; errors are ignored.
void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = 2u << 20;
  if (bytes < 4 * kHuge) return;
  std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

bool FileText::open(const std::string& path) {
  // O_NONBLOCK: a FIFO swapped in after the type check must not block the reader.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return false;
  }
  if (st.st_size > 0) {
    size_ = static_cast<std::size_t>(st.st_size);
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      ::close(fd);
      ::madvise(p, size_, MADV_SEQUENTIAL);
      map_ = p;
      return true;
    }
    size_ = 0;
  }
  bool ok = read_whole_fd(fd, buf_);
  ::close(fd);
  return ok;
}

bool read_whole_fd(int fd, std::string& out) {
  out.clear();
  char buf[1 << 16];
  while (true) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    out.append(buf, static_cast<std::size_t>(n));
  }
}

/// What a path is, for messages: "" for a regular file, else why it cannot be read as a deck.
std::string not_a_deck_file(const std::string& path, struct stat* out = nullptr) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return "does not exist";
    return std::strerror(errno);
  }
  if (out) *out = st;
  if (S_ISREG(st.st_mode)) return {};
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (S_ISFIFO(st.st_mode)) return "is not a regular file (a FIFO)";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is not a regular file (a device)";
  if (S_ISSOCK(st.st_mode)) return "is not a regular file (a socket)";
  return "is not a regular file";
}

/// Identity of a file (device, inode): hard links and different spellings of a path compare equal.
using FileId = std::pair<std::uint64_t, std::uint64_t>;
struct FileIdHash {
  std::size_t operator()(const FileId& f) const { return std::hash<std::uint64_t>()(f.first * 1000003u ^ f.second); }
};

std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty()) return fs::path(name).lexically_normal().string();
  return (fs::path(dir) / name).lexically_normal().string();
}

std::string dir_of(const std::string& path) { return fs::path(path).parent_path().string(); }

const char* type_word(FieldType t) {
  switch (t) {
    case FieldType::Int: return "an integer";
    case FieldType::Real: return "a real";
    case FieldType::String: return "a text";
  }
  return "a";
}

class Reader;

/// Field values of the block read so far, for `when` conditions.
class BlockContext final : public PredicateContext {
 public:
  BlockContext(const Deck& deck, const Record& rec) : deck_(deck), rec_(rec) {}
  std::optional<PredicateValue> field(std::string_view name) const override {
    for (auto it = rec_.cards.rbegin(); it != rec_.cards.rend(); ++it) {
      const auto& fs = it->schema->fields;
      for (std::size_t k = 0; k < fs.size(); ++k) {
        if (fs[k].unused || fs[k].name != name) continue;
        return to_value(fs[k], rec_.values[it->first + k]);
      }
    }
    // Not read (its card is absent): the schema default.
    if (rec_.schema) {
      auto from_card = [&](const CardSchema& c) -> std::optional<PredicateValue> {
        for (const auto& f : c.fields)
          if (!f.unused && f.name == name) return to_value(f, Value{});
        return std::nullopt;
      };
      for (const auto& o : rec_.schema->options)
        for (const auto& c : o.cards)
          if (auto v = from_card(c)) return v;
      for (const auto& g : rec_.schema->groups)
        for (const auto& c : g.cards)
          if (auto v = from_card(c)) return v;
    }
    return std::nullopt;
  }
  bool option(std::string_view name) const override { return rec_.has_option(name); }
  std::optional<std::string_view> next_line() const override {
    if (!next_) return std::nullopt;
    return *next_;
  }
  void set_next_line(const std::string_view* l) { next_ = l; }

 private:
  PredicateValue to_value(const FieldSchema& f, const Value& v) const {
    PredicateValue p;
    switch (v.kind) {
      case Value::Kind::Int: p.number = static_cast<double>(v.i); break;
      case Value::Kind::Real: p.number = v.r; break;
      case Value::Kind::String:
        p.is_text = true;
        p.text = deck_.string(v.s);
        break;
      case Value::Kind::Blank:
        if (f.type == FieldType::String) {
          p.is_text = true;
          p.text = f.default_text.value_or("");
        } else {
          p.number = f.default_number.value_or(0.0);
        }
        break;
    }
    return p;
  }
  const Deck& deck_;
  const Record& rec_;
  const std::string_view* next_ = nullptr;
};

class Reader {
 public:
  Reader(Deck& deck, const SchemaRegistry& reg, Diagnostics& diag, const ReadOptions& opts)
      : deck_(deck), reg_(reg), diag_(diag), opts_(opts) {}

  void read_master(const std::string& path, const std::string* text) {
    FileText file;
    std::string_view view;
    struct stat st {};
    const std::string why = not_a_deck_file(path, &st);
    if (text) {
      view = *text;
    } else {
      if (!why.empty()) {
        diag_.error({path, 0}, "", "", fmt::format("the deck file {}", why));
        return;
      }
      if (!file.open(path)) {
        diag_.error({path, 0}, "", "", fmt::format("cannot read the deck file: {}", std::strerror(errno)));
        return;
      }
      view = file.view();
    }
    master_dir_ = dir_of(path);
    FileCtx ctx;
    ctx.index = file_index(path);
    ctx.path = path;
    ctx.dir = master_dir_;
    ctx.master = true;
    if (why.empty()) stack_.push_back({static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)});
    scopes_.emplace_back();
    read_text(view, ctx);
  }

 private:
  // ---------------------------------------------------------------- files and blocks
  std::uint32_t file_index(const std::string& path) {
    auto it = file_ids_.find(path);
    if (it != file_ids_.end()) return it->second;
    std::uint32_t k = deck_.add_file(path);
    file_ids_.emplace(path, k);
    return k;
  }

  void read_text(std::string_view text, FileCtx& ctx) {
    LineCursor cur(text);
    std::string_view line;
    std::uint32_t no = 0;
    Block blk;
    // Room for the data lines of the largest block without regrowing (pages are only touched
    // as lines are added, so the estimate costs address space, not memory).
    blk.lines.reserve(text.size() / 48 + 16);
    bool in_block = false;
    bool warned_orphan = false;
    while (cur.next(line, no)) {
      if (!line.empty() && line[0] == '$') continue;
      if (!line.empty() && line[0] == '*') {
        if (in_block && !process(blk, ctx)) return;
        start_block(blk, line, no, ctx);
        in_block = true;
        continue;
      }
      if (!in_block) {
        if (!warned_orphan && !trim(line).empty()) {
          diag_.ignored({ctx.path, static_cast<int>(no)}, "", "", "data line before the first keyword ignored");
          warned_orphan = true;
        }
        continue;
      }
      blk.lines.push_back({line, no});
    }
    if (in_block) process(blk, ctx);
  }

  void start_block(Block& blk, std::string_view line, std::uint32_t no, const FileCtx& ctx) {
    blk.lines.clear();
    blk.tokens.clear();
    blk.line = no;
    blk.format = ctx.format;
    blk.suffix = false;
    std::string_view rest = trim_right(line.substr(1));
    std::size_t e = 0;
    while (e < rest.size() && !is_blank_char(rest[e])) ++e;
    std::string_view name = rest.substr(0, e);
    auto apply_suffix = [&](char c) {
      blk.suffix = true;
      blk.format = c == '+' ? Format::Long : (c == '-' ? Format::Fixed : Format::I10);
    };
    while (!name.empty() && (name.back() == '+' || name.back() == '-' || name.back() == '%')) {
      apply_suffix(name.back());
      name.remove_suffix(1);
    }
    std::string_view toks = rest.substr(e);
    while (!toks.empty()) {
      toks = trim(toks);
      std::size_t k = 0;
      while (k < toks.size() && !is_blank_char(toks[k])) ++k;
      std::string_view t = toks.substr(0, k);
      if (t == "+" || t == "-" || t == "%") apply_suffix(t[0]);
      else if (!t.empty()) blk.tokens.push_back(to_upper(t));
      toks = toks.substr(k);
    }
    blk.name = to_upper(name);
    blk.written = "*" + blk.name;
  }

  /// Handle one block; false when reading of this file stops (*END).
  bool process(Block& blk, FileCtx& ctx) {
    const std::string& n = blk.name;
    if (n == "END") {
      directive(blk, ctx);
      return false;
    }
    if (n == "KEYWORD") {
      if (ctx.master) {
        for (const auto& t : blk.tokens) {
          if (t == "LONG=Y") ctx.format = Format::Long;
          else if (t == "LONG=S" || t == "LONG=K" || t == "LONG=N") ctx.format = Format::Fixed;
          else if (t == "I10=Y") ctx.format = Format::I10;
        }
        deck_format_ = ctx.format;
      }
      directive(blk, ctx);
      return true;
    }
    if (n == "TITLE") {
      if (!blk.lines.empty() && deck_.title.empty()) deck_.title = std::string(trim(blk.lines[0].text));
      directive(blk, ctx);
      return true;
    }
    if (n == "COMMENT") {
      directive(blk, ctx);
      return true;
    }
    if (n == "INCLUDE" || n == "INCLUDE_PATH" || n == "INCLUDE_PATH_RELATIVE") {
      directive(blk, ctx);
      include(blk, ctx);
      return true;
    }
    if (n == "DEFINE_TRANSFORMATION" || n == "DEFINE_TRANSFORMATION_TITLE") {
      // Used by the reader for *INCLUDE_TRANSFORM: kept as a directive, read with diagnostics.
      directive(blk, ctx);
      Record& rec = deck_.records.back();
      if (rec.schema) {
        rec.values.clear();
        rec.cards.clear();
        read_cards(rec, blk, ctx, false);
      }
      return true;
    }
    if (n == "INCLUDE_TRANSFORM") {
      directive(blk, ctx);
      include_transform(blk, ctx);
      return true;
    }
    if (n.rfind("INCLUDE_", 0) == 0) {
      directive(blk, ctx);
      diag_.ignored(loc(ctx, blk.line), blk.written, "",
                    "this include variant is not supported: the file is not read");
      return true;
    }
    if (n == "PARAMETER" || n == "PARAMETER_LOCAL") {
      directive(blk, ctx);
      parameters(blk, ctx, n == "PARAMETER_LOCAL");
      return true;
    }
    if (n == "PARAMETER_EXPRESSION" || n == "PARAMETER_EXPRESSION_LOCAL") {
      directive(blk, ctx);
      expressions(blk, ctx, n == "PARAMETER_EXPRESSION_LOCAL");
      return true;
    }
    if (n == "PARAMETER_DUPLICATION") {
      directive(blk, ctx);
      duplication(blk, ctx);
      return true;
    }
    if (n.rfind("PARAMETER_", 0) == 0) {  // other *PARAMETER_ variants: kept, no effect
      directive(blk, ctx);
      return true;
    }
    std::vector<std::string> options;
    const KeywordSchema* ks = reg_.resolve(blk.written, options);
    if (!ks) {
      unknown(blk, ctx);
      return true;
    }
    Record& rec = new_record(blk, ctx, ks, std::move(options));
    read_cards(rec, blk, ctx, false);
    return true;
  }

  SourceLoc loc(const FileCtx& ctx, std::uint32_t line) const { return {ctx.path, static_cast<int>(line)}; }

  Record& new_record(const Block& blk, const FileCtx& ctx, const KeywordSchema* ks, std::vector<std::string> options) {
    Record& rec = deck_.records.emplace_back();
    rec.schema = ks;
    rec.written_as = blk.written;
    rec.options = std::move(options);
    rec.file = ctx.index;
    rec.line = blk.line;
    rec.format = blk.format;
    return rec;
  }

  static void keep_raw(Record& rec, const Block& blk) {
    rec.raw_lines.reserve(blk.lines.size());
    for (const auto& l : blk.lines) rec.raw_lines.emplace_back(l.text);
  }

  /// Keep a reader directive as a record (values read quietly when a schema exists).
  void directive(const Block& blk, const FileCtx& ctx) {
    std::vector<std::string> options;
    const KeywordSchema* ks = reg_.resolve(blk.written, options);
    Record& rec = new_record(blk, ctx, ks, std::move(options));
    rec.directive = true;
    keep_raw(rec, blk);
    if (ks && blk.name != "COMMENT") read_cards(rec, blk, ctx, true);
  }

  void unknown(const Block& blk, const FileCtx& ctx) {
    Record& rec = new_record(blk, ctx, nullptr, {});
    keep_raw(rec, blk);
    std::string msg = "unknown keyword: the block is kept unread";
    // Hint: the longest known prefix, whose options did not match.
    std::string w = blk.written;
    for (std::size_t us = w.rfind('_'); us != std::string::npos && us > 1; us = w.rfind('_', us - 1)) {
      if (const KeywordSchema* k = reg_.find(w.substr(0, us))) {
        std::string opts;
        for (const auto& o : k->options) { if (!opts.empty()) opts += ", "; opts += o.name; }
        msg += fmt::format(" ({} is known; its options are: {})", w.substr(0, us), opts.empty() ? "none" : opts);
        break;
      }
      if (us == 0) break;
    }
    if (opts_.strict) diag_.error(loc(ctx, blk.line), blk.written, "", msg);
    else diag_.ignored(loc(ctx, blk.line), blk.written, "", msg);
  }

  // ---------------------------------------------------------------- includes
  void include(const Block& blk, const FileCtx& ctx) {
    // File names, each possibly continued on following lines with " +".
    std::vector<std::pair<std::string, std::uint32_t>> names;
    std::string cur;
    std::uint32_t cur_line = 0;
    bool cont = false;
    for (const auto& l : blk.lines) {
      std::string_view t = trim_right(l.text);
      bool more = t.size() >= 2 && t.back() == '+' && is_blank_char(t[t.size() - 2]);
      if (more) t = trim_right(t.substr(0, t.size() - 1));
      if (!cont) {
        cur.clear();
        cur_line = l.no;
      }
      cur += std::string(trim(t));
      cont = more;
      if (!more) {
        if (!cur.empty()) names.emplace_back(cur, cur_line);
      }
    }
    if (cont && !cur.empty()) names.emplace_back(cur, cur_line);

    if (blk.name == "INCLUDE_PATH" || blk.name == "INCLUDE_PATH_RELATIVE") {
      // *INCLUDE_PATH: relative directories are taken from the master file's directory;
      // *INCLUDE_PATH_RELATIVE: from the directory of the file holding the keyword.
      const std::string& base = blk.name == "INCLUDE_PATH" ? master_dir_ : ctx.dir;
      for (auto& [p, line] : names) {
        std::replace(p.begin(), p.end(), '\\', '/');
        fs::path pp(p);
        include_paths_.push_back(pp.is_absolute() ? p : join_path(base, p));
      }
      return;
    }
    if (names.empty()) {
      // LS-DYNA reads an *INCLUDE whose file-name lines are all comments as an empty include.
      diag_.warning(loc(ctx, blk.line), blk.written, "FILENAME", "no file name (every line is blank or a comment): nothing is included");
      return;
    }
    for (auto& [name, line] : names) read_include(blk, ctx, name, line, nullptr);
  }

  /// Find, check and read one include file. `after` (may be null) runs over the records the
  /// file added (*INCLUDE_TRANSFORM).
  void read_include(const Block& blk, const FileCtx& ctx, std::string name, std::uint32_t line,
                    const std::function<void(std::size_t first_record)>& after) {
    // Windows separators: LS-DYNA decks written on Windows use `sub\part.k`.
    std::replace(name.begin(), name.end(), '\\', '/');
    std::vector<std::string> tried;
    if (fs::path(name).is_absolute()) {
      tried.push_back(name);
    } else {
      tried.push_back(join_path(ctx.dir, name));
      for (const auto& d : include_paths_) tried.push_back(join_path(d, name));
      tried.push_back(join_path(master_dir_, name));
    }
    std::string found, odd, odd_why;
    struct stat st {};
    for (const auto& t : tried) {
      struct stat ts {};
      std::string why = not_a_deck_file(t, &ts);
      if (why.empty()) {
        found = t;
        st = ts;
        break;
      }
      if (odd.empty() && why != "does not exist") odd = t, odd_why = why;
    }
    if (found.empty()) {
      if (!odd.empty()) {
        diag_.error(loc(ctx, line), blk.written, "FILENAME", fmt::format("include file '{}' ({}) {}", name, odd, odd_why));
        return;
      }
      std::string where;
      std::vector<std::string> uniq;
      for (const auto& t : tried)
        if (std::find(uniq.begin(), uniq.end(), t) == uniq.end()) uniq.push_back(t);
      for (const auto& t : uniq) { if (!where.empty()) where += ", "; where += t; }
      diag_.error(loc(ctx, line), blk.written, "FILENAME",
                  fmt::format("include file '{}' not found (looked for {})", name, where));
      return;
    }
    const FileId id{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
    if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
      diag_.error(loc(ctx, line), blk.written, "FILENAME",
                  fmt::format("include file '{}' includes itself (include cycle)", name));
      return;
    }
    if (ctx.depth + 1 > kMaxIncludeDepth) {
      diag_.error(loc(ctx, line), blk.written, "FILENAME",
                  fmt::format("includes nested deeper than {} levels", kMaxIncludeDepth));
      return;
    }
    const std::uint64_t reads = ++reads_[id];
    if (reads > max_include_reads()) {
      if (reads == max_include_reads() + 1)
        diag_.error(loc(ctx, line), blk.written, "FILENAME",
                    fmt::format("include file '{}' is read more than {} times in this deck (set PONTOON_MAX_INCLUDE_READS "
                                "to change the limit); further reads are skipped",
                                name, max_include_reads()));
      return;
    }
    FileText text;
    if (!text.open(found)) {
      diag_.error(loc(ctx, line), blk.written, "FILENAME",
                  fmt::format("cannot read include file '{}': {}", found, std::strerror(errno)));
      return;
    }
    FileCtx sub;
    sub.index = file_index(found);
    sub.path = found;
    sub.dir = dir_of(found);
    sub.format = blk.suffix ? blk.format : deck_format_;
    sub.master = false;
    sub.depth = ctx.depth + 1;
    const std::size_t first = deck_.records.size();
    stack_.push_back(id);
    scopes_.emplace_back();
    read_text(text.view(), sub);
    scopes_.pop_back();
    stack_.pop_back();
    if (after) after(first);
  }

  /// *INCLUDE_TRANSFORM: read the file, then apply offsets, unit factors and TRANID to what it
  /// added. The *DEFINE_TRANSFORMATION must come before (LS-DYNA's rule).
  void include_transform(const Block& blk, const FileCtx& ctx) {
    Record& rec = deck_.records.back();
    if (!rec.schema) return;
    rec.values.clear();
    rec.cards.clear();
    read_cards(rec, blk, ctx, false);  // with diagnostics: the cards matter here
    auto get = [&](const Record& r, std::string_view f, std::uint32_t* line = nullptr) -> const Value* {
      for (const Card& c : r.cards)
        for (std::size_t k = 0; k < c.schema->fields.size(); ++k)
          if (!c.schema->fields[k].unused && c.schema->fields[k].name == f) {
            if (line) *line = c.line;
            return &r.values[c.first + k];
          }
      return nullptr;
    };
    auto num = [](const Value* v, double d) {
      if (!v) return d;
      if (v->kind == Value::Kind::Int) return static_cast<double>(v->i);
      return v->kind == Value::Kind::Real ? v->r : d;
    };
    auto text = [&](const Value* v) { return v && v->kind == Value::Kind::String ? std::string(trim(deck_.string(v->s))) : std::string(); };
    std::uint32_t name_line = blk.line;
    const std::string name = text(get(rec, "FILENAME", &name_line));
    if (name.empty()) return;  // reported by read_cards (FILENAME is required)
    IncludeTransform t;
    t.where = loc(ctx, blk.line);
    static const char* offs[8] = {"IDNOFF", "IDEOFF", "IDPOFF", "IDMOFF", "IDSOFF", "IDFOFF", "IDDOFF", "IDROFF"};
    for (int k = 0; k < 8; ++k) {
      const Value* v = get(rec, offs[k]);
      t.offset[static_cast<std::size_t>(k)] = v && v->kind == Value::Kind::Int ? v->i : 0;
    }
    bool ok = true;
    auto fct = [&](const char* f) {
      std::uint32_t line = blk.line;
      const double x = num(get(rec, f, &line), 1.0);
      if (!(std::isfinite(x) && x >= 0)) {
        diag_.error(loc(ctx, line), blk.written, f, fmt::format("field {}: factor {} must be positive (0 means 1)", f, x));
        ok = false;
      }
      return x == 0 ? 1.0 : x;
    };
    t.fctmas = fct("FCTMAS");
    t.fcttim = fct("FCTTIM");
    t.fctlen = fct("FCTLEN");
    for (const char* f : {"PREFIX", "SUFFIX"})
      if (!text(get(rec, f)).empty())
        diag_.ignored(loc(ctx, blk.line), blk.written, f, fmt::format("field {}: titles are not changed ({} is not applied)", f, f));
    if (std::string tem = text(get(rec, "FCTTEM")); !tem.empty() && tem != "1.0" && tem != "1" && tem != "0")
      diag_.ignored(loc(ctx, blk.line), blk.written, "FCTTEM",
                    fmt::format("field FCTTEM: temperature conversion '{}' is not applied (no temperature is simulated)", tem));
    if (num(get(rec, "INCOUT1"), 0) == 1)
      diag_.ignored(loc(ctx, blk.line), blk.written, "INCOUT1", "field INCOUT1: DYNA.INC (the transformed data) is not written");
    std::uint32_t tran_line = blk.line;
    const double tranid = num(get(rec, "TRANID", &tran_line), 0);
    if (tranid != 0 && !transformation(static_cast<std::int64_t>(tranid), t, loc(ctx, tran_line), blk.written)) ok = false;
    if (!ok) return;
    read_include(blk, ctx, name, name_line, [&](std::size_t first) { apply_include_transform(deck_, first, t, diag_); });
  }

  /// Compose *DEFINE_TRANSFORMATION `id` (read earlier) into `t`: SCALE, ROTATE and TRANSL, in
  /// the order given; the other options are refused.
  bool transformation(std::int64_t id, IncludeTransform& t, const SourceLoc& at, const std::string& kw) {
    const Record* def = nullptr;
    for (const Record& r : deck_.records)
      if (r.schema && r.keyword() == "*DEFINE_TRANSFORMATION") {
        for (const Card& c : r.cards)
          for (std::size_t k = 0; k < c.schema->fields.size(); ++k)
            if (c.schema->fields[k].name == "TRANID" && r.values[c.first + k].kind == Value::Kind::Int &&
                r.values[c.first + k].i == id)
              def = &r;
      }
    if (!def) {
      diag_.error(at, kw, "TRANID", fmt::format("field TRANID: *DEFINE_TRANSFORMATION {} is not defined before this keyword", id));
      return false;
    }
    double A[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    bool ok = true;
    for (const Card& c : def->cards) {
      if (c.schema->name != "op") continue;
      std::string op;
      double a[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (std::size_t k = 0; k < c.schema->fields.size(); ++k) {
        const auto& f = c.schema->fields[k];
        const Value& v = def->values[c.first + k];
        if (f.name == "OPTION" && v.kind == Value::Kind::String) op = to_upper(trim(deck_.string(v.s)));
        else if (f.name.size() == 2 && f.name[0] == 'A') a[f.name[1] - '0'] = v.kind == Value::Kind::Real ? v.r : v.kind == Value::Kind::Int ? static_cast<double>(v.i) : 0.0;
      }
      if (op.empty()) continue;
      double B[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
      const SourceLoc here{deck_.file(def->file), static_cast<int>(c.line)};
      if (op == "TRANSL") {
        for (int i = 0; i < 3; ++i) B[i][3] = a[i + 1];
      } else if (op == "SCALE") {
        for (int i = 0; i < 3; ++i) B[i][i] = a[i + 1] == 0 ? 1.0 : a[i + 1];
      } else if (op == "ROTATE") {
        double d[3] = {a[1], a[2], a[3]};
        const double nrm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (nrm == 0) {
          diag_.error(here, "*DEFINE_TRANSFORMATION", "A1",
                      "ROTATE with a zero direction A1..A3 (the form by nodes) is not supported");
          ok = false;
          continue;
        }
        for (double& x : d) x /= nrm;
        const double th = a[7] * M_PI / 180.0, c0 = std::cos(th), s0 = std::sin(th);
        // Rodrigues' rotation about the axis through (A4, A5, A6).
        const double R[3][3] = {{c0 + d[0] * d[0] * (1 - c0), d[0] * d[1] * (1 - c0) - d[2] * s0, d[0] * d[2] * (1 - c0) + d[1] * s0},
                                {d[1] * d[0] * (1 - c0) + d[2] * s0, c0 + d[1] * d[1] * (1 - c0), d[1] * d[2] * (1 - c0) - d[0] * s0},
                                {d[2] * d[0] * (1 - c0) - d[1] * s0, d[2] * d[1] * (1 - c0) + d[0] * s0, c0 + d[2] * d[2] * (1 - c0)}};
        const double p[3] = {a[4], a[5], a[6]};
        for (int i = 0; i < 3; ++i) {
          B[i][3] = p[i];
          for (int j = 0; j < 3; ++j) {
            B[i][j] = R[i][j];
            B[i][3] -= R[i][j] * p[j];
          }
        }
      } else {
        diag_.error(here, "*DEFINE_TRANSFORMATION", "OPTION",
                    fmt::format("field OPTION: {} is not supported (SCALE, ROTATE and TRANSL are)", op));
        ok = false;
        continue;
      }
      double C[3][4];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
          C[i][j] = (j == 3 ? B[i][3] : 0.0);
          for (int k = 0; k < 3; ++k) C[i][j] += B[i][k] * A[k][j];
        }
      std::memcpy(A, C, sizeof A);
    }
    t.affine = true;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) t.a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = A[i][j];
    return ok;
  }

  // ---------------------------------------------------------------- parameters
  const Parameter* find_parameter(std::string_view name) const {
    std::string key = to_upper(trim(name));
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
      auto f = it->find(key);
      if (f != it->end()) return &f->second;
    }
    auto g = global_.find(key);
    return g == global_.end() ? nullptr : &g->second;
  }

  /// *PARAMETER_DUPLICATION DFLAG (LS-DYNA): 1 warn and keep the first definition (the
  /// default), 2 warn and take the new one, 3 error (the first is kept), 4 take the new one
  /// silently, 5 keep the first silently. It applies to definitions after it.
  void duplication(const Block& blk, const FileCtx& ctx) {
    std::uint32_t line = blk.line;
    std::string_view t;
    for (const auto& l : blk.lines)
      if (!trim(l.text).empty()) {
        line = l.no;
        const std::size_t comma = l.text.find(',');
        t = trim(l.text.substr(0, comma == std::string_view::npos ? std::min<std::size_t>(10, l.text.size()) : comma));
        break;
      }
    std::int64_t f = 1;
    if (!t.empty()) {
      NumStatus st = parse_int(t, f);
      if (st != NumStatus::Ok || f < 0 || f > 5) {
        diag_.error(loc(ctx, line), blk.written, "DFLAG",
                    fmt::format("field DFLAG: '{}' is not 1 (warn, keep the first), 2 (warn, take the new), 3 (error), "
                                "4 (take the new silently) or 5 (keep the first silently)", t));
        return;
      }
    }
    dup_flag_ = f == 0 ? 1 : static_cast<int>(f);
  }

  void define_parameter(const std::string& name, Parameter p, bool local, const std::string& kw, const std::string& field) {
    std::string key = to_upper(name);
    auto& scope = local && !scopes_.empty() ? scopes_.back() : global_;
    if (auto old = scope.find(key); old != scope.end()) {
      const bool take = dup_flag_ == 2 || dup_flag_ == 4;
      const std::string first = old->second.loc.line > 0
                                    ? fmt::format("{}:{}", old->second.loc.file, old->second.loc.line)
                                    : old->second.loc.file;
      if (dup_flag_ == 1 || dup_flag_ == 2)
        diag_.warning(p.loc, kw, field,
                      fmt::format("parameter {} is defined again (first at {}): the {} definition is used "
                                  "(*PARAMETER_DUPLICATION DFLAG = {})",
                                  name, first, take ? "new" : "first", dup_flag_));
      else if (dup_flag_ == 3)
        diag_.error(p.loc, kw, field,
                    fmt::format("parameter {} is defined again (first at {}); *PARAMETER_DUPLICATION DFLAG = 3 "
                                "makes this an error", name, first));
      if (!take) return;
    }
    if (local && !scopes_.empty()) {
      scopes_.back()[key] = std::move(p);
      return;
    }
    auto sp = spelling_.emplace(key, name).first;
    deck_.parameters[sp->second] = p;
    global_[key] = std::move(p);
  }

  /// Resolve `&name` / `-&name` written as a parameter value.
  bool parameter_reference(std::string_view t, char type, Parameter& p, const FileCtx& ctx, std::uint32_t line,
                           const std::string& kw, const std::string& field) {
    bool neg = t[0] == '-';
    std::string_view name = trim(t.substr(neg ? 2 : 1));
    const Parameter* q = find_parameter(name);
    if (!q) {
      diag_.error(loc(ctx, line), kw, field, fmt::format("field {}: undefined parameter &{}", field, name));
      return false;
    }
    if (type == 'C') {
      p.text = q->type == 'C' ? q->text : format_real(q->number, 0);
      return true;
    }
    if (q->type == 'C') {
      double d = 0.0;
      if (parse_real(trim(q->text), d) != NumStatus::Ok) {
        diag_.error(loc(ctx, line), kw, field,
                    fmt::format("field {}: character parameter &{} = '{}' is not a number", field, name, q->text));
        return false;
      }
      p.number = d;
    } else {
      p.number = q->number;
    }
    if (neg) p.number = -p.number;
    return true;
  }

  bool parameter_value(std::string_view val, char type, Parameter& p, const FileCtx& ctx, std::uint32_t line,
                       const std::string& kw, const std::string& field, const std::string& name) {
    if (!val.empty() && (val[0] == '&' || (val.size() > 1 && val[0] == '-' && val[1] == '&'))) {
      if (!parameter_reference(val, type, p, ctx, line, kw, field)) return false;
    } else if (type == 'C') {
      p.text = std::string(val);
      return true;
    } else {
      double d = 0.0;
      NumStatus st = parse_real(val, d);
      if (st == NumStatus::Blank) d = 0.0;
      else if (st != NumStatus::Ok) {
        diag_.error(loc(ctx, line), kw, field, fmt::format("field {}: {} '{}' for parameter {}", field, describe(st), val, name));
        return false;
      }
      p.number = d;
    }
    if (type == 'I' && p.number != std::trunc(p.number)) {
      diag_.error(loc(ctx, line), kw, field,
                  fmt::format("field {}: a real in an integer field: '{}' for integer parameter {}", field, val, name));
      return false;
    }
    return true;
  }

  /// Split "R name" into type letter and name; false (with an error) if malformed.
  bool split_prmr(std::string_view prmr, char& type, std::string& name, const FileCtx& ctx, std::uint32_t line,
                  const std::string& kw, const std::string& field) {
    char c = prmr[0];
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c != 'R' && c != 'I' && c != 'C') {
      diag_.error(loc(ctx, line), kw, field,
                  fmt::format("field {}: parameter '{}' must start with its type R, I or C", field, prmr));
      return false;
    }
    type = c;
    name = std::string(trim(prmr.substr(1)));
    if (name.empty()) {
      diag_.error(loc(ctx, line), kw, field, fmt::format("field {}: parameter '{}' has no name", field, prmr));
      return false;
    }
    if (name[0] == '&') name.erase(0, 1);
    return true;
  }

  void parameters(const Block& blk, const FileCtx& ctx, bool local) {
    const std::size_t w = blk.format == Format::Long ? 20 : 10;
    for (const auto& l : blk.lines) {
      std::vector<std::string_view> parts;
      if (l.text.find(',') != std::string_view::npos) {
        std::string_view s = l.text;
        while (true) {
          std::size_t c = s.find(',');
          parts.push_back(trim(s.substr(0, c)));
          if (c == std::string_view::npos) break;
          s = s.substr(c + 1);
        }
      } else {
        std::size_t n = std::max<std::size_t>(8, (l.text.size() + w - 1) / w);
        for (std::size_t k = 0; k < n; ++k)
          parts.push_back(k * w < l.text.size() ? trim(l.text.substr(k * w, w)) : std::string_view{});
      }
      for (std::size_t k = 0; k + 1 <= parts.size(); k += 2) {
        std::string fprm = fmt::format("PRMR{}", k / 2 + 1), fval = fmt::format("VAL{}", k / 2 + 1);
        std::string_view prmr = parts[k];
        std::string_view val = k + 1 < parts.size() ? parts[k + 1] : std::string_view{};
        if (prmr.empty()) {
          if (!val.empty())
            diag_.error(loc(ctx, l.no), blk.written, fprm, fmt::format("field {}: value '{}' without a parameter name", fprm, val));
          continue;
        }
        Parameter p;
        std::string name;
        if (!split_prmr(prmr, p.type, name, ctx, l.no, blk.written, fprm)) continue;
        p.loc = loc(ctx, l.no);
        if (!parameter_value(val, p.type, p, ctx, l.no, blk.written, fval, name)) continue;
        define_parameter(name, std::move(p), local, blk.written, fprm);
      }
    }
  }

  void expressions(const Block& blk, const FileCtx& ctx, bool local) {
    const std::size_t w = blk.format == Format::Long ? 20 : 10;
    for (const auto& l : blk.lines) {
      if (trim(l.text).empty()) continue;
      std::string_view prmr, expr;
      std::size_t comma = l.text.find(',');
      if (comma != std::string_view::npos && comma < w) {
        prmr = trim(l.text.substr(0, comma));
        expr = trim(l.text.substr(comma + 1));
      } else {
        prmr = trim(l.text.substr(0, std::min(w, l.text.size())));
        expr = l.text.size() > w ? trim(l.text.substr(w)) : std::string_view{};
      }
      if (prmr.empty()) {
        diag_.error(loc(ctx, l.no), blk.written, "PRMR", "field PRMR: expression without a parameter name");
        continue;
      }
      Parameter p;
      std::string name;
      if (!split_prmr(prmr, p.type, name, ctx, l.no, blk.written, "PRMR")) continue;
      p.loc = loc(ctx, l.no);
      if (p.type == 'C') {
        p.text = std::string(expr);
      } else {
        if (expr.empty()) {
          diag_.error(loc(ctx, l.no), blk.written, "EXPRESSION", fmt::format("field EXPRESSION: parameter {} has no expression", name));
          continue;
        }
        std::string err;
        ParameterLookup lookup = [&](std::string_view nm, std::string& e) -> std::optional<double> {
          const Parameter* q = find_parameter(nm);
          if (!q) return std::nullopt;
          if (q->type == 'C') {
            double d = 0.0;
            if (parse_real(trim(q->text), d) == NumStatus::Ok) return d;
            e = fmt::format("character parameter {} used in arithmetic", nm);
            return std::nullopt;
          }
          return q->number;
        };
        auto v = evaluate_expression(expr, lookup, err);
        if (!v) {
          diag_.error(loc(ctx, l.no), blk.written, "EXPRESSION",
                      fmt::format("field EXPRESSION: cannot evaluate '{}' for parameter {}: {}", expr, name, err));
          continue;
        }
        p.number = p.type == 'I' ? std::trunc(*v) : *v;
      }
      define_parameter(name, std::move(p), local, blk.written, "PRMR");
    }
  }

  // ---------------------------------------------------------------- cards
  struct CardReader {
    Reader& r;
    Record& rec;
    const FileCtx& ctx;
    const Block& blk;
    bool quiet;
    bool warned_wide = false;

    void error(std::uint32_t line, const FieldSchema& f, std::string msg) {
      if (!quiet) r.diag_.error(r.loc(ctx, line), blk.written, f.name, fmt::format("field {}: {}", f.name, msg));
    }

    void blank(const FieldSchema& f, Value& v, std::uint32_t line) {
      if (f.type == FieldType::String) {
        if (f.default_text) {
          v.kind = Value::Kind::String;
          v.s = r.default_string(f);
          v.defaulted = true;
        }
      } else if (f.default_number) {
        if (f.type == FieldType::Int) {
          v.kind = Value::Kind::Int;
          v.i = static_cast<std::int64_t>(*f.default_number);
        } else {
          v.kind = Value::Kind::Real;
          v.r = *f.default_number;
        }
        v.defaulted = true;
      }
      if (f.required) error(line, f, "required value is blank");
    }

    void number_error(std::uint32_t line, const FieldSchema& f, NumStatus st, std::string_view t, std::string_view via) {
      std::string what;
      switch (st) {
        case NumStatus::Text: what = fmt::format("text '{}' in {} field", t, type_word(f.type)); break;
        case NumStatus::Fraction: what = fmt::format("a real in an integer field: '{}'", t); break;
        case NumStatus::Range: what = fmt::format("number '{}' out of range", t); break;
        default: what = fmt::format("unparsable number '{}'", t); break;
      }
      if (!via.empty()) what += fmt::format(" (from parameter &{})", via);
      error(line, f, std::move(what));
    }

    void check_allowed(const FieldSchema& f, const Value& v, std::uint32_t line) {
      if (f.type == FieldType::String) {
        if (f.allowed_text.empty() || v.kind != Value::Kind::String) return;
        std::string t = to_upper(trim(r.deck_.string(v.s)));
        if (std::find(f.allowed_text.begin(), f.allowed_text.end(), t) != f.allowed_text.end()) return;
        std::string list;
        for (const auto& a : f.allowed_text) { if (!list.empty()) list += " "; list += a; }
        error(line, f, fmt::format("value '{}' is not allowed (allowed: {})", r.deck_.string(v.s), list));
        return;
      }
      if (f.allowed.empty()) return;
      double x = v.kind == Value::Kind::Int ? static_cast<double>(v.i) : v.r;
      if (std::find(f.allowed.begin(), f.allowed.end(), x) != f.allowed.end()) return;
      std::string list;
      for (double a : f.allowed) { if (!list.empty()) list += " "; list += format_real(a, 0); }
      error(line, f, fmt::format("value {} is not allowed (allowed: {})", format_real(x, 0), list));
    }

    void set_number(const FieldSchema& f, Value& v, double d, std::string_view t, std::string_view via,
                    std::uint32_t line) {
      if (f.type == FieldType::Int) {
        if (!std::isfinite(d) || std::fabs(d) >= 9.2e18) return number_error(line, f, NumStatus::Range, t, via);
        if (d != std::trunc(d)) return number_error(line, f, NumStatus::Fraction, t, via);
        v.kind = Value::Kind::Int;
        v.i = static_cast<std::int64_t>(d);
      } else {
        v.kind = Value::Kind::Real;
        v.r = d;
      }
    }

    /// Parse the trimmed text `t` of field `f` into `v`.
    void field(const FieldSchema& f, std::string_view t, Value& v, std::uint32_t line) {
      if (t.empty()) return blank(f, v, line);
      const bool ref = t[0] == '&' || (t[0] == '-' && t.size() > 1 && t[1] == '&');
      if (f.type == FieldType::String) {
        if (ref && t[0] == '&') {
          if (const Parameter* p = r.find_parameter(t.substr(1))) {
            v.kind = Value::Kind::String;
            v.s = r.deck_.add_string(p->type == 'C' ? p->text : format_real(p->number, 0));
            v.from_parameter = true;
            return check_allowed(f, v, line);
          }
        }
        v.kind = Value::Kind::String;
        v.s = r.deck_.add_string(std::string(t));
        return check_allowed(f, v, line);
      }
      if (ref) {
        const bool neg = t[0] == '-';
        std::string_view name = trim(t.substr(neg ? 2 : 1));
        const Parameter* p = r.find_parameter(name);
        if (!p) return error(line, f, fmt::format("undefined parameter &{}", name));
        double d = p->number;
        if (p->type == 'C') {
          NumStatus st = parse_real(trim(p->text), d);
          if (st != NumStatus::Ok) return number_error(line, f, st == NumStatus::Blank ? NumStatus::Text : st, p->text, name);
        }
        if (neg) d = -d;
        v.from_parameter = true;
        set_number(f, v, d, t, name, line);
        if (v.kind != Value::Kind::Blank) check_allowed(f, v, line);
        return;
      }
      if (f.type == FieldType::Int) {
        std::int64_t i = 0;
        NumStatus st = parse_int(t, i);
        if (st != NumStatus::Ok) return number_error(line, f, st, t, {});
        v.kind = Value::Kind::Int;
        v.i = i;
      } else {
        double d = 0.0;
        NumStatus st = parse_real(t, d);
        if (st != NumStatus::Ok) return number_error(line, f, st, t, {});
        v.kind = Value::Kind::Real;
        v.r = d;
      }
      if (!f.allowed.empty()) check_allowed(f, v, line);
    }

    void read(const CardSchema& c, const LineRef& l) {
      Card card;
      card.schema = &c;
      card.first = static_cast<std::uint32_t>(rec.values.size());
      card.line = l.no;
      card.format = rec.format;
      const std::size_t nf = c.fields.size();
      rec.values.resize(rec.values.size() + nf);
      Value* vals = rec.values.data() + card.first;
      std::string_view s = l.text;
      if (s.find(',') != std::string_view::npos && is_free_format_line(c, s, rec.format)) {
        card.format = Format::Free;
        free_format(c, s, vals, l.no);
      } else {
        std::size_t col = 0;
        for (std::size_t k = 0; k < nf; ++k) {
          const FieldSchema& f = c.fields[k];
          std::size_t w = static_cast<std::size_t>(field_width(c, f, rec.format));
          if (!f.unused) {
            std::string_view t = col < s.size() ? trim(s.substr(col, w)) : std::string_view{};
            field(f, t, vals[k], l.no);
          }
          col += w;
        }
        if (s.size() > col && !warned_wide && !quiet && !trim(s.substr(col)).empty()) {
          warned_wide = true;
          r.diag_.ignored(r.loc(ctx, l.no), blk.written, "",
                          fmt::format("characters after column {} ignored (card {}){}", col, c.name,
                                      rec.format == Format::Fixed ? "; long format needs LONG=Y or a '+' suffix" : ""));
        }
      }
      rec.cards.push_back(card);
    }

    void free_format(const CardSchema& c, std::string_view s, Value* vals, std::uint32_t line) {
      std::vector<std::string_view> tok;
      while (true) {
        std::size_t k = s.find(',');
        tok.push_back(trim(s.substr(0, k)));
        if (k == std::string_view::npos) break;
        s = s.substr(k + 1);
      }
      std::size_t t = 0;
      const std::size_t nf = c.fields.size();
      for (std::size_t k = 0; k < nf; ++k) {
        const FieldSchema& f = c.fields[k];
        if (f.unused) {
          t += static_cast<std::size_t>(unused_slots(f));
          continue;
        }
        std::string_view txt = t < tok.size() ? tok[t] : std::string_view{};
        // A text field last on the card takes the rest of the line (it may contain commas).
        if (f.type == FieldType::String && k + 1 == nf && t + 1 < tok.size()) {
          const char* b = tok[t].data();
          const char* e = tok.back().data() + tok.back().size();
          txt = trim(std::string_view(b, static_cast<std::size_t>(e - b)));
          t = tok.size();
        } else {
          ++t;
        }
        field(f, txt, vals[k], line);
      }
      bool extra = false;
      for (; t < tok.size(); ++t) extra = extra || !tok[t].empty();
      if (extra && !quiet)
        r.diag_.ignored(r.loc(ctx, line), blk.written, "", fmt::format("values after the last field of card {} ignored", c.name));
    }

    /// A card that is absent although it is not optional: defaults, or an error if required.
    void missing(const CardSchema& c) {
      const FieldSchema* req = nullptr;
      for (const auto& f : c.fields)
        if (f.required && !f.unused) {
          req = &f;
          break;
        }
      if (req) {
        if (!quiet)
          r.diag_.error(r.loc(ctx, blk.line), blk.written, req->name,
                        fmt::format("card {} is missing (field {} is required)", c.name, req->name));
        return;
      }
      Card card;
      card.schema = &c;
      card.first = static_cast<std::uint32_t>(rec.values.size());
      card.line = blk.line;
      card.format = rec.format;
      rec.values.resize(rec.values.size() + c.fields.size());
      Value* vals = rec.values.data() + card.first;
      for (std::size_t k = 0; k < c.fields.size(); ++k)
        if (!c.fields[k].unused) blank(c.fields[k], vals[k], blk.line);
      rec.cards.push_back(card);
    }

    /// Whether card `c` is to be read, the block's next unread line being `lines[li]`.
    bool wanted(const CardSchema& c, std::size_t li) {
      if (!c.when) return true;
      BlockContext bc(r.deck_, rec);
      if (li < blk.lines.size()) bc.set_next_line(&blk.lines[li].text);
      return c.when->evaluate(bc);
    }
  };

  /// Room for the cards outside repeat groups; repeat groups size the vectors after their
  /// first repetition (see read_cards).
  static void reserve(Record& rec, const KeywordSchema& ks) {
    std::size_t values = 0, cards = 0;
    for (const auto& o : ks.options)
      for (const auto& c : o.cards) values += c.fields.size(), ++cards;
    for (const auto& g : ks.groups)
      for (const auto& c : g.cards) values += c.fields.size(), ++cards;
    rec.values.reserve(values);
    rec.cards.reserve(cards);
  }

  void read_cards(Record& rec, const Block& blk, const FileCtx& ctx, bool quiet) {
    const KeywordSchema& ks = *rec.schema;
    reserve(rec, ks);
    CardReader cr{*this, rec, ctx, blk, quiet};
    const auto& lines = blk.lines;
    std::size_t li = 0;
    const std::size_t n = lines.size();
    bool stop = false;

    // Option pre-cards, in option order.
    std::vector<const OptionSchema*> pre;
    for (const auto& o : rec.options) {
      for (const auto& os : ks.options)
        if (os.name == o && !os.cards.empty() && std::find(pre.begin(), pre.end(), &os) == pre.end()) pre.push_back(&os);
    }
    std::stable_sort(pre.begin(), pre.end(), [](const OptionSchema* a, const OptionSchema* b) { return a->order < b->order; });
    for (const OptionSchema* o : pre) {
      for (const auto& c : o->cards) {
        if (!cr.wanted(c, li)) continue;
        if (li < n) cr.read(c, lines[li++]);
        else if (!c.optional) cr.missing(c);
      }
    }

    for (const auto& g : ks.groups) {
      if (stop) break;
      if (!g.repeat) {
        for (const auto& c : g.cards) {
          if (!cr.wanted(c, li)) continue;
          if (li >= n) {
            if (c.optional) {
              stop = true;
              break;
            }
            cr.missing(c);
            continue;
          }
          cr.read(c, lines[li++]);
        }
        continue;
      }
      bool sized = false;
      while (li < n) {
        const std::size_t start = li;
        const std::size_t v0 = rec.values.size(), c0 = rec.cards.size();
        for (const auto& c : g.cards) {
          if (!cr.wanted(c, li)) continue;
          if (li >= n) {
            if (!c.optional) cr.missing(c);
            continue;
          }
          cr.read(c, lines[li++]);
        }
        if (li == start) break;  // nothing selected: avoid looping forever
        if (!sized) {
          // Size the vectors from the first repetition: one allocation for a million-row table.
          sized = true;
          const double lines_done = static_cast<double>(li - start);
          const double rest = static_cast<double>(n - li);
          rec.values.reserve(rec.values.size() +
                             static_cast<std::size_t>(static_cast<double>(rec.values.size() - v0) / lines_done * rest) + 16);
          rec.cards.reserve(rec.cards.size() +
                            static_cast<std::size_t>(static_cast<double>(rec.cards.size() - c0) / lines_done * rest) + 4);
          advise_huge_pages(rec.values.data() + rec.values.size(), (rec.values.capacity() - rec.values.size()) * sizeof(Value));
          advise_huge_pages(rec.cards.data() + rec.cards.size(), (rec.cards.capacity() - rec.cards.size()) * sizeof(Card));
        }
      }
    }
    if (li < n && !quiet) {
      std::size_t extra = 0;
      std::uint32_t first = 0;
      for (std::size_t k = li; k < n; ++k) {
        if (trim(lines[k].text).empty()) continue;
        if (!extra) first = lines[k].no;
        ++extra;
      }
      if (extra)
        diag_.ignored(loc(ctx, first), blk.written, "",
                      fmt::format("{} data line{} after the last card ignored", extra, extra == 1 ? "" : "s"));
    }
  }

  std::uint32_t default_string(const FieldSchema& f) {
    auto it = default_strings_.find(&f);
    if (it != default_strings_.end()) return it->second;
    std::uint32_t k = deck_.add_string(*f.default_text);
    default_strings_.emplace(&f, k);
    return k;
  }

  Deck& deck_;
  const SchemaRegistry& reg_;
  Diagnostics& diag_;
  ReadOptions opts_;
  Format deck_format_ = Format::Fixed;
  int dup_flag_ = 1;  ///< *PARAMETER_DUPLICATION DFLAG in force
  std::string master_dir_;
  std::vector<std::string> include_paths_;
  std::vector<FileId> stack_;                                  ///< files being read (include chain)
  std::unordered_map<FileId, std::uint64_t, FileIdHash> reads_;  ///< include reads per file
  std::unordered_map<std::string, std::uint32_t> file_ids_;
  std::unordered_map<std::string, Parameter> global_;
  std::unordered_map<std::string, std::string> spelling_;
  std::vector<std::unordered_map<std::string, Parameter>> scopes_;
  std::unordered_map<const FieldSchema*, std::uint32_t> default_strings_;
};

}  // namespace

Deck read_deck(const std::string& path, const SchemaRegistry& schemas, Diagnostics& diag, const ReadOptions& opts) {
  Deck deck;
  Reader r(deck, schemas, diag, opts);
  r.read_master(path, nullptr);
  return deck;
}

Deck read_deck_text(const std::string& text, const std::string& name, const SchemaRegistry& schemas,
                    Diagnostics& diag, const ReadOptions& opts) {
  Deck deck;
  Reader r(deck, schemas, diag, opts);
  r.read_master(name, &text);
  return deck;
}

}  // namespace pontoon::keyword
