// SPDX-License-Identifier: MIT
/// @file
/// @brief `pontoon run DECK [-o DIR] [--threads N]` and LS-DYNA's `pontoon i=DECK ncpu=N`.
///
/// Reads the deck, builds and validates the model, schedules the stages the deck needs, runs the
/// explicit loop with progress on the terminal and writes the output into DIR (default: the
/// current directory). SIGINT/SIGTERM finish the current cycle, write a final state and close
/// every file. Exit status: 0 normal termination, 1 error termination, 2 bad input or usage.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <csignal>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <omp.h>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "app/register_all.hpp"
#include "core/diagnostics.hpp"
#include "engine/output_sink.hpp"
#include "engine/simulation.hpp"
#include "keyword/deck.hpp"
#include "keyword/schema.hpp"
#include "model/builder.hpp"
#include "model/model.hpp"
#include "state/node_state.hpp"
#if __has_include("io/output.hpp")
#include "io/output.hpp"
#include "io/restart.hpp"
#define PONTOON_HAVE_IO_SINK 1
#endif

namespace pontoon::app {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_dump_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }
/// SIGTERM: a restart dump, then the final state (docs/output.md, "Restarts").
extern "C" void on_term(int) {
  g_dump_stop.store(true);
  g_stop.store(true);  // the stop watchdog also guards a SIGTERM
}

void usage(std::FILE* out) {
  fmt::print(out,
             "usage: pontoon run DECK [-o DIR] [--threads N] [--allow-ignored] [--progress S | --quiet]\n"
             "                        [--d3plot-format vtk|lsdyna|both] [--d3plot-words 4|8] [x=N]\n"
             "       pontoon i=DECK [ncpu=N] [o=DIR] [x=N] [d=nodump]\n"
             "       pontoon run r=DUMP [i=DECK | i=RESTART_DECK] [o=DIR] ...\n"
             "       pontoon run DECK --restart DUMP [RESTART_DECK] [-o DIR] ...\n"
             "Runs an explicit analysis; output goes to DIR (default: the current directory).\n"
             "  --allow-ignored  run a deck that holds inputs the engine does not act on (keywords,\n"
             "                   options or field values that are read but not simulated; `pontoon\n"
             "                   check` lists them); without it such a deck is refused (exit 2)\n"
             "  --d3plot-format  the state database: `vtk` (d3plot.pvd + VTK XML files, for ParaView),\n"
             "                   `lsdyna` (the LS-DYNA family d3plot, d3plot01, ...), `both` (default)\n"
             "  --d3plot-words   word size of the LS-DYNA d3plot: 4 (float32/int32, default) or 8\n"
             "  x=N              LS-DYNA's family size factor: a d3plot member holds at most\n"
             "                   N x 512 x 512 words (default 7)\n"
             "  r=DUMP, --restart DUMP  continue the run saved in a restart dump (d3dumpNN, runrsf;\n"
             "                   written by *DATABASE_BINARY_D3DUMP / _RUNRSF, SIGTERM and the d3kil\n"
             "                   sense switches sw1 / sw3) in the output directory of that run; the deck\n"
             "                   is the dump's unless given; a RESTART_DECK may hold *CONTROL_TERMINATION,\n"
             "                   *TERMINATION_NODE/_BODY, *CHANGE_VELOCITY(_NODE/_ZERO),\n"
             "                   *CHANGE_BOUNDARY_CONDITION and output intervals (*DATABASE_...)\n"
             "  d=nodump         no restart dump at normal termination\n");
}

struct RunArgs {
  std::string deck;
  std::string out_dir = ".";
  int threads = 0;
  double progress_s = 2.0;
  bool help = false;
  bool allow_ignored = false;
  std::string restart;        ///< r= / --restart: the dump to continue
  bool lsdyna_restart = false;  ///< given as r= (i= is then the deck or a restart deck)
  std::string restart_deck;   ///< --restart DUMP DECK2
  bool nodump = false;        ///< d=nodump
#ifdef PONTOON_HAVE_IO_SINK
  io::OutputOptions output;
#endif
  std::string error;
};

RunArgs parse(int argc, char** argv) {
  RunArgs a;
  for (int i = 0; i < argc; ++i) {
    std::string_view s = argv[i];
    if (i == 0 && (s == "run" || s.find("pontoon") != std::string_view::npos)) continue;
    if (s == "run" && a.deck.empty()) continue;
    auto value = [&](std::string_view opt) -> std::string {
      if (i + 1 >= argc) {
        a.error = fmt::format("{} needs a value", opt);
        return {};
      }
      return argv[++i];
    };
    if (s == "-h" || s == "--help") a.help = true;
    else if (s == "-o" || s == "--output") a.out_dir = value(s);
    else if (s == "--threads" || s == "-t") {
      const std::string v = value(s);
      if (!v.empty()) a.threads = std::atoi(v.c_str());
    } else if (s.rfind("--threads=", 0) == 0) a.threads = std::atoi(std::string(s.substr(10)).c_str());
    else if (s == "--progress") {
      const std::string v = value(s);
      if (!v.empty()) a.progress_s = std::atof(v.c_str());
    } else if (s == "--quiet") a.progress_s = 0;
    else if (s == "--allow-ignored") a.allow_ignored = true;
    else if (s == "--restart") a.restart = value(s);
    else if (s.rfind("r=", 0) == 0 || s.rfind("R=", 0) == 0) {
      a.restart = std::string(s.substr(2));
      a.lsdyna_restart = true;
    } else if (s == "d=nodump" || s == "D=NODUMP") a.nodump = true;
#ifdef PONTOON_HAVE_IO_SINK
    else if (s == "--d3plot-format") {
      const std::string v = value(s);
      using F = io::OutputOptions::D3plotFormat;
      if (v == "vtk") a.output.d3plot_format = F::Vtk;
      else if (v == "lsdyna") a.output.d3plot_format = F::LsDyna;
      else if (v == "both") a.output.d3plot_format = F::Both;
      else if (a.error.empty()) a.error = fmt::format("--d3plot-format must be vtk, lsdyna or both, not '{}'", v);
    } else if (s == "--d3plot-words") {
      const std::string v = value(s);
      if (v == "4" || v == "8") a.output.d3plot.word_size = std::atoi(v.c_str());
      else if (a.error.empty()) a.error = fmt::format("--d3plot-words must be 4 or 8, not '{}'", v);
    } else if (s.rfind("x=", 0) == 0 || s.rfind("X=", 0) == 0) {
      const std::string v(s.substr(2));
      char* end = nullptr;
      const long long x = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || x < 1) a.error = fmt::format("x= must be a whole number of at least 1, not '{}'", v);
      else a.output.d3plot.family_scale = x;
    }
#endif
    else if (s.rfind("i=", 0) == 0 || s.rfind("I=", 0) == 0) a.deck = std::string(s.substr(2));
    else if (s.rfind("ncpu=", 0) == 0 || s.rfind("NCPU=", 0) == 0) a.threads = std::abs(std::atoi(std::string(s.substr(5)).c_str()));
    else if (s.rfind("o=", 0) == 0 || s.rfind("O=", 0) == 0) a.out_dir = std::string(s.substr(2));
    else if (!s.empty() && s[0] == '-') a.error = fmt::format("unknown option '{}'", s);
    else if (a.deck.empty()) a.deck = std::string(s);
    else if (a.restart_deck.empty()) a.restart_deck = std::string(s);
    else a.error = fmt::format("unexpected argument '{}'", s);
  }
  if (!a.restart_deck.empty() && (a.restart.empty() || a.lsdyna_restart) && a.error.empty())
    a.error = fmt::format("unexpected argument '{}' (a restart deck follows --restart DUMP)", a.restart_deck);
  if (a.restart.empty() && a.lsdyna_restart && a.error.empty()) a.error = "r= needs a dump file";
  if (a.deck.empty() && a.restart.empty() && !a.help && a.error.empty()) a.error = "no input deck given";
  if (a.deck.empty() && !a.restart.empty() && !a.lsdyna_restart && a.error.empty())
    a.error = "--restart DUMP continues DECK: give the deck (or use r=DUMP)";
  return a;
}

#ifdef PONTOON_HAVE_IO_SINK
/// A restart deck (docs/output.md, "Restarts"): *CONTROL_TERMINATION and the output cards
/// (*DATABASE_<ascii file>, *DATABASE_BINARY_D3PLOT / _D3DUMP / _RUNRSF) replace the deck's,
/// *TERMINATION_NODE / _BODY and the *CHANGE_* cards are added; any other keyword is refused.
/// Empty: done; else the message.
std::string apply_restart_deck(keyword::Deck& deck, const std::string& path) {
  static const std::set<std::string, std::less<>> kReplace = {
      "*CONTROL_TERMINATION",    "*DATABASE_BINARY_D3PLOT", "*DATABASE_BINARY_D3DUMP", "*DATABASE_BINARY_RUNRSF",
      "*DATABASE_GLSTAT",        "*DATABASE_MATSUM",        "*DATABASE_RBDOUT",        "*DATABASE_NODOUT",
      "*DATABASE_RCFORC",        "*DATABASE_SPHOUT",        "*DATABASE_ELOUT",         "*DATABASE_SPCFORC",
      "*DATABASE_NODFOR",        "*DATABASE_RWFORC",        "*DATABASE_SWFORC"};
  static const std::set<std::string, std::less<>> kAdd = {
      "*TERMINATION_NODE",    "*TERMINATION_BODY",     "*CHANGE_VELOCITY",
      "*CHANGE_VELOCITY_NODE", "*CHANGE_VELOCITY_ZERO", "*CHANGE_BOUNDARY_CONDITION"};
  Diagnostics diag;
  keyword::Deck rd = keyword::read_deck(path, keyword::SchemaRegistry::builtin(), diag);
  for (const auto& d : diag.items())
    if (d.severity == Severity::Error) return d.to_string();
  std::vector<keyword::Record> keep;
  std::set<std::string, std::less<>> replaced;
  for (const auto& r : rd.records) {
    if (r.directive) continue;  // *KEYWORD, *TITLE, *COMMENT, *END
    const std::string& k = r.keyword();
    const bool replace = kReplace.count(k) > 0;
    if (!replace && !kAdd.count(k))
      return fmt::format("{}:{}: {} is not allowed in a restart deck: it may hold *CONTROL_TERMINATION, "
                         "*TERMINATION_NODE, *TERMINATION_BODY, *CHANGE_VELOCITY, *CHANGE_VELOCITY_NODE, "
                         "*CHANGE_VELOCITY_ZERO, *CHANGE_BOUNDARY_CONDITION and the output intervals of "
                         "*DATABASE_BINARY_D3PLOT / _D3DUMP / _RUNRSF and of the ASCII files the run writes",
                         rd.file(r.file), r.line, k);
    if (replace && k.rfind("*DATABASE_", 0) == 0) {
      // the dump holds the schedule of every file the run writes: intervals may change, the set
      // of files may not
      const bool in_deck = std::any_of(deck.records.begin(), deck.records.end(),
                                       [&](const keyword::Record& d) { return d.keyword() == k; });
      const bool binary = k.rfind("*DATABASE_BINARY_", 0) == 0;
      if (!in_deck && !(binary && k != "*DATABASE_BINARY_D3PLOT"))
        return fmt::format("{}:{}: {}: the deck does not write this file, and a restart deck may only change the "
                           "interval of a file the run writes",
                           rd.file(r.file), r.line, k);
      if (!binary && !r.cards.empty()) {
        keyword::CardView c(rd, r, 0);
        double dt = 0;
        if (c.index("DT") >= 0) {
          const keyword::Value& v = c.value("DT");
          dt = v.kind == keyword::Value::Kind::Real ? v.r : v.kind == keyword::Value::Kind::Int ? double(v.i) : 0.0;
        }
        if (!(dt > 0))
          return fmt::format("{}:{}: {}: DT = {} must be positive (a restart deck may change the interval of "
                             "a file the run writes, not stop it)",
                             rd.file(r.file), r.line, k, dt);
      }
    }
    if (replace && !replaced.insert(k).second)
      return fmt::format("{}:{}: {} is given twice in the restart deck", rd.file(r.file), r.line, k);
    keep.push_back(r);
  }
  if (keep.empty()) return fmt::format("{}: the restart deck holds no keyword that changes the run", path);
  deck.records.erase(std::remove_if(deck.records.begin(), deck.records.end(),
                                    [&](const keyword::Record& r) { return replaced.count(r.keyword()) > 0; }),
                     deck.records.end());
  for (auto& r : keep) {
    r.file = deck.add_file(rd.file(r.file));
    deck.records.push_back(std::move(r));
  }
  return {};
}

/// Applies a restart deck's *CHANGE_* cards to the state the run continues from. Empty: done;
/// else the message (the run is refused).
std::string apply_restart_changes(engine::Simulation& sim, const model::Model& m) {
  auto& n = sim.state().nodes;
  const bool rot = n.has_rotations();
  auto rigid_node = [&](Index i) { return (n.flags[i] & state::kNodeRigid) != 0; };
  for (const auto& c : m.restart_changes) {
    const std::string where = fmt::format("{}:{}: {}", c.loc.file, c.loc.line, c.keyword);
    for (std::size_t k = 0; k < c.nodes.size(); ++k)
      if (rigid_node(c.nodes[k]))
        return fmt::format("{}: node {} belongs to a rigid body, whose velocity and constraints are the body's "
                           "(changing rigid bodies in a restart deck is not simulated)",
                           where, m.nodes.id[c.nodes[k]]);
    switch (c.kind) {
      case model::RestartChange::Kind::VelocityZero:
        for (Index i : c.nodes) sim.change_velocity(i, Vec3::Zero(), Vec3::Zero());
        break;
      case model::RestartChange::Kind::Velocity:
        for (std::size_t k = 0; k < c.nodes.size(); ++k) {
          if (!rot && c.vr[k].squaredNorm() > 0)
            return fmt::format("{}: node {}: a rotational velocity, but no node of the deck has rotational degrees "
                               "of freedom",
                               where, m.nodes.id[c.nodes[k]]);
          sim.change_velocity(c.nodes[k], c.v[k], c.vr[k]);
        }
        break;
      case model::RestartChange::Kind::Boundary:
        for (Index i : c.nodes) sim.add_constraint(i, c.dofs);
        break;
    }
  }
  return {};
}
#endif

/// LS-DYNA's interactive interrupt: the file d3kil (or D3KIL) in the run or output directory
/// holds a switch name; it is read and removed (docs/output.md, "Sense switches").
engine::SenseSwitch read_sense_switch(const std::vector<std::filesystem::path>& candidates) {
  for (const auto& p : candidates) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) continue;
    std::string text;
    {
      std::ifstream in(p);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::filesystem::remove(p, ec);
    std::string word;
    for (char c : text) {
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (!word.empty()) break;
        continue;
      }
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (word.empty() || word == "sw1") return engine::SenseSwitch::DumpAndStop;
    if (word == "sw2") return engine::SenseSwitch::Status;
    if (word == "sw3") return engine::SenseSwitch::Dump;
    if (word == "sw4") return engine::SenseSwitch::Plot;
    fmt::print(stderr, "pontoon run: {}: unknown sense switch '{}' (sw1, sw2, sw3 and sw4 are known); ignored\n",
               p.string(), word);
  }
  return engine::SenseSwitch::None;
}

}  // namespace

int cmd_run(int argc, char** argv) {
  RunArgs args = parse(argc, argv);
  if (args.help) {
    usage(stdout);
    return 0;
  }
  if (!args.error.empty()) {
    fmt::print(stderr, "pontoon run: {}\n", args.error);
    usage(stderr);
    return 2;
  }
  if (args.threads > 0) omp_set_num_threads(args.threads);

#ifdef PONTOON_HAVE_IO_SINK
  // A continued run: the dump, the deck it belongs to, and the restart deck.
  io::RestartHeader dump;
  std::string dump_payload;
  if (!args.restart.empty()) {
    try {
      dump = io::read_restart_file(args.restart, dump_payload);
    } catch (const std::exception& e) {
      fmt::print(stderr, "pontoon run: {}\n", e.what());
      return 2;
    }
    if (args.lsdyna_restart) {
      if (!args.deck.empty()) {
        // i= is the deck when its content is the dump's, else a restart deck
        Diagnostics d0;
        const keyword::Deck given = keyword::read_deck(args.deck, keyword::SchemaRegistry::builtin(), d0);
        std::string h;
        try {
          h = io::restart_deck_hash(given.files());
        } catch (const std::exception&) {
        }
        if (h != dump.deck_hash) args.restart_deck = args.deck;
        if (h != dump.deck_hash) args.deck.clear();
      }
      if (args.deck.empty()) args.deck = dump.deck;
    }
    args.output.resume = true;
  }
#else
  if (!args.restart.empty()) {
    fmt::print(stderr, "pontoon run: this build has no output writers, so it cannot read restart dumps\n");
    return 2;
  }
#endif

  Diagnostics diag;
  keyword::Deck deck = keyword::read_deck(args.deck, keyword::SchemaRegistry::builtin(), diag);
#ifdef PONTOON_HAVE_IO_SINK
  std::string deck_hash;
  try {
    deck_hash = io::restart_deck_hash(deck.files());
  } catch (const std::exception& e) {
    if (!diag.has_errors()) deck_hash = e.what();
  }
  if (!args.restart.empty() && !diag.has_errors()) {
    if (deck_hash != dump.deck_hash) {
      fmt::print(stderr,
                 "pontoon run: {} is not the deck of the restart dump {} (the dump was written for {}, whose "
                 "content differs); not restarting\n",
                 args.deck, args.restart, dump.deck);
      return 2;
    }
    if (!args.restart_deck.empty()) {
      if (std::string msg = apply_restart_deck(deck, args.restart_deck); !msg.empty()) {
        fmt::print(stderr, "pontoon run: {}; not restarting\n", msg);
        return 2;
      }
    }
  }
#endif
  model::Model model;
  if (!diag.has_errors()) model = model::build_model(deck, diag);
  deck = keyword::Deck{};  // the model holds what the run needs: the parsed records go before set-up
  if (!diag.has_errors()) report_unsimulated(model, diag);
  // the stages' own set-up refusals come at cycle 0 (pontoon check reports them beforehand)
  if (!diag.has_errors()) report_setup_refusals(model, diag, !args.restart.empty(), false);
  for (const auto& d : diag.items())
    if (!d.ignored || d.severity == Severity::Error) fmt::print(stderr, "{}\n", d.to_string());
  if (diag.dropped()) fmt::print(stderr, "{}\n", diag.dropped_note());
  if (diag.has_errors()) {
    fmt::print(stderr, "pontoon run: {} error(s) in {}; not running\n", diag.error_count(), args.deck);
    return 2;
  }
  const std::size_t n_ignored = diag.ignored_count();
  const std::string ignored_text = n_ignored ? ignored_list(diag, 0) : std::string();
  if (n_ignored && !args.allow_ignored) {
    fmt::print(stderr,
               "pontoon run: {} input(s) in {} are read but not simulated:\n{}"
               "pontoon run: not running; pass --allow-ignored to run without them\n",
               n_ignored, args.deck, ignored_text);
    return 2;
  }

  std::error_code ec;
  std::filesystem::create_directories(args.out_dir, ec);
  if (ec) {
    fmt::print(stderr, "pontoon run: cannot create output directory '{}': {}\n", args.out_dir, ec.message());
    return 2;
  }

  state::StageRegistry registry;
  app::register_all(registry);
  std::unique_ptr<engine::Simulation> sim;
  try {
    sim = std::make_unique<engine::Simulation>(model, registry);
  } catch (const std::exception& e) {
    fmt::print(stderr, "pontoon run: setting up the analysis failed: {}\n", e.what());
    return 1;
  }
  const int threads = args.threads > 0 ? args.threads : omp_get_max_threads();
  fmt::print("pontoon run: {} ({} nodes, {} solids, {} shells, {} SPH particles), {} thread(s)\n", args.deck,
             model.nodes.size(), model.solids.size(), model.shells.size(), model.sph.size(), threads);
  if (n_ignored)
    fmt::print("pontoon run: --allow-ignored: {} input(s) are read but not simulated:\n{}", n_ignored, ignored_text);
  fmt::print("{}", sim->schedule().describe());
  std::fflush(stdout);

  std::unique_ptr<engine::OutputSink> sink;
#ifdef PONTOON_HAVE_IO_SINK
  try {
    sink = io::make_output_sink(model, args.out_dir, "", args.output);
  } catch (const std::exception& e) {
    fmt::print(stderr, "pontoon run: cannot open output in '{}': {}\n", args.out_dir, e.what());
    return 1;
  }
#else
  sink = std::make_unique<engine::NullSink>();
  fmt::print("pontoon run: this build has no output writers; nothing is written\n");
#endif

#ifdef PONTOON_HAVE_IO_SINK
  io::D3hsp* log = io::d3hsp_of(*sink);
  if (log) {
    std::vector<std::string> names;
    for (int p = 0; p < engine::Schedule::kPhaseCount; ++p)
      for (const state::Stage* st : sim->schedule().phase(static_cast<state::Phase>(p)))
        names.push_back(fmt::format("{} ({})", st->name(), engine::phase_name(static_cast<state::Phase>(p))));
    log->active_stages(names);
    for (const auto& d : diag.items())
      if (d.severity == Severity::Warning && !d.ignored) log->warning(d.to_string());
    if (n_ignored)
      log->message(fmt::format("ignored inputs (--allow-ignored): {} input(s) are read but not simulated:\n{}", n_ignored,
                               ignored_text));
  }
#endif
  engine::RunOptions opt;
#ifdef PONTOON_HAVE_IO_SINK
  // Restart dumps: d3dumpNN (D3DUMP cycles, termination, SIGTERM, sw1, sw3) and runrsf.
  int dumps_written = 0;  // d3dumpNN numbers used so far (a continued run goes on counting)
  const std::filesystem::path out_dir(args.out_dir);
  if (!args.restart.empty()) {
    try {
      state::RestartArchive a(dump_payload);
      a.section("run");
      a.io(dumps_written);
      sim->restart(a);
      sink->restart(a);
      if (a.remaining() != 0) throw Error("restart dump: unread data after the last section");
    } catch (const std::exception& e) {
      fmt::print(stderr, "pontoon run: cannot continue from {}: {}\n", args.restart, e.what());
      return 2;
    }
    if (std::string msg = apply_restart_changes(*sim, model); !msg.empty()) {
      fmt::print(stderr, "pontoon run: {}; not restarting\n", msg);
      return 2;
    }
    if (log)
      log->message(fmt::format(" r e s t a r t: continued from {} at cycle {} (t = {:.6e})", args.restart, sim->cycle(),
                               sim->time()));
    fmt::print("pontoon run: continued from {} at cycle {} (t = {:.6e})\n", args.restart, sim->cycle(), sim->time());
  }
  const auto& dumps = model.output.dumps;
  io::RestartHeader header{io::restart_build_id(), deck_hash,
                                 std::filesystem::absolute(args.deck).lexically_normal().string(), 0, 0};
  opt.write_dump = [&, header](engine::Simulation& s, engine::OutputSink& out, engine::DumpReason why) mutable {
    const bool running = why == engine::DumpReason::Running;
    const std::filesystem::path file = out_dir / (running ? std::string("runrsf") : io::d3dump_name(dumps_written + 1));
    try {
      state::RestartArchive a;
      a.section("run");
      int count = dumps_written + (running ? 0 : 1);
      a.io(count);
      s.restart(a);
      out.restart(a);
      header.cycle = s.cycle();
      header.time = s.time();
      io::write_restart_file(file, header, a.bytes());
      dumps_written = count;
    } catch (const std::exception& e) {
      // a stop still stops (with its final state); a scheduled dump that fails ends the run
      if (why == engine::DumpReason::Signal || why == engine::DumpReason::Switch) {
        fmt::print(stderr, "pontoon run: no restart dump written: {}\n", e.what());
        return;
      }
      throw;
    }
    const std::string line = fmt::format("restart dump {} written at cycle {} (t = {:.6e})", file.string(), s.cycle(), s.time());
    fmt::print("{}\n", line);
    std::fflush(stdout);
    if (log) log->message(" " + line);
  };
  if (dumps.d3dump || dumps.runrsf) {
    // A deck that asks for dumps and holds a stage whose state cannot be saved is refused now.
    try {
      state::RestartArchive probe;
      sim->restart(probe);
    } catch (const std::exception& e) {
      fmt::print(stderr, "pontoon run: {} is requested, but {}; not running\n",
                 dumps.d3dump ? "*DATABASE_BINARY_D3DUMP" : "*DATABASE_BINARY_RUNRSF", e.what());
      return 2;
    }
  }
  opt.dump_every = dumps.d3dump_cycles;
  opt.running_dump_every = dumps.runrsf ? dumps.runrsf_cycles : 0;
  opt.dump_at_end = dumps.d3dump && !args.nodump;
  opt.dump_and_stop = &g_dump_stop;
  std::vector<std::filesystem::path> switch_files;
  for (const std::filesystem::path& dir : {std::filesystem::path("."), out_dir})
    for (const char* name : {"d3kil", "D3KIL"}) {
      const auto p = (dir / name).lexically_normal();
      if (std::find(switch_files.begin(), switch_files.end(), p) == switch_files.end()) switch_files.push_back(p);
    }
  opt.poll_switches = [switch_files] { return read_sense_switch(switch_files); };
#endif
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_term);
  std::signal(SIGXFSZ, SIG_IGN);  // past a file-size limit: a write error with its reason, not a core dump
  opt.progress_interval_s = args.progress_s;
  opt.log = stdout;
  opt.stop = &g_stop;
  engine::RunResult r;
  try {
    r = sim->run(*sink, opt);
  } catch (const std::exception& e) {
#ifdef PONTOON_HAVE_IO_SINK
    if (log) log->error_termination(e.what());
#endif
    try {
      sink->close();  // writes what the outputs still hold (binout.h5 samples kept in memory)
    } catch (const std::exception& e2) {
      fmt::print(stderr, "pontoon run: closing the output after the error failed too: {}\n", e2.what());
    }
    fmt::print(stderr, "pontoon run: error termination: {}\n", e.what());
    return 1;
  }
  const bool interrupted = r.reason == engine::Termination::Interrupted;
#ifdef PONTOON_HAVE_IO_SINK
  if (log) {
    log->timing(sim->timing());
    if (r.error()) log->error_termination(fmt::format("{}: {}", engine::termination_name(r.reason), r.message));
    else if (interrupted)
      log->error_termination(fmt::format("interrupted by a signal at cycle {} (t = {:.6e}); the final state was written",
                                         r.cycles, r.time));
    else {
      if (r.reason == engine::Termination::Condition) log->message(" " + r.message);
      log->normal_termination(r.cycles, r.time);
    }
  }
#endif
  sink->close();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const auto& g = sim->global();
  fmt::print("{} at cycle {} (t = {:.6e}) after {:.2f} s\n", engine::termination_name(r.reason), r.cycles, r.time, r.wall_s);
  if (!r.message.empty()) fmt::print("{}\n", r.message);
  {
    std::string line = "timing:";
    for (const auto& [what, sec] : sim->timing()) line += fmt::format("  {} {:.3f} s", what, sec);
    fmt::print("{}\n", line);
  }
  fmt::print("energies: kinetic {:.6e}  internal {:.6e}  hourglass {:.6e}  external work {:.6e}  ratio {:.6f}\n",
             g.kinetic, g.internal, g.hourglass, g.external_work, g.energy_ratio);
  for (const auto& line : r.summary) fmt::print("{}{}\n", line.warning ? "warning: " : "", line.text);
  if (r.error()) {
    fmt::print(stderr, "pontoon run: {}: {}\n", engine::termination_name(r.reason), r.message);
    return 1;
  }
  // An interrupted run is not a normal termination: scripts see a non-zero status (the shell's
  // 128 + SIGINT convention) while every file written so far stays readable.
  if (interrupted) return 130;
  return 0;
}

}  // namespace pontoon::app
