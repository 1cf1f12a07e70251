#!/usr/bin/python3
"""Compare the keyword layouts in keywords/ with the card tables of a reference document.

The reference (by default ../shared/reference/keywords.md next to the repository) describes
keywords in section 2 as "#### *KEYWORD ..." headings, each followed by a Markdown table with a
"Field" and a "Def" column. For every such keyword that has an XML file, this prints:

  - field names and order that differ (data cards only; option pre-cards such as _TITLE are not
    in the reference tables),
  - defaults that differ.

Defaults the reference marks as uncertain ("(?)") and fields whose XML doc (or the keyword doc)
documents the choice are listed separately as "kept"; they are not counted as mismatches.

Usage: tools/lint/check_defaults_against_reference.py [REFERENCE.md] [KEYWORDS_DIR]
Exit status: 0 when there is no mismatch, 1 otherwise. Standard library only.
"""
import difflib
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
DEFAULT_REF = os.path.normpath(os.path.join(REPO, "..", "shared", "reference", "keywords.md"))
DEFAULT_KW = os.path.join(REPO, "keywords")

NONE_MARKS = {"", "—", "-", "–", "none", "n/a"}


def clean(cell):
    return cell.replace("**", "").replace("`", "").replace("−", "-").replace("–", "-").strip()


def number(text):
    text = text.strip()
    m = re.match(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$", text)
    if not m:
        return None
    return float(text.replace("d", "e").replace("D", "e"))


def field_names(cell):
    """Field names of a table cell: "XP, YP, ZP", "T1…T4", "(EC)", "NID (or NSID for _SET)"
    (alternatives, returned as "NID|NSID"), "NIPP NXDOF ..."."""
    alt = re.match(r"^([A-Z0-9_/\-]+)\s*\(or ([A-Z0-9_/\-]+)\b", cell)
    if alt:
        return [alt.group(1) + "|" + alt.group(2)]
    alt = re.match(r"^([A-Z0-9_/\-]+) or ([A-Z0-9_/\-]+)$", cell)
    if alt:
        return [alt.group(1) + "|" + alt.group(2)]
    out = []
    cell = re.sub(r"\((?![A-Z][A-Z0-9_]*\))[^)]*\)", " ", cell)           # inline defaults, read by inline_defaults()
    cell = re.sub(r"(?<=[A-Z0-9] )[AIF]\d+\b", " ", cell)  # inline types: "LRB I10"
    for tok in re.split(r"[,;\s]+", cell):
        tok = tok.strip().strip("()")
        rng = re.match(r"^([A-Z]+)(\d+)…(?:[A-Z]+)?(\d+)$", tok)
        if rng:
            out += ["%s%d" % (rng.group(1), k) for k in range(int(rng.group(2)), int(rng.group(3)) + 1)]
        elif re.match(r"^[A-Z0-9][A-Z0-9_/\-]*$", tok):
            out.append(tok)
    return out


class RefDefault:
    """A reference default: value (float, str or None), effective value in parentheses,
    uncertain flag."""

    def __init__(self, cell):
        self.raw = cell
        c = clean(cell)
        self.uncertain = "?" in c
        c = c.replace("(?)", "").replace("?", "").strip()
        self.value = None
        self.effective = None
        if "→" in c:  # "0.0 → 0.9": blank reads as the value after the arrow
            after = c.split("→")[-1]
            after = after.replace("(", " ").replace(")", " ").split()
            self.effective = number(after[0]) if after else None
            head = c.split("→")[0].replace("(", " ").strip()
            self.value = number(head.split()[0]) if head and head.split() and number(head.split()[0]) is not None else None
            return
        m = re.match(r"^(\S+)\s*(\((.*)\))?", c)
        first = m.group(1) if m else ""
        if first.lower() in NONE_MARKS or first.startswith("—"):
            paren = re.search(r"\(([^)]*)\)", c)
            if paren:
                toks = paren.group(1).replace("→", " ").split()
                for t in toks:
                    if number(t) is not None:
                        self.effective = number(t)
                        break
            return
        n = number(first)
        if n is not None:
            self.value = n
        else:
            self.value = first.upper()

    def describe(self):
        s = "none" if self.value is None else fmt(self.value)
        if self.effective is not None:
            s += " (effective %s)" % fmt(self.effective)
        if self.uncertain:
            s += " (?)"
        return s


def fmt(v):
    if isinstance(v, float):
        return repr(v).rstrip("0").rstrip(".") if "." in repr(v) and "e" not in repr(v) else repr(v)
    return str(v)


def parse_reference(path):
    """Returns [(keyword names, [(field name, RefDefault, line no)])] for section 2."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out = []
    in2 = False
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("## "):
            in2 = line.startswith("## 2.")
        if in2 and line.startswith("#### *"):
            head = line[5:]
            head = head.split("(")[0] if "(" in head else head
            names = []
            base = None
            for tok in re.split(r"\s*(?:/|\band\b)\s*", head.split(" — ")[0]):
                tok = tok.strip().split()[0] if tok.strip() else ""
                if tok.startswith("*"):
                    base = tok
                    names.append(tok)
                elif tok.startswith("_") and base:
                    names.append(base[: base.rfind("_")] + tok)
            # The table follows the heading (after at most a few lines of text).
            j = i + 1
            while j < len(lines) and not lines[j].startswith("|") and not lines[j].startswith("#") and j < i + 4:
                j += 1
            rows = []
            if j < len(lines) and lines[j].startswith("|"):
                header = [clean(c) for c in lines[j].strip().strip("|").split("|")]
                if "Field" in header and "Def" in header:
                    fi, di = header.index("Field"), header.index("Def")
                    j += 2  # header and separator
                    while j < len(lines) and lines[j].startswith("|"):
                        cells = [c.strip() for c in lines[j].strip().strip("|").split("|")]
                        if len(cells) > max(fi, di):
                            fcell = clean(cells[fi])
                            d = RefDefault(cells[di])
                            if fcell and "unused" not in fcell.lower():
                                inline = dict(re.findall(r"([A-Z][A-Z0-9_]*) [AIF]\d+ \(([^)]*)\)", fcell))
                                for nm in field_names(fcell):
                                    rows.append((nm, RefDefault(inline[nm].strip("'")) if nm in inline else d, j + 1))
                        j += 1
            if names and rows:
                out.append((names, rows))
            i = j if j > i else i + 1
            continue
        i += 1
    return out


def load_xml(kwdir):
    by_name = {}
    for path in sorted(glob.glob(os.path.join(kwdir, "**", "*.xml"), recursive=True)):
        root = ET.parse(path).getroot()
        if root.tag != "keyword":
            continue
        by_name[root.get("name")] = (root, path)
        for a in root.findall("alias"):
            by_name.setdefault(a.get("name"), (root, path))
    return by_name


CARD_WHEN = {}  # field element -> its card's `when` ("" when unconditional)


def data_fields(root):
    """Fields of the data cards (not option pre-cards), in order."""
    fields = []

    def walk(el):
        for ch in el:
            if ch.tag == "card":
                for f in ch:
                    if f.tag == "field":
                        fields.append(f)
                        CARD_WHEN[f] = ch.get("when") or ""
            elif ch.tag == "repeat":
                walk(ch)

    walk(root)
    return fields


def xml_default(f):
    d = f.get("default")
    if d is None:
        return None
    if f.get("type", "real") == "string":
        return d.upper()
    try:
        return float(d)
    except ValueError:
        return d


def same(a, b):
    if isinstance(a, float) and isinstance(b, float):
        return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))
    return a == b


def main(argv):
    ref = argv[1] if len(argv) > 1 else DEFAULT_REF
    kwdir = argv[2] if len(argv) > 2 else DEFAULT_KW
    if not os.path.exists(ref):
        print("reference not found: %s" % ref)
        return 2
    xml = load_xml(kwdir)
    mismatches, kept, missing, zero = [], [], [], []
    compared = 0
    for names, rows in parse_reference(ref):
        for name in names:
            if name not in xml:
                missing.append(name)
                continue
            root, path = xml[name]
            compared += 1
            rel = os.path.relpath(path, REPO)
            kdoc = (root.findtext("doc") or "")
            fields = data_fields(root)
            xnames = [f.get("name") for f in fields]
            xset = set(xnames)
            opt_names = {f.get("name") for o in root.findall("option") for c in o.findall("card")
                         for f in c.findall("field")}

            def pick(nm):
                for a in nm.split("|"):
                    if a in xset:
                        return a
                return nm.split("|")[0]

            krows = [(pick(r[0]), r[1], r[2]) for r in rows]
            # Reference rows that describe option pre-cards (ID/HEADING of _ID) are not data cards.
            krows = [r for r in krows if not (r[0] in opt_names and r[0] not in xset)]
            rnames = [r[0] for r in krows]
            # Names and order.
            sm = difflib.SequenceMatcher(a=rnames, b=xnames, autojunk=False)
            for op, a0, a1, b0, b1 in sm.get_opcodes():
                if op == "equal":
                    continue
                # Trailing fields of the XML that the reference table does not list are not a
                # mismatch (the reference says "brief" or lists the first cards only).
                if op == "insert" and a0 == len(rnames):
                    continue
                msg = "%s (%s): fields: reference %s, XML %s" % (
                    name, rel, " ".join(rnames[a0:a1]) or "-", " ".join(xnames[b0:b1]) or "-")
                extra = fields[b0:b1]
                why = []
                for f in extra:
                    if f.get("doc"):
                        why.append("%s: %s" % (f.get("name"), f.get("doc")))
                    elif CARD_WHEN.get(f):
                        why.append("%s: conditional card (%s)" % (f.get("name"), CARD_WHEN[f]))
                if extra and len(why) == len(extra):
                    kept.append(msg + "  [XML documents: %s]" % "; ".join(sorted(set(why)))[:160])
                else:
                    mismatches.append(msg)
            # Defaults of the fields both have.
            xf = {}
            for f in fields:
                xf.setdefault(f.get("name"), f)
            seen = set()
            for fname, d, lno in krows:
                if fname in seen or fname not in xf:
                    continue
                seen.add(fname)
                f = xf[fname]
                xd = xml_default(f)
                ok = same(d.value, xd) if (d.value is not None or xd is None) else False
                if not ok and d.effective is not None and xd is not None and same(d.effective, xd):
                    ok = True
                if not ok and d.value is None and xd is None:
                    ok = True
                if ok:
                    continue
                msg = "%s (%s): %s default: reference %s (line %d), XML %s" % (
                    name, rel, fname, d.describe(), lno, "none" if xd is None else fmt(xd))
                fdoc = f.get("doc") or ""
                documented = bool(fdoc) and re.search(r"default|means|blank|0 ", fdoc, re.I)
                documented = documented or re.search(r"\b%s\b[^.]*(default|means|blank)" % re.escape(fname), kdoc, re.I)
                if xd is None and f.get("required") == "true":
                    kept.append(msg + "  [XML requires a value]")
                elif d.value is None and d.effective is None and isinstance(xd, float) and xd == 0.0:
                    zero.append(msg)
                elif d.uncertain:
                    kept.append(msg + "  [reference uncertain]")
                elif documented:
                    kept.append(msg + "  [XML documents: %s]" % (fdoc or kdoc)[:120])
                else:
                    mismatches.append(msg)
    print("compared %d keywords with %s" % (compared, ref))
    if missing:
        print("\nin the reference, no XML file: %s" % ", ".join(sorted(set(missing))))
    if kept:
        print("\nkept (reference uncertain or XML documents the choice): %d" % len(kept))
        for m in kept:
            print("  " + m)
    if zero:
        print("\nblank reads as 0 (reference gives no default, XML default 0, which is how a blank "
              "numeric field reads): %d" % len(zero))
        for m in zero:
            print("  " + m)
    print("\nmismatches: %d" % len(mismatches))
    for m in mismatches:
        print("  " + m)
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
