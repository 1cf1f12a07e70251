#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""docs/keywords.md must equal `pontoon keywords --markdown` (the doc is generated from keywords/).

usage: keywords_doc_test.py PONTOON DOC_FILE
Regenerate with: build/pontoon keywords --markdown > docs/keywords.md
"""
import difflib
import subprocess
import sys

exe, doc = sys.argv[1], sys.argv[2]
fresh = subprocess.run([exe, "keywords", "--markdown"], capture_output=True, text=True, check=True).stdout
try:
    with open(doc, encoding="utf-8") as f:
        committed = f.read()
except FileNotFoundError:
    committed = ""
if fresh != committed:
    sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), fresh.splitlines(True),
                                               "docs/keywords.md (committed)", "pontoon keywords --markdown"))
    print(f"\n{doc} is stale: regenerate with `pontoon keywords --markdown > docs/keywords.md`")
    sys.exit(1)
print("docs/keywords.md is current")
