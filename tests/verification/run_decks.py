#!/usr/bin/python3
"""Every committed deck of a set runs: a few cycles of each, from the deck as committed.

usage: run_decks.py PONTOON OUT_DIR CYCLES DECK...

Each deck is copied into OUT_DIR with *CONTROL_TERMINATION ENDCYC set to CYCLES (everything else
unchanged) and run with `PONTOON run COPY -o OUT_DIR/NAME --quiet`. A deck passes when the run
terminates normally (exit status 0), glstat has a record at the last cycle and its energies and
energy ratio are finite, with the ratio within 1 +- 0.01 (a few cycles from rest cannot
lose more). One line per deck is printed: particles, wall time and the ratio.
"""

import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools"))

from pontoon_tools import lsdyna_ascii as la  # noqa: E402


def with_end_cycle(text, cycles):
    """The deck text with the ENDCYC field of *CONTROL_TERMINATION set (fixed 10-column form)."""
    lines = text.splitlines(keepends=True)
    for i, line in enumerate(lines):
        if line.upper().startswith("*CONTROL_TERMINATION"):
            j = i + 1
            while j < len(lines) and lines[j].startswith("$"):
                j += 1
            card = lines[j].rstrip("\n")
            if "," in card:
                raise ValueError("free-format *CONTROL_TERMINATION is not handled here")
            card = card.ljust(20)
            lines[j] = card[:10] + "%10d" % cycles + card[20:] + "\n"
            return "".join(lines)
    raise ValueError("no *CONTROL_TERMINATION card")


def main():
    if len(sys.argv) < 5:
        print(__doc__)
        return 2
    exe, out, cycles, decks = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
    os.makedirs(out, exist_ok=True)
    failed = []
    for deck in decks:
        name = os.path.splitext(os.path.basename(deck))[0]
        with open(deck) as fh:
            text = with_end_cycle(fh.read(), cycles)
        copy = os.path.join(out, name + ".k")
        with open(copy, "w") as fh:
            fh.write(text)
        run_dir = os.path.join(out, name)
        t0 = time.monotonic()
        proc = subprocess.run([exe, "run", copy, "-o", run_dir, "--quiet"], capture_output=True,
                              text=True)
        wall = time.monotonic() - t0
        why = None
        if proc.returncode != 0:
            why = "exit status %d: %s" % (proc.returncode, (proc.stderr or proc.stdout)[-400:])
        else:
            try:
                gl = la.read_glstat(os.path.join(run_dir, "glstat"))
                last = gl[-1]
                e0 = gl[0]["total energy"]
                tot = (last["kinetic energy"] + last["internal energy"] + last["hourglass energy"]
                       + last["sliding interface energy"])
                ratio = tot / (e0 + last["external work"])
                if not all(math.isfinite(v) for v in (tot, ratio, last["external work"])):
                    why = "non-finite energies in glstat"
                elif abs(ratio - 1) > 0.01:
                    why = "energy ratio %.5f after %d cycles" % (ratio, cycles)
            except (OSError, la.HistoryError, IndexError, KeyError) as err:
                why = "glstat unreadable: %s" % err
        print("%-28s %s  %6.1f s%s" % (name, "ok    " if why is None else "FAILED", wall,
                                        "" if why is None else "  " + why))
        if why is not None:
            failed.append(name)
    if failed:
        print("run_decks: %d of %d decks failed: %s" % (len(failed), len(decks), " ".join(failed)))
        return 1
    print("run_decks: all %d decks ran %d cycles" % (len(decks), cycles))
    return 0


if __name__ == "__main__":
    sys.exit(main())
