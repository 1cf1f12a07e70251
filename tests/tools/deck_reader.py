"""Minimal fixed-format reader for the decks written by tools/wedge_deck (tests only)."""


def read_deck(path):
    """Return {keyword: [data lines]} in file order (repeated keywords are concatenated) and
    the list of (keyword, [lines]) blocks."""
    blocks = []
    current = None
    with open(path) as fh:
        for raw in fh:
            line = raw.rstrip("\n")
            if line.startswith("$"):
                continue
            if line.startswith("*"):
                current = (line[1:].strip().upper(), [])
                blocks.append(current)
            elif current is not None:
                current[1].append(line)
    return blocks


def fields(line, widths):
    out, pos = [], 0
    for w in widths:
        out.append(line[pos:pos + w].strip())
        pos += w
    return out


def nodes(blocks):
    result = {}
    for kw, lines in blocks:
        if kw == "NODE":
            for ln in lines:
                nid, x, y, z = fields(ln, (8, 16, 16, 16))
                result[int(nid)] = (float(x), float(y), float(z))
    return result


def sph_elements(blocks):
    result = []
    for kw, lines in blocks:
        if kw == "ELEMENT_SPH":
            for ln in lines:
                nid, pid, mass = fields(ln, (8, 8, 16))
                result.append((int(nid), int(pid), float(mass)))
    return result


def elements(blocks, keyword, nnodes):
    result = []
    for kw, lines in blocks:
        if kw == keyword:
            for ln in lines:
                f = fields(ln, (8,) * (2 + nnodes))
                result.append((int(f[0]), int(f[1]), [int(v) for v in f[2:]]))
    return result


def cards(blocks, keyword, width=10):
    """Data lines of every block named `keyword`, split into 10-column fields."""
    out = []
    for kw, lines in blocks:
        if kw == keyword:
            out.append([[ln[i:i + width].strip() for i in range(0, max(len(ln), 80), width)]
                        for ln in lines])
    return out
