#!/usr/bin/python3
"""List the keywords used in the deck corpus and whether keywords/ has a schema file for each.

Usage: corpus_keywords.py [--corpus DIR] [--keywords DIR] [--check]

A deck keyword is matched to a schema by exact name or alias, or by the longest known prefix
whose remaining '_'-separated tokens are options declared in that schema. --check also reports
keyword blocks with more data lines than the schema can read (layouts without a repeat).
Exit status: 0, or 1 when a keyword has no schema.
"""
import argparse
import collections
import os
import re
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def load_schemas(kdir):
    names = {}
    for dp, _, fs in os.walk(kdir):
        for f in fs:
            if not f.endswith(".xml"):
                continue
            p = os.path.join(dp, f)
            try:
                kw = ET.parse(p).getroot()
            except ET.ParseError:
                continue
            info = {
                "file": os.path.relpath(p, kdir),
                "name": kw.get("name"),
                "support": kw.get("support"),
                "options": [o.get("name") for o in kw.findall("option")],
                "cards": len(kw.findall("card")) + sum(len(o.findall("card")) for o in kw.findall("option")),
                "repeat": kw.find("repeat") is not None,
            }
            for n in [kw.get("name")] + [a.get("name") for a in kw.findall("alias")]:
                names[n] = info
    return names


def split_options(rest, options):
    """Split 'ID_MPP' into declared options (options may contain '_'); None when impossible."""
    if not rest:
        return []
    for opt in sorted(options, key=len, reverse=True):
        if rest == opt:
            return [opt]
        if rest.startswith(opt + "_"):
            tail = split_options(rest[len(opt) + 1:], options)
            if tail is not None:
                return [opt] + tail
    return None


def resolve(name, schemas):
    name = name.rstrip("+-%")
    if name in schemas:
        return schemas[name], []
    m = re.match(r"^(.*)_(\d+)$", name)
    if m:
        # a trailing number is an ID carried in the name (*CASE_BEGIN_n); see keywords/README.md
        info, opts = resolve(m.group(1), schemas)
        if info is not None:
            return info, opts + ["id " + m.group(2)]
    parts = name.split("_")
    for i in range(len(parts) - 1, 0, -1):
        base = "_".join(parts[:i])
        if base in schemas:
            opts = split_options("_".join(parts[i:]), schemas[base]["options"])
            if opts is not None:
                return schemas[base], opts
    return None, None


def blocks(path):
    with open(path, "rb") as fh:
        text = fh.read().decode("latin-1")
    cur, lines = None, []
    for raw in text.replace("\r\n", "\n").replace("\r", "\n").split("\n"):
        if raw.startswith("*"):
            if cur:
                yield cur, lines
            tok = raw[1:].replace(",", " ").split()
            cur, lines = ("*" + tok[0].upper()) if tok else "*", []
        elif raw.startswith("$") or cur is None:
            continue
        else:
            lines.append(raw)
    if cur:
        yield cur, lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", default=os.path.join(REPO, "..", "shared", "corpus"))
    ap.add_argument("--keywords", default=os.path.join(REPO, "keywords"))
    ap.add_argument("--check", action="store_true", help="also report blocks with more lines than the schema reads")
    a = ap.parse_args()
    schemas = load_schemas(a.keywords)
    count = collections.Counter()
    overflow = collections.defaultdict(list)
    for dp, _, fs in os.walk(a.corpus):
        for f in sorted(fs):
            if f in ("MANIFEST.tsv", "README.md"):
                continue
            p = os.path.join(dp, f)
            for kw, lines in blocks(p):
                count[kw] += 1
                if a.check:
                    info, opts = resolve(kw, schemas)
                    if info and not info["repeat"]:
                        data = [l for l in lines if l.strip()]
                        if len(data) > info["cards"]:
                            overflow[kw].append("%s: %d data lines, schema reads at most %d" % (os.path.relpath(p, a.corpus), len(data), info["cards"]))
    missing = 0
    for kw in sorted(count):
        info, opts = resolve(kw, schemas)
        if info is None:
            missing += 1
            print("%-55s %5d  MISSING" % (kw, count[kw]))
        else:
            extra = (" options " + ",".join(opts)) if opts else ""
            extra = extra.replace("options id ", "id ").replace(",id ", ", id ")
            print("%-55s %5d  %-9s %s%s" % (kw, count[kw], info["support"], info["file"], extra))
    for kw in sorted(overflow):
        for m in overflow[kw][:3]:
            print("overflow %s %s" % (kw, m))
    print("%d distinct keywords, %d with a schema, %d missing" % (len(count), len(count) - missing, missing))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
