"""Reads Pontoon's d3plot VTK XML states with the standard library only (no python3-vtk9).

Pontoon writes each state as `.vtm` (multiblock; its blocks are `.vtu` / `.vtp` files) or as a
single `.vtu` / `.vtp`, binary with appended raw data, zlib compressed, UInt64 headers
(docs/output.md).  This module decodes exactly that layout (and uncompressed appended data or
inline base64 arrays, which VTK writes with other settings), enough to scan a run's arrays
for non-finite values and its points for positions.  Anything else raises VtkError.
"""

import array
import base64
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib


class VtkError(RuntimeError):
    """A state file that cannot be read."""


_TYPES = {"Float64": "d", "Float32": "f", "Int8": "b", "UInt8": "B", "Int16": "h",
          "UInt16": "H", "Int32": "i", "UInt32": "I", "Int64": "q", "UInt64": "Q"}


def read_pvd(run_dir, index="d3plot.pvd"):
    """[(time, path)] of the states listed in DIR/d3plot.pvd, in the index's order."""
    path = os.path.join(run_dir, index)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise VtkError("cannot read %s: %s" % (path, e))
    out = []
    for ds in root.iter("DataSet"):
        out.append((float(ds.get("timestep", "nan")), os.path.join(run_dir, ds.get("file"))))
    return out


def _values(raw, vtype):
    code = _TYPES.get(vtype)
    if code is None:
        raise VtkError("unsupported DataArray type %s" % vtype)
    a = array.array(code)
    usable = len(raw) - len(raw) % a.itemsize
    a.frombytes(raw[:usable])
    if sys.byteorder != "little":
        a.byteswap()
    return a


def _decode_block(data, pos, compressed, header):
    """Bytes of one appended (or base64-decoded) array starting at data[pos]."""
    hsize = struct.calcsize(header)
    if not compressed:
        (n,) = struct.unpack_from("<" + header, data, pos)
        return bytes(data[pos + hsize:pos + hsize + n])
    nblocks, _, _ = struct.unpack_from("<3" + header, data, pos)
    sizes = struct.unpack_from("<%d%s" % (nblocks, header), data, pos + 3 * hsize)
    p = pos + (3 + nblocks) * hsize
    out = []
    for s in sizes:
        try:
            out.append(zlib.decompress(bytes(data[p:p + s])))
        except zlib.error as e:
            raise VtkError("corrupt compressed block: %s" % e)
        p += s
    return b"".join(out)


def _decode_inline(text, compressed, header):
    """An inline base64 array: header and data are encoded separately (VTK's layout)."""
    text = "".join(text.split())
    hsize = struct.calcsize(header)
    if not compressed:
        head_len = 4 * ((hsize + 2) // 3)
        (n,) = struct.unpack("<" + header, base64.b64decode(text[:head_len])[:hsize])
        return base64.b64decode(text[head_len:])[:n]
    # read nblocks from the first three words, then the whole header
    head3 = 4 * ((3 * hsize + 2) // 3)
    nblocks = struct.unpack_from("<" + header, base64.b64decode(text[:head3]), 0)[0]
    head_len = 4 * (((3 + nblocks) * hsize + 2) // 3)
    head = base64.b64decode(text[:head_len])
    sizes = struct.unpack_from("<%d%s" % (nblocks, header), head, 3 * hsize)
    body = base64.b64decode(text[head_len:])
    out, p = [], 0
    for s in sizes:
        out.append(zlib.decompress(body[p:p + s]))
        p += s
    return b"".join(out)


def read_dataset(path):
    """One .vtu / .vtp file: {"points": array (x, y, z flat) or None, "point_data": {name:
    (array, ncomp)}, "cell_data": {...}, "field_data": {...}, "n_points": int}."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as e:
        raise VtkError("cannot read %s: %s" % (path, e))
    cut = data.find(b"<AppendedData")
    appended = None
    if cut >= 0:
        head = data[:cut] + b"</VTKFile>"
        under = data.find(b"_", data.find(b">", cut))
        if under < 0:
            raise VtkError("%s: AppendedData without its '_' marker" % path)
        appended = memoryview(data)[under + 1:]
    else:
        head = data
    try:
        root = ET.fromstring(head)
    except ET.ParseError as e:
        raise VtkError("%s: bad XML: %s" % (path, e))
    compressed = root.get("compressor") is not None
    header = {"UInt64": "Q", "UInt32": "I"}.get(root.get("header_type", "UInt32"))
    if header is None:
        raise VtkError("%s: unsupported header_type" % path)

    def decode(el):
        fmt = el.get("format", "ascii")
        vtype = el.get("type")
        if fmt == "appended":
            if appended is None:
                raise VtkError("%s: appended array without AppendedData" % path)
            raw = _decode_block(appended, int(el.get("offset")), compressed, header)
            return _values(raw, vtype)
        if fmt == "binary":
            return _values(_decode_inline(el.text or "", compressed, header), vtype)
        if fmt == "ascii":
            code = _TYPES.get(vtype)
            if code is None:
                raise VtkError("unsupported DataArray type %s" % vtype)
            words = (el.text or "").split()
            conv = float if code in "fd" else int
            return array.array(code, (conv(w) for w in words))
        raise VtkError("%s: unsupported DataArray format %s" % (path, fmt))

    out = {"points": None, "point_data": {}, "cell_data": {}, "field_data": {}, "n_points": 0}
    grid = root[0] if len(root) else None
    if grid is None:
        raise VtkError("%s: empty VTKFile" % path)
    fd = grid.find("FieldData")
    if fd is not None:
        for el in fd.findall("DataArray"):
            out["field_data"][el.get("Name")] = (decode(el), int(el.get("NumberOfComponents", 1)))
    piece = grid.find("Piece")
    if piece is None:
        return out
    out["n_points"] = int(piece.get("NumberOfPoints", 0))
    pts = piece.find("Points/DataArray")
    if pts is not None:
        out["points"] = decode(pts)
    for sect, key in (("PointData", "point_data"), ("CellData", "cell_data")):
        node = piece.find(sect)
        if node is None:
            continue
        for el in node.findall("DataArray"):
            out[key][el.get("Name")] = (decode(el), int(el.get("NumberOfComponents", 1)))
    return out


def read_state(path):
    """A state file as {block name: dataset} (.vtm: its blocks; .vtu / .vtp: one block named
    after the file's kind, "cells" or "sph")."""
    ext = os.path.splitext(path)[1]
    if ext == ".vtm":
        try:
            root = ET.parse(path).getroot()
        except (OSError, ET.ParseError) as e:
            raise VtkError("cannot read %s: %s" % (path, e))
        blocks = {}
        base = os.path.dirname(path)
        for ds in root.iter("DataSet"):
            f = ds.get("file")
            if not f:
                continue
            name = ds.get("name") or ("block%s" % ds.get("index", len(blocks)))
            blocks[name] = read_dataset(os.path.join(base, f))
        return blocks
    if ext == ".vtp":
        return {"sph": read_dataset(path)}
    if ext == ".vtu":
        return {"cells": read_dataset(path)}
    raise VtkError("%s: not a .vtm, .vtu or .vtp file" % path)
