#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Fail when a file in src/<module>/ includes a header of a module it may not use.

The allowed dependencies are read from the table between the `layering-table` markers in
docs/architecture.md (or from src/LAYERS when that file exists: lines `module: dep dep ...`).
Only project includes with a module path ("model/model.hpp") are checked; system headers pass.
An entry with a slash allows one header of another module ("engine/output_sink.hpp").

usage: check_layering.py [REPO_ROOT]
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def read_table(root):
    layers = os.path.join(root, "src", "LAYERS")
    allowed = {}
    if os.path.exists(layers):
        with open(layers, encoding="utf-8") as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                if not line:
                    continue
                mod, _, deps = line.partition(":")
                allowed[mod.strip()] = {d.strip() for d in deps.replace(",", " ").split() if d.strip()}
        return allowed, layers
    doc = os.path.join(root, "docs", "architecture.md")
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"<!-- layering-table:begin -->(.*?)<!-- layering-table:end -->", text, re.S)
    if not m:
        raise SystemExit(f"{doc}: no layering table between <!-- layering-table:begin/end --> markers")
    for line in m.group(1).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 2 or cells[0] in ("module", "") or set(cells[0]) <= set("-"):
            continue
        allowed[cells[0]] = {d.strip() for d in cells[1].split(",") if d.strip()}
    return allowed, doc


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    allowed, source = read_table(root)
    modules = set(allowed)
    src = os.path.join(root, "src")
    problems, checked = [], 0
    for mod in sorted(os.listdir(src)):
        mdir = os.path.join(src, mod)
        if not os.path.isdir(mdir):
            continue
        if mod not in allowed:
            problems.append(f"src/{mod}/: module not listed in the layering table ({source})")
            continue
        for dirpath, _, files in os.walk(mdir):
            for name in sorted(files):
                if not name.endswith((".hpp", ".cpp", ".h", ".cc", ".inl")):
                    continue
                path = os.path.join(dirpath, name)
                checked += 1
                with open(path, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m or "/" not in m.group(1):
                            continue
                        target = m.group(1).split("/", 1)[0]
                        if target not in modules or target == mod or target in allowed[mod]:
                            continue
                        if m.group(1) in allowed[mod]:  # a single header allowed by name
                            continue
                        rel = os.path.relpath(path, root)
                        problems.append(f"{rel}:{lineno}: module '{mod}' may not include \"{m.group(1)}\" "
                                        f"(module '{target}'; allowed: {', '.join(sorted(allowed[mod])) or 'none'})")
    for p in problems:
        print(p)
    print(f"{checked} files checked against {os.path.relpath(source, root)}: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
