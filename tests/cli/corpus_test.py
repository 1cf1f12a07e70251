#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Run `pontoon check --json` on every file of the public deck corpus.

Fails only when pontoon crashes, hangs (60 s per file) or prints invalid JSON. Prints, per file,
the completeness from MANIFEST.tsv, what was unknown (warnings about unknown keywords) and what
was wrong (errors); include-only fragments and decks with absent includes are reported, not failed.

usage: corpus_test.py PONTOON CORPUS_DIR
"""
import csv
import json
import os
import subprocess
import sys


def main():
    exe, corpus = sys.argv[1], sys.argv[2]
    if not os.path.isdir(corpus):
        print(f"corpus not found at {corpus}: skipped")
        return 0
    manifest = {}
    mpath = os.path.join(corpus, "MANIFEST.tsv")
    if os.path.exists(mpath):
        with open(mpath, newline="", encoding="utf-8", errors="replace") as f:
            for row in csv.DictReader(f, delimiter="\t"):
                manifest[row["file"]] = row.get("completeness", "")
    files = []
    for root, _, names in os.walk(corpus):
        for n in names:
            if n in ("MANIFEST.tsv", "README.md"):
                continue
            files.append(os.path.join(root, n))
    files.sort()
    failures, valid = [], 0
    for path in files:
        rel = os.path.relpath(path, corpus)
        try:
            p = subprocess.run([exe, "check", "--json", path], capture_output=True, timeout=60)
        except subprocess.TimeoutExpired:
            failures.append(f"{rel}: HANG (> 60 s)")
            print(f"== {rel}: HANG")
            continue
        if p.returncode not in (0, 2):
            failures.append(f"{rel}: exit {p.returncode} (crash?) {p.stderr.decode(errors='replace')[-300:]}")
            print(f"== {rel}: CRASH exit {p.returncode}")
            continue
        try:
            j = json.loads(p.stdout.decode("utf-8", errors="replace"))
        except json.JSONDecodeError as e:
            failures.append(f"{rel}: invalid JSON ({e})")
            continue
        valid += j["ok"]
        unknown = sorted({w["keyword"] or w["message"] for w in j["warnings"] if "unknown" in w["message"].lower()})
        not_sim = sorted({w["message"].split(" is read")[0] for w in j["warnings"] if "read but not simulated" in w["message"]})
        errors = j["errors"]
        print(f"== {rel} [{manifest.get(rel, '?')}]: {'valid' if j['ok'] else 'invalid'}, "
              f"{len(errors)} errors, {len(j['warnings'])} warnings; counts {j['counts']['nodes']} nodes, "
              f"{j['counts']['solids']} solids, {j['counts']['shells']} shells, {j['counts']['sph_particles']} SPH")
        if unknown:
            print("   unknown:", ", ".join(unknown))
        if not_sim:
            print("   not simulated:", ", ".join(not_sim[:12]) + (" ..." if len(not_sim) > 12 else ""))
        for e in errors[:5]:
            print(f"   error: {os.path.basename(e['file'])}:{e['line']}: {e['keyword']}: {e['message'][:160]}")
        if len(errors) > 5:
            print(f"   ... {len(errors) - 5} more errors")
    print(f"\n{len(files)} files, {valid} valid models, {len(failures)} failures")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
