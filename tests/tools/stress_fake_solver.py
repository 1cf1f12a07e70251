#!/usr/bin/python3
"""A stand-in for `pontoon run` in tests/tools/test_stress_sweep.py.

`stress_fake_solver.py run DECK -o DIR [--threads N] [--quiet]` writes a small synthetic run
(glstat, one SPH d3plot state) and ends as $STRESS_FAKE says for the deck's base name
("NAME=MODE,..."; other decks: normal).  Modes: normal, nan_glstat, nan_state, leak, stop
(time step below DTMIN), crash (SIGSEGV), silent (exit 1 with no diagnosis), refuse (exit 2).
`run --help` lists --quiet only, so the sweep must not pass --allow-ignored.
"""

import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import stress_outputs  # noqa: E402

USAGE = "usage: pontoon run DECK [-o DIR] [--threads N] [--quiet]\n"


def main(argv):
    if len(argv) < 1 or argv[0] != "run":
        sys.stderr.write(USAGE)
        return 2
    args = argv[1:]
    if "--help" in args:
        sys.stdout.write(USAGE)
        return 0
    deck, out, rest = None, ".", []
    i = 0
    while i < len(args):
        a = args[i]
        if a in ("-o", "--threads"):
            if a == "-o":
                out = args[i + 1]
            i += 2
            continue
        if a == "--quiet":
            i += 1
            continue
        if a.startswith("-"):
            sys.stderr.write("pontoon run: unknown option '%s'\n" % a + USAGE)
            return 2
        deck = a
        i += 1
    if deck is None:
        sys.stderr.write("pontoon run: no input deck given\n" + USAGE)
        return 2
    name = os.path.splitext(os.path.basename(deck))[0]
    modes = dict(kv.split("=", 1) for kv in os.environ.get("STRESS_FAKE", "").split(",") if "=" in kv)
    mode = modes.get(name, "normal")
    if mode == "refuse":
        sys.stderr.write("%s:3: error: *FOO: unknown keyword\npontoon run: 1 error(s) in %s; "
                         "not running\n" % (deck, deck))
        return 2
    os.makedirs(out, exist_ok=True)
    stress_outputs.write_run(out, nan_glstat=(mode == "nan_glstat"),
                             nan_state=(mode == "nan_state"), leak=(mode == "leak"))
    if mode == "crash":
        sys.stdout.flush()
        os.kill(os.getpid(), signal.SIGSEGV)
    if mode == "silent":
        return 1
    if mode == "stop":
        sys.stdout.write("error termination: time step below DTMIN at cycle 12 (t = 1.0e-05) "
                         "after 0.01 s\n")
        sys.stderr.write("pontoon run: error termination: time step below DTMIN: dt 1e-12 < "
                         "TSMIN 1e-9\n")
        return 1
    sys.stdout.write("normal termination: ENDTIM reached at cycle 100 (t = 1.000000e-03) after "
                     "0.10 s\nenergies: kinetic 1.0  internal 0.5  hourglass 0.0  external work "
                     "0.0  ratio 0.998000\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
