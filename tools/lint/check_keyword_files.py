#!/usr/bin/python3
"""Check the keyword schema files under keywords/ against the format in keywords/README.md.

Usage: check_keyword_files.py [KEYWORDS_DIR]

Prints one line per problem and exits 1 if there is any, 0 otherwise.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

SUPPORT = {"simulated", "parsed", "ignored"}
TYPES = {"int", "real", "string"}
WIDTHS = {8, 10, 16, 20, 70, 80}
# A field after a one-column marker (the "&" of the second contact MPP card) is 9 wide.
MARKED_WIDTHS = {9}
LINE = 80

ATTRS = {
    "keyword": ({"name", "support"}, {"id_pool"}),
    "doc": (set(), set()),
    "alias": ({"name"}, set()),
    "option": ({"name"}, {"order", "support"}),
    "card": ({"name"}, {"optional", "when", "fixed_width"}),
    "field": ({"name", "type", "width"}, {"default", "required", "allowed", "support", "simulated", "doc"}),
    "unused": ({"width"}, set()),
    "repeat": ({"name"}, set()),
}
CHILDREN = {
    "keyword": {"doc", "alias", "option", "card", "repeat"},
    "option": {"card"},
    "repeat": {"card"},
    "card": {"field", "unused"},
    "doc": set(), "alias": set(), "field": set(), "unused": set(),
}
BOOL = {"true", "false"}
KW_NAME = re.compile(r"^\*[A-Z0-9][A-Z0-9_\-]*$")
FIELD_NAME = re.compile(r"^[A-Z0-9][A-Z0-9_\-/]*$")
IDENT = re.compile(r"^[a-z][a-z0-9_]*$")
INT_RE = re.compile(r"^[+-]?\d+$")
# Fortran-style reals: 1, 1., .5, 1e5, 1.0D5, 1.0+5 (exponent sign without letter)
REAL_RE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+|[+-]\d+)?$")


def parses(typ, text):
    if typ == "int":
        return bool(INT_RE.match(text))
    if typ == "real":
        return bool(REAL_RE.match(text))
    return True


# ---------------------------------------------------------------- predicates
TOKEN = re.compile(r"\s*(?:(?P<num>\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|(?P<str>\"[^\"]*\"|'[^']*')"
                   r"|(?P<op>==|!=|<=|>=|<|>|\(|\)|,|-)|(?P<name>[A-Za-z_][A-Za-z0-9_/\-]*))")


class PredError(Exception):
    pass


def tokenize(text):
    pos, out = 0, []
    text = text.rstrip()
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise PredError("cannot read predicate at %r" % text[pos:])
        pos = m.end()
        kind = m.lastgroup
        out.append((kind, m.group(kind)))
    return out


class Pred:
    """Recursive-descent check of the predicate grammar in keywords/README.md."""

    def __init__(self, text, fields, options):
        self.toks = tokenize(text)
        self.i = 0
        self.fields, self.options = fields, options
        self.errors = []

    def peek(self, value=None):
        if self.i >= len(self.toks):
            return None
        t = self.toks[self.i]
        if value is not None and t[1].lower() != value:
            return None
        return t

    def take(self, value=None):
        t = self.peek(value)
        if t is None:
            raise PredError("expected %s" % (value or "more input"))
        self.i += 1
        return t

    def parse(self):
        self.or_expr()
        if self.i != len(self.toks):
            raise PredError("unexpected %r" % self.toks[self.i][1])
        return self.errors

    def or_expr(self):
        self.and_expr()
        while self.peek("or"):
            self.take()
            self.and_expr()

    def and_expr(self):
        self.not_expr()
        while self.peek("and"):
            self.take()
            self.not_expr()

    def not_expr(self):
        if self.peek("not"):
            self.take()
            self.not_expr()
        else:
            self.cmp_expr()

    def cmp_expr(self):
        self.value()
        t = self.peek()
        if t and t[0] == "op" and t[1] in ("==", "!=", "<", "<=", ">", ">="):
            self.take()
            self.value()
        elif t and t[1].lower() == "in":
            self.take()
            self.take("(")
            self.value()
            while self.peek(","):
                self.take()
                self.value()
            self.take(")")

    def value(self):
        t = self.take()
        kind, v = t
        if kind == "op" and v == "-":
            return self.value()
        if kind == "op" and v == "(":
            self.or_expr()
            self.take(")")
            return
        if kind in ("num", "str"):
            return
        if kind == "name":
            low = v.lower()
            if low in ("and", "or", "not", "in"):
                raise PredError("unexpected %r" % v)
            if low == "option":
                self.take("(")
                n = self.take()
                if n[1] not in self.options:
                    self.errors.append("OPTION(%s) names no declared option" % n[1])
                self.take(")")
                return
            if v in ("NEXT_LINE_STARTS_WITH", "NEXT_LINE_LENGTH"):
                # look at the data line the card would be read from (keywords/README.md)
                self.take("(")
                if v == "NEXT_LINE_STARTS_WITH":
                    self.take()
                self.take(")")
                return
            if low == "abs":
                self.take("(")
                self.or_expr()
                self.take(")")
                return
            if v not in self.fields:
                self.errors.append("field %s is not read before this card" % v)
            return
        raise PredError("unexpected %r" % v)


# ---------------------------------------------------------------- files
def expected_path(root, name, aliases):
    base = name.lstrip("*").lower()
    family = base.split("_")[0]
    fname = base
    if family == "mat":
        nums = sorted(a[5:] for a in aliases if re.match(r"^\*MAT_\d{3}$", a))
        if nums:
            fname = "mat_%s_%s" % (nums[0], base[4:])
    return os.path.join(root, family, fname + ".xml")


def check_card(card, where, err, fields_before, options, in_option):
    cname = card.get("name")
    total = 0
    names = []
    for ch in card:
        if ch.tag == "unused":
            w = ch.get("width", "")
            if not w.isdigit() or int(w) <= 0:
                err("%s: unused width %r is not a positive integer" % (where, w))
            else:
                total += int(w)
            continue
        if ch.tag != "field":
            continue
        fname = ch.get("name", "")
        fw = "%s field %s" % (where, fname)
        if not FIELD_NAME.match(fname):
            err("%s: field name must be upper case (letters, digits, _ - /)" % fw)
        if fname in names:
            err("%s: duplicate field name in card" % fw)
        names.append(fname)
        typ = ch.get("type")
        if typ not in TYPES:
            err("%s: type %r is not one of %s" % (fw, typ, " ".join(sorted(TYPES))))
            typ = "string"
        w = ch.get("width", "")
        if not w.isdigit() or int(w) not in WIDTHS | MARKED_WIDTHS:
            err("%s: width %r is not one of %s" % (fw, w, " ".join(map(str, sorted(WIDTHS)))))
        else:
            total += int(w)
        for b in ("required",):
            if ch.get(b) is not None and ch.get(b) not in BOOL:
                err("%s: %s must be true or false" % (fw, b))
        d = ch.get("default")
        if d is not None and not parses(typ, d.strip()):
            err("%s: default %r does not parse as %s" % (fw, d, typ))
        if d is not None and ch.get("required") == "true":
            err("%s: a required field should not carry a default" % fw)
        sup = ch.get("support")
        if sup is not None and sup not in ("simulated", "ignored"):
            err("%s: support %r is not simulated or ignored" % (fw, sup))
        sim = ch.get("simulated")
        if sim is not None:
            if sup == "ignored":
                err("%s: support=\"ignored\" and simulated=\"...\" exclude each other" % fw)
            if not sim.split():
                err("%s: simulated is empty" % fw)
            for v in sim.split():
                if not parses(typ, v):
                    err("%s: simulated value %r does not parse as %s" % (fw, v, typ))
        a = ch.get("allowed")
        if a is not None:
            vals = a.split()
            if not vals:
                err("%s: allowed is empty" % fw)
            for v in vals:
                if not parses(typ, v):
                    err("%s: allowed value %r does not parse as %s" % (fw, v, typ))
            if d is not None and vals:
                if typ == "int" and parses("int", d) and int(d) not in [int(v) for v in vals if parses("int", v)]:
                    err("%s: default %s is not among the allowed values" % (fw, d))
                elif typ == "real" and parses("real", d):
                    fv = lambda s: float(re.sub(r"([0-9.])([+-]\d+)$", r"\1e\2", s.replace("d", "e").replace("D", "e")))
                    if fv(d) not in [fv(v) for v in vals if parses("real", v)]:
                        err("%s: default %s is not among the allowed values" % (fw, d))
                elif typ == "string" and d not in vals:
                    err("%s: default %s is not among the allowed values" % (fw, d))
    if total > LINE:
        err("%s: widths add up to %d columns (more than %d)" % (where, total, LINE))
    for b in ("optional", "fixed_width"):
        if card.get(b) is not None and card.get(b) not in BOOL:
            err("%s: %s must be true or false" % (where, b))
    if in_option and card.get("optional") == "true":
        err("%s: option cards cannot be optional (later data cards would be dropped)" % where)
    when = card.get("when")
    if when is not None:
        try:
            for e in Pred(when, fields_before, options).parse():
                err("%s: when=%r: %s" % (where, when, e))
        except PredError as e:
            err("%s: when=%r: %s" % (where, when, e))
    return names


def check_file(path, root, err, seen):
    try:
        tree = ET.parse(path)
    except ET.ParseError as e:
        err("%s: not well-formed XML: %s" % (path, e))
        return None
    kw = tree.getroot()
    if kw.tag != "keyword":
        err("%s: root element is <%s>, expected <keyword>" % (path, kw.tag))
        return None
    # elements and attributes
    for el in kw.iter():
        if el.tag not in ATTRS:
            err("%s: element <%s> is not part of the format" % (path, el.tag))
            continue
        req, opt = ATTRS[el.tag]
        for a in el.attrib:
            if a not in req and a not in opt:
                err("%s: <%s> has attribute %r, not part of the format" % (path, el.tag, a))
        for a in req:
            if a not in el.attrib:
                err("%s: <%s> lacks attribute %r" % (path, el.tag, a))
        for ch in el:
            if ch.tag in ATTRS and ch.tag not in CHILDREN[el.tag]:
                err("%s: <%s> may not appear inside <%s>" % (path, ch.tag, el.tag))
        if el.tag != "doc" and el.text and el.text.strip():
            err("%s: <%s> holds text" % (path, el.tag))
    name = kw.get("name", "")
    if not KW_NAME.match(name):
        err("%s: keyword name %r must be upper case and start with *" % (path, name))
    if kw.get("support") not in SUPPORT:
        err("%s: support %r is not one of %s" % (path, kw.get("support"), " ".join(sorted(SUPPORT))))
    pool = kw.get("id_pool")
    if pool is not None and not IDENT.match(pool):
        err("%s: id_pool %r is not a lower-case identifier" % (path, pool))
    docs = kw.findall("doc")
    if len(docs) > 1:
        err("%s: more than one <doc>" % path)
    aliases = [a.get("name", "") for a in kw.findall("alias")]
    for a in aliases:
        if not KW_NAME.match(a):
            err("%s: alias %r must be upper case and start with *" % (path, a))
    for n in [name] + aliases:
        if n in seen:
            err("%s: name %s is already used by %s" % (path, n, seen[n]))
        else:
            seen[n] = path
    exp = expected_path(root, name, aliases)
    if os.path.normpath(exp) != os.path.normpath(path):
        err("%s: file for %s should be %s" % (path, name, os.path.relpath(exp, root)))
    # options
    options = []
    for o in kw.findall("option"):
        on = o.get("name", "")
        if not re.match(r"^[A-Z0-9][A-Z0-9_\-]*$", on):
            err("%s: option name %r must be upper case" % (path, on))
        if on in options:
            err("%s: option %s declared twice" % (path, on))
        options.append(on)
        if o.get("order") is not None and not INT_RE.match(o.get("order")):
            err("%s: option %s order %r is not an integer" % (path, on, o.get("order")))
    # cards in reading order: option cards (by order), then data
    fields = set()
    card_names = set()

    def card(c, where, in_option):
        cn = c.get("name", "")
        key = where.split(" card ")[0] + "/" + cn
        if key in card_names:
            err("%s: card name %r used twice" % (where, cn))
        card_names.add(key)
        fields.update(check_card(c, where, err, set(fields), options, in_option))

    opts = sorted(kw.findall("option"), key=lambda o: int(o.get("order", "0")) if INT_RE.match(o.get("order", "0")) else 0)
    for o in opts:
        for c in o.findall("card"):
            card(c, "%s option %s card %s" % (path, o.get("name"), c.get("name")), True)
    nrep = 0
    for el in kw:
        if el.tag == "card":
            card(el, "%s card %s" % (path, el.get("name")), False)
        elif el.tag == "repeat":
            nrep += 1
            if not el.findall("card"):
                err("%s: repeat %s has no cards" % (path, el.get("name")))
            for c in el.findall("card"):
                card(c, "%s repeat %s card %s" % (path, el.get("name"), c.get("name")), False)
    if nrep > 1:
        err("%s: more than one <repeat> (the reader cannot tell where one ends)" % path)
    return name


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "keywords")
    root = os.path.normpath(root)
    problems = []
    err = problems.append
    seen = {}
    n = 0
    if not os.path.isdir(root):
        print("%s: not a directory" % root)
        return 1
    for dirpath, dirs, files in os.walk(root):
        dirs.sort()
        for f in sorted(files):
            p = os.path.join(dirpath, f)
            if f.endswith(".xml"):
                n += 1
                check_file(p, root, err, seen)
            elif os.path.relpath(p, root) not in ("README.md",):
                err("%s: not an .xml schema file" % p)
    if n == 0:
        err("%s: no keyword files found" % root)
    for p in problems:
        print(p)
    print("%d keyword files checked, %d problem(s)" % (n, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
