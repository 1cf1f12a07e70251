// SPDX-License-Identifier: MIT
/// @file
/// @brief The `pontoon` sub-commands. Each takes its own arguments (argv[0] is the command name)
/// and returns the process exit status: 0 success, 2 invalid input or usage, 3 not available.
#pragma once
#include <string>

namespace pontoon::app {

int cmd_check(int argc, char** argv);     ///< pontoon check DECK [--json] [--strict]
int cmd_dump(int argc, char** argv);      ///< pontoon dump DECK
int cmd_format(int argc, char** argv);    ///< pontoon format DECK [--fixed|--long|--i10|--free] [-o OUT]
int cmd_keywords(int argc, char** argv);  ///< pontoon keywords [--markdown] [--check-binders]

/// Hook for the solver: `pontoon run DECK ...` and the LS-DYNA style `pontoon i=DECK ncpu=N`
/// (then argv[0] is "run" and argv[1..] are the original arguments, e.g. "i=deck.k").
/// Implemented in cmd_run.cpp.
int cmd_run(int argc, char** argv);

/// The version string ("0.1.0").
std::string version();

}  // namespace pontoon::app
