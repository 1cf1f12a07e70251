"""Classic shell benchmark decks with their published answers (tools/shell_deck).

Each builder returns a ShellModel: nodes, four-node shells, parts, node sets, constraints,
loads and outputs, plus `references`, the answers to compare with (value, node, quantity,
source).  ShellModel.deck_text() writes the LS-DYNA keyword deck (fixed format, cards laid
out as keywords/**/*.xml and the LS-DYNA manual give them) and ShellModel.sidecar() the JSON
sidecar.

Static benchmarks are run as slow dynamic problems: the load follows a smooth ramp
(1 - cos(pi t / T_ramp)) / 2 sampled on *DEFINE_CURVE, then holds; the static answer is the
mean over the hold window.  T_ramp and the hold are whole multiples of an estimate of the
first period of the loaded mode (`period_estimate` in the sidecar), so that the residual
vibration is a few per cent of the static value and averages out over the hold.
"""

import json
import math
import os

from . import kfile

KAPPA = 5.0 / 6.0             # transverse shear factor of a homogeneous plate
G_FT = 32.174                 # ft/s^2, standard gravity in the Scordelis-Lo roof's units

MH = "MacNeal, R.H. and Harder, R.L. (1985), A proposed standard set of problems to test " \
     "finite element accuracy, Finite Elements in Analysis and Design 1, 3-20"
TIMOSHENKO = "Timoshenko, S. and Woinowsky-Krieger, S. (1959), Theory of Plates and Shells, " \
             "2nd ed., McGraw-Hill"

# DOF codes of *LOAD_NODE_POINT / *BOUNDARY_PRESCRIBED_MOTION: 1-3 forces, 5-7 moments
DOF_NAMES = {1: "x-force", 2: "y-force", 3: "z-force", 5: "x-moment", 6: "y-moment",
             7: "z-moment"}


class DeckError(ValueError):
    """Invalid combination of options (reported to the user, exit status 2)."""


# --------------------------------------------------------------------------------------
# small helpers
# --------------------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def quad_normal(p):
    """Normal of a four-node shell (cross product of the diagonals, length = 2 x area of
    the projected quadrilateral)."""
    return cross(sub(p[2], p[0]), sub(p[3], p[1]))


def quad_area(p):
    """Area of a bilinear quadrilateral (2x2 Gauss rule on |x_xi x x_eta|)."""
    g = 1.0 / math.sqrt(3.0)
    area = 0.0
    for xi in (-g, g):
        for eta in (-g, g):
            dxi = [0.25 * (-(1 - eta) * p[0][c] + (1 - eta) * p[1][c] + (1 + eta) * p[2][c]
                           - (1 + eta) * p[3][c]) for c in range(3)]
            deta = [0.25 * (-(1 - xi) * p[0][c] - (1 + xi) * p[1][c] + (1 + xi) * p[2][c]
                            + (1 - xi) * p[3][c]) for c in range(3)]
            area += norm(cross(dxi, deta))
    return area


def gauss_legendre(n):
    """Points and weights of the n-point Gauss-Legendre rule on [-1, 1]."""
    if n == 1:
        return [0.0], [2.0]
    pts, wts = [], []
    for i in range(1, n + 1):
        x = math.cos(math.pi * (i - 0.25) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x * x - 1.0)
            dx = p1 / dp
            x -= dx
            if abs(dx) < 1e-16:
                break
        pts.append(x)
        wts.append(2.0 / ((1.0 - x * x) * dp * dp))
    return pts, wts


def smooth_ramp(t_ramp, t_end, samples=24):
    """Curve points of (1 - cos(pi t / t_ramp)) / 2 up to t_ramp, then 1 to 10 x t_end."""
    pts = [(t_ramp * k / samples, 0.5 * (1.0 - math.cos(math.pi * k / samples)))
           for k in range(samples + 1)]
    pts.append((10.0 * t_end, 1.0))
    return [(float("%.6g" % a), float("%.6g" % o)) for a, o in pts]


def r6(value):
    """A real rounded to 6 significant digits (fits a 10-column field)."""
    return float("%.6g" % value)


def split_edge(nids, coords):
    """Consistent (trapezoidal) weights of a uniform line load over the nodes of an edge:
    each node gets half the length of its neighbouring segments; weights sum to one."""
    n = len(nids)
    lengths = [norm(sub(coords[nids[k + 1]], coords[nids[k]])) for k in range(n - 1)]
    total = sum(lengths)
    w = [0.0] * n
    for k, ln in enumerate(lengths):
        w[k] += 0.5 * ln / total
        w[k + 1] += 0.5 * ln / total
    return w


# --------------------------------------------------------------------------------------
# the model
# --------------------------------------------------------------------------------------

class ShellModel:
    def __init__(self, benchmark, title, units):
        self.benchmark = benchmark
        self.title = title
        self.units = units
        self.coords = {}          # nid -> (x, y, z)
        self.shells = []          # (eid, pid, [n1, n2, n3, n4])
        self.parts = []           # dicts: pid, title, secid, mid
        self.sections = []        # dicts: secid, elform, shrf, nip, t
        self.composites = []      # dicts: pid, title, elform, shrf, plies [(mid, t, angle)]
        self.materials = []       # (keyword, [(names, values), ...], title)
        self.node_sets = []       # (sid, title, [nids])
        self.spcs = []            # (sid, (dx, dy, dz, rx, ry, rz))
        self.loads = {}           # (nid, dof) -> value (curve 1)
        self.segment_loads = []   # (lcid, sf, [n1..n4])
        self.body_z = None        # (lcid, sf)
        self.curves = []          # (lcid, title, points)
        self.init_vel = []        # (nid, (vx, vy, vz, vxr, vyr, vzr))
        self.rigid_motion = []    # (pid, dof, vad, lcid, sf)
        self.contacts = []        # (keyword, card1 values, heading)
        self.history = []         # node IDs for nodout
        self.extra_db = []        # extra *DATABASE_ ascii files
        self.end_time = None
        self.out_dt = None
        self.notes = []           # header comments and sidecar notes
        self.references = []      # dicts
        self.parameters = {}
        self.period_estimate = None
        self.load_curve = 1
        self.ramp = None          # (t_ramp, t_end)
        self.expected_normals = None   # callable xyz -> direction the normals must follow
        self.hourglass = None     # (IHQ, QM): *HOURGLASS 1 on every part; None: the default

    # mesh -----------------------------------------------------------------------------
    def node(self, xyz):
        nid = len(self.coords) + 1
        self.coords[nid] = tuple(float(v) for v in xyz)
        return nid

    def grid(self, nu, nv, pos, pid, nid_grid=None):
        """Nodes pos(i, j) for i in 0..nu, j in 0..nv (reusing nid_grid entries that are
        given) and shells (i,j) (i+1,j) (i+1,j+1) (i,j+1).  Returns the node-ID grid."""
        ids = [[None] * (nv + 1) for _ in range(nu + 1)]
        for i in range(nu + 1):
            for j in range(nv + 1):
                if nid_grid is not None and nid_grid[i][j] is not None:
                    ids[i][j] = nid_grid[i][j]
                else:
                    ids[i][j] = self.node(pos(i, j))
        for i in range(nu):
            for j in range(nv):
                self.shell(pid, [ids[i][j], ids[i + 1][j], ids[i + 1][j + 1], ids[i][j + 1]])
        return ids

    def shell(self, pid, nodes):
        self.shells.append((len(self.shells) + 1, pid, list(nodes)))

    def node_set(self, title, nids):
        sid = len(self.node_sets) + 1
        self.node_sets.append((sid, title, sorted(set(nids))))
        return sid

    def spc(self, title, nids, dofs):
        sid = self.node_set(title, nids)
        self.spcs.append((sid, tuple(dofs)))
        return sid

    def add_load(self, nid, dof, value):
        key = (nid, dof)
        self.loads[key] = self.loads.get(key, 0.0) + value

    def total_load(self, dof):
        return sum(v for (n, d), v in self.loads.items() if d == dof)

    def check_mesh(self):
        """Every shell has positive area and, where the builder says which way the surface
        faces, a normal on that side.  Raises DeckError otherwise."""
        for eid, _, ns in self.shells:
            p = [self.coords[n] for n in ns]
            nrm = quad_normal(p)
            if norm(nrm) <= 0.0:
                raise DeckError("shell %d is degenerate" % eid)
            # the two triangles must face the same way (no bow-tie or inverted element)
            t1 = cross(sub(p[1], p[0]), sub(p[3], p[0]))
            t2 = cross(sub(p[3], p[2]), sub(p[1], p[2]))
            if dot(t1, nrm) <= 0.0 or dot(t2, nrm) <= 0.0:
                raise DeckError("shell %d is inverted or not convex (skew too large for "
                                "this mesh?)" % eid)
            if self.expected_normals is not None:
                c = tuple(sum(q[k] for q in p) / 4.0 for k in range(3))
                if dot(nrm, self.expected_normals(c)) <= 0.0:
                    raise DeckError("shell %d faces the wrong way" % eid)

    # time -----------------------------------------------------------------------------
    def static_ramp(self, period, ramp_periods, hold_periods):
        """Smooth ramp over ramp_periods x the estimated first period, then a hold."""
        self.period_estimate = period
        t_ramp = r6(ramp_periods * period)
        t_end = r6(t_ramp + hold_periods * period)
        self.ramp = (t_ramp, t_end)
        self.end_time = t_end
        self.out_dt = r6(t_end / 400.0)
        self.curves.append((self.load_curve, "smooth load ramp, then hold",
                            smooth_ramp(t_ramp, t_end)))
        return t_ramp, t_end

    def window(self):
        return [self.ramp[0], self.ramp[1]] if self.ramp else None

    def scale_load(self, factor):
        """Scale the static load ramp's ordinates by `factor` and, linear references being
        proportional to the load, their values (an explicit run is geometrically nonlinear; a
        small factor gives the linear answer the references state)."""
        if self.ramp is None:
            raise DeckError("--load-factor needs a static benchmark (a load ramp and hold)")
        for k, (lcid, title, points) in enumerate(self.curves):
            if lcid == self.load_curve:
                self.curves[k] = (lcid, title + " x %g" % factor, [(t, y * factor) for t, y in points])
        for ref in self.references:
            if not ref.get("linear"):
                raise DeckError("--load-factor: reference %r is not linear in the load" % ref["quantity"])
            ref["value"] *= factor
            ref["load_factor"] = factor
        self.parameters["load_factor"] = factor
        self.notes.append("load scaled by %g (curve %d ordinates); the references are scaled "
                          "alike; applied_totals are at curve value 1" % (factor, self.load_curve))

    # output ---------------------------------------------------------------------------
    def deck_text(self, command=""):
        self.check_mesh()
        d = kfile.Deck()
        d.comment("pontoon deck: %s" % self.title)
        if command:
            d.comment("generated by: " + command)
        d.comment("units:    " + self.units)
        for note in self.notes:
            d.comment(note)
        for ref in self.references:
            value = ("%.6g" % ref["value"]) if ref["value"] is not None else \
                "from tools/clt (%s)" % ref.get("clt_quantity")
            d.comment("reference: %s = %s at %s (%s)" % (
                ref["quantity"], value, ref["where"], ref["source_short"]))
        d.comment("the reference answers, their sources and the nodes to compare are in the "
                  "JSON sidecar (this deck's name + .json)")
        d.keyword("KEYWORD")
        d.keyword("TITLE")
        d.raw(self.title[:80])
        d.keyword("CONTROL_TERMINATION")
        d.card(["ENDTIM", "ENDCYC", "DTMIN", "ENDENG", "ENDMAS"],
               [self.end_time, 0, 0.0, 0.0, 0.0])
        for sec in self.sections:
            d.keyword("SECTION_SHELL")
            d.card(["SECID", "ELFORM", "SHRF", "NIP", "PROPT", "QR/IRID", "ICOMP", "SETYP"],
                   [sec["secid"], sec["elform"], sec["shrf"], float(sec["nip"]), 1.0, 0.0, 0, 1])
            t = sec["t"]
            d.card(["T1", "T2", "T3", "T4", "NLOC", "MAREA", "IDOF", "EDGSET"],
                   [t, t, t, t, 0.0, 0.0, 0.0, 0])
        hgid = 0
        if self.hourglass is not None:
            hgid = 1
            d.keyword("HOURGLASS")
            d.card(["HGID", "IHQ", "QM"], [hgid, self.hourglass[0], self.hourglass[1]])
        for part in self.parts:
            d.part(part["title"], part["pid"], part["secid"], part["mid"], hgid=hgid)
        for comp in self.composites:
            d.keyword("PART_COMPOSITE")
            d.raw("$#" + "title".rjust(78))
            d.raw(comp["title"][:80])
            d.card(["PID", "ELFORM", "SHRF", "NLOC", "MAREA", "HGID", "ADPOPT", "ITHELFRM"],
                   [comp["pid"], comp["elform"], comp["shrf"], 0.0, 0.0, hgid, 0, 0])
            names = ["MID1", "THICK1", "B1", "TMID1", "MID2", "THICK2", "B2", "TMID2"]
            plies = comp["plies"]
            for k in range(0, len(plies), 2):
                vals = []
                for mid, t, b in plies[k:k + 2]:
                    vals += [mid, t, float(b), 0]
                d.card(names, vals)
        for keyword, cards, title in self.materials:
            d.keyword(keyword + ("_TITLE" if title else ""))
            if title:
                d.raw(title[:80])
            for names, values in cards:
                d.card(names, values)
        d.keyword("NODE")
        d.raw(kfile.NODE_HEADER)
        for nid in sorted(self.coords):
            d.raw(kfile.node_line(nid, *self.coords[nid]))
        d.keyword("ELEMENT_SHELL")
        d.raw(kfile.SHELL_HEADER)
        for eid, pid, ns in self.shells:
            d.raw(kfile.element_line(eid, pid, ns))
        for sid, title, nids in self.node_sets:
            d.node_set(sid, nids, title)
        for sid, dofs in self.spcs:
            d.keyword("BOUNDARY_SPC_SET")
            d.card(["NSID", "CID", "DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"],
                   [sid, 0] + [int(v) for v in dofs])
        if self.loads:
            d.keyword("LOAD_NODE_POINT")
            d.comment("DOF 1-3 forces along x, y, z; 5-7 moments about x, y, z (curve %d "
                      "x SF)" % self.load_curve)
            d.raw("$#     nid       dof      lcid        sf       cid        m1        m2"
                  "        m3")
            for (nid, dof), value in sorted(self.loads.items()):
                d.raw(kfile.fmt_int(nid) + kfile.fmt_int(dof) + kfile.fmt_int(self.load_curve)
                      + kfile.fmt_real(value) + kfile.fmt_int(0))
        if self.segment_loads:
            d.keyword("LOAD_SEGMENT")
            d.comment("positive pressure acts against the segment normal (right-hand rule "
                      "N1-N2-N3-N4)")
            d.raw("$#    lcid        sf        at        n1        n2        n3        n4")
            for lcid, sf, ns in self.segment_loads:
                d.raw(kfile.fmt_int(lcid) + kfile.fmt_real(sf) + kfile.fmt_real(0.0)
                      + "".join(kfile.fmt_int(n) for n in ns))
        if self.body_z is not None:
            d.keyword("LOAD_BODY_Z")
            d.comment("a positive value pulls towards the negative z axis (gravity)")
            d.card(["LCID", "SF", "LCIDDR", "XC", "YC", "ZC", "CID"],
                   [self.body_z[0], self.body_z[1], 0, 0.0, 0.0, 0.0, 0])
        if self.init_vel:
            d.keyword("INITIAL_VELOCITY_NODE")
            d.raw("$#     nid        vx        vy        vz       vxr       vyr       vzr")
            for nid, v in self.init_vel:
                d.raw(kfile.fmt_int(nid) + "".join(kfile.fmt_real(r6(c)) for c in v))
        for pid, dof, vad, lcid, sf in self.rigid_motion:
            d.keyword("BOUNDARY_PRESCRIBED_MOTION_RIGID")
            d.card(["PID", "DOF", "VAD", "LCID", "SF", "VID", "DEATH", "BIRTH"],
                   [pid, dof, vad, lcid, sf, 0, 1.0e28, 0.0])
        for keyword, card1, heading in self.contacts:
            d.keyword(keyword + "_ID")
            d.raw("$#     cid" + "heading".rjust(70))
            d.raw(kfile.fmt_int(card1[0]) + heading[:70])
            d.card(["SURFA", "SURFB", "SURFATYP", "SURFBTYP", "SABOXID", "SBBOXID", "SAPR",
                    "SBPR"], card1[1:])
            d.card(["FS", "FD", "DC", "VC", "VDC", "PENCHK", "BT", "DT"],
                   [0.2, 0.2, 0.0, 0.0, 0.0, 0, 0.0, 1.0e20])
            d.card(["SFSA", "SFSB", "SAST", "SBST", "SFSAT", "SFSBT", "FSF", "VSF"],
                   [1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0])
        for lcid, title, points in self.curves:
            d.curve(lcid, points, title)
        for name in ["GLSTAT"] + (["NODOUT"] if self.history else []) + self.extra_db:
            d.keyword("DATABASE_" + name)
            d.card(["DT", "BINARY", "LCUR", "IOOPT"], [self.out_dt, 1, 0, 1])
        if self.history:
            d.keyword("DATABASE_HISTORY_NODE")
            d.raw("$#     id1       id2       id3       id4       id5       id6       id7"
                  "       id8")
            d.id_lines(self.history)
        d.keyword("DATABASE_BINARY_D3PLOT")
        d.card(["DT", "LCDT", "BEAM", "NPLTC", "PSETID"], [r6(self.end_time / 20.0), 0, 0, 0, 0])
        d.keyword("END")
        for line in d.lines:
            if len(line) > 80:
                raise DeckError("line longer than 80 columns: %r" % line)
        return d.text()

    def sidecar(self, deck_name, command=""):
        loads = {}
        for dof in sorted({d for _, d in self.loads}):
            loads[DOF_NAMES[dof]] = self.total_load(dof)
        return {
            "format": 1,
            "benchmark": self.benchmark,
            "deck": deck_name,
            "title": self.title,
            "command": command,
            "units": self.units,
            "parameters": self.parameters,
            "mesh": {"nodes": len(self.coords), "shells": len(self.shells)},
            "applied_totals": loads,
            "time": {"end": self.end_time, "ramp": self.ramp[0] if self.ramp else None,
                     "hold_window": self.window(), "period_estimate": self.period_estimate,
                     "output_interval": self.out_dt},
            "history_nodes": list(self.history),
            "references": self.references,
            "notes": self.notes,
        }


def reference(quantity, value, where, source, source_short, compare, **extra):
    ref = {"quantity": quantity, "value": value, "where": where, "source": source,
           "source_short": source_short, "compare": compare}
    ref.update(extra)
    return ref


def add_elastic(model, mid, rho, e, nu, title=None):
    model.materials.append(("MAT_ELASTIC", [(["MID", "RO", "E", "PR", "DA", "DB"],
                                             [mid, rho, e, nu, 0.0, 0.0])], title))


def add_shell_part(model, pid, title, mid, elform, nip, t, shrf=KAPPA):
    secid = len(model.sections) + 1
    model.sections.append({"secid": secid, "elform": elform, "shrf": r6(shrf) if shrf != KAPPA
                           else 0.833333, "nip": nip, "t": t})
    model.parts.append({"pid": pid, "title": title, "secid": secid, "mid": mid})


def cantilever_period(e, i_area, rho, area, length):
    """First bending period of a clamped-free beam, 2 pi / (1.8751^2 sqrt(EI / (rho A L^4)))."""
    return 2.0 * math.pi / (1.8751 ** 2 * math.sqrt(e * i_area / (rho * area * length ** 4)))


# --------------------------------------------------------------------------------------
# cantilever strip (MacNeal-Harder straight beam)
# --------------------------------------------------------------------------------------

MH_BEAM = {"length": 6.0, "width": 0.2, "thickness": 0.1, "E": 1.0e7, "nu": 0.3,
           "rho": 7.3e-4, "nx": 6, "ny": 1}
MH_BEAM_ANSWERS = {"shear": 0.4321, "inplane": 0.1081, "extension": 3.0e-5}
MH_UNITS = "the benchmark's own consistent units (MacNeal-Harder: inch, lbf, s; density " \
           "lbf s^2/in^4, not part of the static benchmark, only sets the time scale)"


def cantilever(length, width, thickness, e, nu, rho, nx, ny, load, value, skew=0.0,
               pattern="parallelogram", elform=2, nip=5, ramp_periods=4, hold_periods=2):
    if nx < 1 or ny < 1:
        raise DeckError("--nx and --ny must be at least 1")
    if not -80.0 < skew < 80.0:
        raise DeckError("--skew must be between -80 and 80 degrees")
    if skew and nx < 2:
        raise DeckError("--skew needs at least two elements along the length")
    m = ShellModel("cantilever", "Cantilever %gx%gx%g, %dx%d, %s load%s (%s units)" % (
        length, width, thickness, nx, ny, load,
        ", %s %g deg" % (pattern[:5], skew) if skew else "",
        "MacNeal-Harder" if _is_mh(length, width, thickness, e, nu) else "consistent"), MH_UNITS)
    tan = math.tan(math.radians(skew))

    def pos(i, j):
        y = width * j / ny
        x = length * i / nx
        if 0 < i < nx and skew:
            sign = 1.0 if pattern == "parallelogram" else (1.0 if i % 2 else -1.0)
            x += sign * (y - 0.5 * width) * tan
        return (x, y, 0.0)

    m.expected_normals = lambda c: (0.0, 0.0, 1.0)
    add_elastic(m, 1, rho, e, nu)
    add_shell_part(m, 1, "strip", 1, elform, nip, thickness)
    ids = m.grid(nx, ny, pos, 1)
    root = [ids[0][j] for j in range(ny + 1)]
    tip = [ids[nx][j] for j in range(ny + 1)]
    m.spc("clamped end x = 0", root, (1, 1, 1, 1, 1, 1))
    w = split_edge(tip, m.coords)
    g = e / (2.0 * (1.0 + nu))
    area = width * thickness
    i_out = width * thickness ** 3 / 12.0
    i_in = thickness * width ** 3 / 12.0
    if load in ("shear", "inplane"):
        # tip shear across the thickness (z) or across the width (y, in-plane)
        dof, comp, i_load, i_text = ((3, "z-displacement", i_out, "b t^3 / 12") if load ==
                                     "shear" else (2, "y-displacement", i_in, "t b^3 / 12"))
        sign = 1.0
        bend = value * length ** 3 / (3.0 * e * i_load)
        shear = value * length / (KAPPA * g * area)
        ref = bend + shear
        formula = "P L^3 / (3 E I) + P L / (k G b t), I = %s, k = 5/6" % i_text
        period = cantilever_period(e, i_load, rho, area, length)
    elif load == "extension":
        dof, sign, comp = 1, 1.0, "x-displacement"
        bend, shear = value * length / (e * area), 0.0
        ref = bend
        formula = "P L / (E b t)"
        period = 4.0 * length / math.sqrt(e / rho)
    elif load == "moment":
        # M_y = -M lifts the tip (+z) for M > 0
        dof, sign, comp = 6, -1.0, "z-displacement"
        bend, shear = value * length ** 2 / (2.0 * e * i_out), 0.0
        ref = bend
        formula = "M L^2 / (2 E I), I = b t^3 / 12 (moment about y applied as M_y = -M)"
        period = cantilever_period(e, i_out, rho, area, length)
    else:
        raise DeckError("unknown load %r" % load)
    for nid, wk in zip(tip, w):
        m.add_load(nid, dof, sign * value * wk)
    m.history = tip
    t_ramp, t_end = m.static_ramp(period, ramp_periods, hold_periods)
    source = "Euler-Bernoulli beam theory" + (" with Timoshenko shear deflection" if shear
                                              else "")
    literature = None
    if _is_mh(length, width, thickness, e, nu) and load in MH_BEAM_ANSWERS:
        literature = {"value_per_unit_load": MH_BEAM_ANSWERS[load], "source": MH,
                      "where": "straight cantilever beam test, theoretical tip displacement"}
    m.references.append(reference(
        "tip " + comp, ref, "the tip nodes x = %g (mean)" % length, source + ": " + formula,
        "beam theory", {"nodes": tip, "component": comp, "statistic": "mean over the nodes "
                        "and over the hold window", "window": m.window()},
        bending_part=bend, shear_part=shear, linear=True, literature=literature,
        skew_note="the exact answer does not depend on the mesh skew" if skew else None))
    if load in ("shear", "moment"):
        m.notes.append("plate-strip bound: a strip whose anticlastic curvature is restrained "
                       "is stiffer by 1/(1 - nu^2) = %.4g; beam theory (free edges) is the "
                       "reference" % (1.0 / (1.0 - nu * nu)))
    m.parameters = {"length": length, "width": width, "thickness": thickness, "E": e, "nu": nu,
                    "rho": rho, "nx": nx, "ny": ny, "load": load, "value": value,
                    "skew_deg": skew, "skew_pattern": pattern if skew else None,
                    "elform": elform, "nip": nip}
    return m


def _is_mh(length, width, thickness, e, nu):
    return (length, width, thickness, e, nu) == (6.0, 0.2, 0.1, 1.0e7, 0.3)


# --------------------------------------------------------------------------------------
# MacNeal-Harder twisted beam
# --------------------------------------------------------------------------------------

TWISTED = {"length": 12.0, "width": 1.1, "thickness": 0.32, "E": 29.0e6, "nu": 0.22,
           "rho": 7.3e-4, "twist_deg": 90.0, "nx": 12, "ny": 2}
# theoretical tip displacement along the load for P = 1 (MacNeal and Harder 1985)
TWISTED_ANSWERS = {"in-plane": 5.424e-3, "out-of-plane": 1.754e-3}


def twisted_beam(load, value=1.0, nx=12, ny=2, elform=2, nip=5, ramp_periods=4,
                 hold_periods=2):
    T = TWISTED
    if nx < 1 or ny < 1:
        raise DeckError("--nx and --ny must be at least 1")
    m = ShellModel("twisted-beam", "MacNeal-Harder twisted beam %dx%d, %s tip load "
                   "(inch, lbf)" % (nx, ny, load), MH_UNITS)
    L, b, t = T["length"], T["width"], T["thickness"]
    twist = math.radians(T["twist_deg"])

    def pos(i, j):
        x = L * i / nx
        s = -0.5 * b + b * j / ny
        th = twist * x / L
        return (x, s * math.cos(th), s * math.sin(th))

    def outward(c):
        th = twist * c[0] / L
        return (0.0, -math.sin(th), math.cos(th))

    m.expected_normals = outward
    add_elastic(m, 1, T["rho"], T["E"], T["nu"])
    add_shell_part(m, 1, "twisted beam", 1, elform, nip, t)
    ids = m.grid(nx, ny, pos, 1)
    root = [ids[0][j] for j in range(ny + 1)]
    tip = [ids[nx][j] for j in range(ny + 1)]
    m.spc("clamped root x = 0", root, (1, 1, 1, 1, 1, 1))
    # the tip section lies in the x-z plane (90 degree twist): its width is along z
    tip_width = (0.0, math.cos(twist), math.sin(twist))
    tip_normal = outward((L, 0.0, 0.0))
    if load == "in-plane":
        direction = tip_width
    elif load == "out-of-plane":
        direction = tip_normal
    else:
        raise DeckError("unknown load %r" % load)
    w = split_edge(tip, m.coords)
    for nid, wk in zip(tip, w):
        for k, comp in enumerate(direction):
            if abs(comp) > 1e-12:
                m.add_load(nid, k + 1, value * wk * comp)
    axis = max(range(3), key=lambda k: abs(direction[k]))
    comp = "xyz"[axis] + "-displacement"
    area = b * t
    i_weak = b * t ** 3 / 12.0
    period = cantilever_period(T["E"], i_weak, T["rho"], area, L)
    m.static_ramp(period, ramp_periods, hold_periods)
    m.history = tip
    ref_value = TWISTED_ANSWERS[load] * value * (1.0 if direction[axis] > 0 else -1.0)
    m.references.append(reference(
        "tip " + comp, ref_value, "the tip nodes x = 12 (mean)",
        MH + ": twisted beam test, theoretical tip displacement in the load direction "
        "(%.4g for P = 1)" % TWISTED_ANSWERS[load], "MacNeal-Harder 1985",
        {"nodes": tip, "component": comp, "statistic": "mean over the nodes and over the "
         "hold window", "window": m.window()}, linear=True,
        load_direction=list(direction)))
    m.notes.append("root width along y, twist about x to the tip width along z; 'in-plane' "
                   "is along the tip's width (z, 5.424e-3), 'out-of-plane' along the tip's "
                   "normal (y, 1.754e-3); some texts name the loads after the root instead")
    m.parameters = dict(T, nx=nx, ny=ny, load=load, value=value, elform=elform, nip=nip)
    return m


# --------------------------------------------------------------------------------------
# Scordelis-Lo roof
# --------------------------------------------------------------------------------------

SCORDELIS = {"radius": 25.0, "length": 50.0, "angle_deg": 40.0, "thickness": 0.25,
             "E": 4.32e8, "nu": 0.0, "load_per_area": 90.0}
SCORDELIS_ANSWER = 0.3024


def scordelis_lo(n, load="gravity", elform=2, nip=5, ramp_periods=3, hold_periods=2):
    S = SCORDELIS
    if n < 1:
        raise DeckError("-n must be at least 1")
    R, L, t = S["radius"], S["length"], S["thickness"]
    phi = math.radians(S["angle_deg"])
    q = S["load_per_area"]
    rho = r6(q / (t * G_FT))
    m = ShellModel("scordelis-lo", "Scordelis-Lo roof, quarter, %dx%d, %s load (ft, lbf, s, "
                   "slug)" % (n, n, load),
                   "ft, lbf, s, slug (consistent); E = 4.32e8 lbf/ft^2, load 90 lbf/ft^2 of "
                   "surface; density %g slug/ft^3 makes the weight rho t g = 90 with g = %g "
                   "ft/s^2" % (rho, G_FT))
    # x along the axis (x = 0 diaphragm, x = L/2 midspan), crown on y = 0, axis at y = z = 0

    def pos(i, j):
        a = phi * j / n
        return (0.5 * L * i / n, R * math.sin(a), R * math.cos(a))

    m.expected_normals = lambda c: (0.0, c[1], c[2])
    add_elastic(m, 1, rho, S["E"], S["nu"])
    add_shell_part(m, 1, "roof", 1, elform, nip, t)
    ids = m.grid(n, n, pos, 1)
    diaphragm = [ids[0][j] for j in range(n + 1)]
    midspan = [ids[n][j] for j in range(n + 1)]
    crown = [ids[i][0] for i in range(n + 1)]
    m.spc("rigid diaphragm x = 0: uy = uz = 0, rotation about x = 0", diaphragm,
          (0, 1, 1, 1, 0, 0))
    m.spc("symmetry x = L/2: ux = 0, rotations about y and z = 0", midspan, (1, 0, 0, 0, 1, 1))
    m.spc("symmetry y = 0 (crown): uy = 0, rotations about x and z = 0", crown,
          (0, 1, 0, 1, 0, 1))
    if load == "gravity":
        m.body_z = (m.load_curve, G_FT)
        total = None
    elif load == "nodal":
        for _, _, ns in m.shells:
            a = quad_area([m.coords[k] for k in ns])
            for k in ns:
                m.add_load(k, 3, -q * a / 4.0)
        total = m.total_load(3)
    else:
        raise DeckError("unknown load %r" % load)
    target = ids[n][n]
    # first period from the static deflection under the weight: 2 pi sqrt(delta / g)
    period = 2.0 * math.pi * math.sqrt(SCORDELIS_ANSWER / G_FT)
    m.static_ramp(period, ramp_periods, hold_periods)
    m.history = [target, ids[n][0]]
    m.references.append(reference(
        "z-displacement", -SCORDELIS_ANSWER, "node %d, midspan of the free edge" % target,
        MH + ": Scordelis-Lo roof, vertical displacement at the midside of the free edge "
        "0.3024 (downwards)", "MacNeal-Harder 1985",
        {"node": target, "component": "z-displacement", "statistic": "mean over the hold "
         "window", "window": m.window()}, linear=True,
        alternative={"value": -0.3086, "source": "Scordelis and Lo (1964) deep-shell "
                     "solution, quoted by later authors as 0.3086"}))
    m.notes.append("quarter model: diaphragm at x = 0, symmetry at x = 25 (midspan) and y = 0 "
                   "(crown); the free edge is at 40 degrees")
    if total is not None:
        m.notes.append("nodal load: each shell's area x 90 lbf/ft^2 split in four; total "
                       "%.6g lbf (the exact quarter surface is %.6g ft^2)" % (
                           total, 0.5 * L * R * phi))
    m.parameters = dict(S, n=n, load=load, rho=rho, g=G_FT, elform=elform, nip=nip)
    return m


# --------------------------------------------------------------------------------------
# pinched hemisphere
# --------------------------------------------------------------------------------------

HEMI = {"radius": 10.0, "thickness": 0.04, "E": 6.825e7, "nu": 0.3, "hole_deg": 18.0,
        "force": 2.0, "rho": 7.3e-4}
HEMI_ANSWER = 0.094


def hemisphere(n, force=2.0, elform=2, nip=5, ramp_periods=3, hold_periods=2):
    H = HEMI
    if n < 2:
        raise DeckError("-n must be at least 2")
    R, t = H["radius"], H["thickness"]
    c0 = math.radians(H["hole_deg"])
    m = ShellModel("hemisphere", "Pinched hemisphere with 18 deg hole, quarter, %dx%d "
                   "(MacNeal-Harder units)" % (n, n), MH_UNITS)

    def pos(i, j):
        # i along the colatitude (hole edge to equator), j along the azimuth (0 to 90 deg)
        c = c0 + (0.5 * math.pi - c0) * i / n
        a = 0.5 * math.pi * j / n
        return (R * math.sin(c) * math.cos(a), R * math.sin(c) * math.sin(a), R * math.cos(c))

    m.expected_normals = lambda c: c
    add_elastic(m, 1, H["rho"], H["E"], H["nu"])
    add_shell_part(m, 1, "hemisphere", 1, elform, nip, t)
    ids = m.grid(n, n, pos, 1)
    a_edge = [ids[i][0] for i in range(n + 1)]     # azimuth 0: plane y = 0
    b_edge = [ids[i][n] for i in range(n + 1)]     # azimuth 90: plane x = 0
    m.spc("symmetry y = 0: uy = 0, rotations about x and z = 0", a_edge, (0, 1, 0, 1, 0, 1))
    m.spc("symmetry x = 0: ux = 0, rotations about y and z = 0", b_edge, (1, 0, 0, 0, 1, 1))
    if n % 2 == 0:
        mid = ids[n][n // 2]
        m.spc("equator at 45 deg: uz = 0 (zero there by the load's antisymmetry)", [mid],
              (0, 0, 1, 0, 0, 0))
    else:
        m.notes.append("odd N: no node at the 45 degree equator point, rigid z motion is "
                       "left free (the loads have no z resultant)")
    pa, pb = ids[n][0], ids[n][n]
    half = 0.5 * force
    m.add_load(pa, 1, half)       # outward at (R, 0, 0)
    m.add_load(pb, 2, -half)      # inward at (0, R, 0)
    # period: static stiffness (F/2) / 0.094 with half the quarter's mass (Rayleigh-type,
    # on the long side, so that the ramp is slow enough)
    mass = H["rho"] * t * 0.5 * math.pi * R * R * math.cos(c0)
    k = 1.0 / HEMI_ANSWER
    period = 2.0 * math.pi * math.sqrt(0.5 * mass / k)
    m.static_ramp(period, ramp_periods, hold_periods)
    m.history = [pa, pb]
    scale = force / 2.0
    for comp, sign, nid, text in (("x", 1.0, pa, "at (R, 0, 0), load outwards"),
                                  ("y", -1.0, pb, "at (0, R, 0), load inwards")):
        m.references.append(reference(
            comp + "-displacement", sign * HEMI_ANSWER * scale, "node %d %s" % (nid, text),
            MH + ": pinched hemisphere, radial displacement at the load points 0.094 for "
            "loads of 2 (full hemisphere); a quarter model carries half of each load",
            "MacNeal-Harder 1985", {"node": nid, "component": comp + "-displacement",
                                    "statistic": "mean over the hold window",
                                    "window": m.window()}, linear=True))
    m.notes.append("loads: F = %g per point on the full hemisphere (two outwards, two inwards, "
                   "alternating); the quarter model applies F/2 = %g at (R,0,0) (+x) and at "
                   "(0,R,0) (-y)" % (force, half))
    m.parameters = dict(H, n=n, force=force, elform=elform, nip=nip)
    return m


# --------------------------------------------------------------------------------------
# simply supported plate
# --------------------------------------------------------------------------------------

def navier_coefficient(terms=199):
    """alpha of w_max = alpha q a^4 / D for a uniformly loaded simply supported square
    plate (Navier double series, m, n odd)."""
    s = 0.0
    for mm in range(1, terms + 1, 2):
        for nn in range(1, terms + 1, 2):
            sign = (-1) ** ((mm + nn) // 2 - 1)
            s += sign / (mm * nn * (mm * mm + nn * nn) ** 2)
    return 16.0 / math.pi ** 6 * s


def plate(a, t, e, nu, rho, n, pressure=None, amplitude=None, elform=2, nip=5,
          ramp_periods=3, hold_periods=2, periods=5, kink=0.0, clamped=False):
    if n < 2 or n % 2:
        raise DeckError("-n must be even (the centre must be a node)")
    if clamped and pressure is None:
        raise DeckError("--clamped needs --pressure (the frequency reference is the simply supported plate's)")
    D = e * t ** 3 / (12.0 * (1.0 - nu * nu))
    omega = 2.0 * math.pi ** 2 / a ** 2 * math.sqrt(D / (rho * t))
    period = 2.0 * math.pi / omega
    mode = "pressure" if pressure is not None else "frequency"
    m = ShellModel("plate", "%s square plate a=%g t=%g, %dx%d, %s (SI)" % (
        "Clamped" if clamped else "Simply supported", a, t, n, n, mode), "SI (m, kg, s, N, Pa)")

    def pos(i, j):
        return (a * i / n, a * j / n, (kink if i % 2 else -kink) if kink else 0.0)

    m.expected_normals = lambda c: (0.0, 0.0, 1.0)
    add_elastic(m, 1, rho, e, nu)
    add_shell_part(m, 1, "plate", 1, elform, nip, t)
    if kink:
        m.notes.append("--kink %g: nodes offset by +-%g along z on alternate grid lines x = const "
                       "(flat elements tilted by +-%.3g rad, kinks between them); for a kink much "
                       "smaller than the thickness the plate answer is unchanged" % (
                           kink, kink, math.atan(2.0 * kink * n / a)))
    ids = m.grid(n, n, pos, 1)
    x_edges = [ids[0][j] for j in range(n + 1)] + [ids[n][j] for j in range(n + 1)]
    y_edges = [ids[i][0] for i in range(n + 1)] + [ids[i][n] for i in range(n + 1)]
    # hard simple support: w = 0 and no rotation about the edge normal (the slope along
    # the edge is zero when w is); corners get both
    corners = [ids[0][0], ids[n][0], ids[n][n], ids[0][n]]
    if clamped:
        m.spc("edges: clamped", sorted(set(x_edges + y_edges)), (1, 1, 1, 1, 1, 1))
    else:
        m.spc("edges x = 0, a: uz = 0, rotation about x = 0", x_edges, (0, 0, 1, 1, 0, 0))
        m.spc("edges y = 0, a: uz = 0, rotation about y = 0", y_edges, (0, 0, 1, 0, 1, 0))
        m.spc("corners: no in-plane motion", corners, (1, 1, 0, 0, 0, 0))
    centre = ids[n // 2][n // 2]
    m.history = [centre]
    alpha = navier_coefficient()
    m.parameters = {"a": a, "thickness": t, "E": e, "nu": nu, "rho": rho, "n": n, "D": D,
                    "elform": elform, "nip": nip, "kink": kink, "clamped": clamped}
    if pressure is None:
        w0 = amplitude if amplitude is not None else t / 100.0
        v0 = w0 * omega
        for i in range(n + 1):
            for j in range(n + 1):
                x, y = a * i / n, a * j / n
                sx, sy = math.sin(math.pi * x / a), math.sin(math.pi * y / a)
                cx, cy = math.cos(math.pi * x / a), math.cos(math.pi * y / a)
                vz = v0 * sx * sy
                # Kirchhoff rotation rates: about x = d(vz)/dy, about y = -d(vz)/dx
                wx = v0 * math.pi / a * sx * cy
                wy = -v0 * math.pi / a * cx * sy
                if abs(vz) < 1e-14 * v0 and abs(wx) < 1e-14 * v0 and abs(wy) < 1e-14 * v0:
                    continue
                m.init_vel.append((ids[i][j], (0.0, 0.0, vz, wx, wy, 0.0)))
        m.end_time = r6(periods * period)
        m.out_dt = r6(period / 100.0)
        m.period_estimate = period
        m.references.append(reference(
            "first natural frequency", omega / (2.0 * math.pi), "centre node %d" % centre,
            TIMOSHENKO + ": simply supported rectangular plate, omega_mn = pi^2 (m^2/a^2 + "
            "n^2/b^2) sqrt(D / (rho t)); mode (1,1) of a square plate: omega = 2 pi^2 / a^2 "
            "sqrt(D / (rho t))", "Kirchhoff plate theory",
            {"node": centre, "component": "z-displacement", "statistic": "frequency (Hz) of "
             "the oscillation: mean spacing of zero crossings or the spectral peak over the "
             "whole run"}, omega=omega, period=period, initial_amplitude=w0))
        m.notes.append("initial velocity in the (1,1) mode shape: vz = %.6g sin(pi x/a) "
                       "sin(pi y/a), with the matching rotation rates; amplitude %.4g m "
                       "(%.3g t)" % (v0, w0, w0 / t))
        m.parameters.update(mode="frequency", amplitude=w0)
    else:
        if clamped:
            alpha = 0.00126532  # clamped square plate (Timoshenko's table: 0.00126)
        q = pressure if pressure > 0 else 0.01 * t * D / (alpha * a ** 4)
        for _, _, ns in m.shells:
            m.segment_loads.append((m.load_curve, r6(q), ns))
        m.static_ramp(period, ramp_periods, hold_periods)
        w_max = alpha * q * a ** 4 / D
        if clamped:
            m.references.append(reference(
                "z-displacement", -w_max, "centre node %d" % centre,
                TIMOSHENKO + ": uniformly loaded square plate with clamped edges, w_max = 0.00126 "
                "q a^4 / D; to more digits 0.00126532 (Taylor, R.L. and Govindjee, S. (2004), "
                "Solution of clamped rectangular plate problems, Commun. Numer. Meth. Engng 20)",
                "plate theory (clamped edges)",
                {"node": centre, "component": "z-displacement", "statistic": "mean over the hold window",
                 "window": m.window()}, alpha=alpha, linear=True))
        else:
            m.references.append(reference(
                "z-displacement", -w_max, "centre node %d" % centre,
                TIMOSHENKO + ": uniformly loaded simply supported square plate, w_max = 0.00406 "
                "q a^4 / D (Navier series, computed here to alpha = %.6g)" % alpha,
                "Navier solution", {"node": centre, "component": "z-displacement",
                                    "statistic": "mean over the hold window",
                                    "window": m.window()}, alpha=alpha, linear=True))
        m.notes.append("pressure %.6g Pa on every shell (*LOAD_SEGMENT, pushing towards -z); "
                       "small deflection: w_max = %.3g t" % (q, w_max / t))
        m.parameters.update(mode="pressure", q=q)
    m.parameters["omega_11"] = omega
    return m


# --------------------------------------------------------------------------------------
# square aluminium tube crush
# --------------------------------------------------------------------------------------

AL_TUBE = {"E": 70.0e9, "nu": 0.3, "rho": 2700.0, "sigma0": 80.0e6, "Q": 100.0e6, "C": 10.0}
AL_NOTE = ("illustrative AA6060-T4-like curve: Voce law sigma = sigma0 + Q (1 - exp(-C "
           "eps_p)) with sigma0 = 80 MPa, Q = 100 MPa, C = 10 (saturation 180 MPa); values "
           "of the order reported for AA6060-T4, not a fit from a specific paper: give the "
           "measured curve with --sigma0/--voce for validation work")


def voce(sig0, q, c, eps):
    return sig0 + q * (1.0 - math.exp(-c * eps))


def voce_uts(sig0, q, c):
    """Engineering ultimate stress of the Voce curve (Considere: d sigma / d eps = sigma)."""
    eps = 0.0
    for _ in range(200):
        f = q * c * math.exp(-c * eps) - voce(sig0, q, c, eps)
        df = -q * c * c * math.exp(-c * eps) - q * c * math.exp(-c * eps)
        eps -= f / df
    return voce(sig0, q, c, eps) * math.exp(-eps), eps


def contact_support():
    """support attribute of *CONTACT_AUTOMATIC_SINGLE_SURFACE in keywords/, or None."""
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "..", "..", "keywords", "contact",
                        "contact_automatic_single_surface.xml")
    try:
        import xml.etree.ElementTree as ET
        return ET.parse(path).getroot().get("support")
    except (OSError, ValueError):
        return None
    except Exception:  # noqa: BLE001 (a parse error means: unknown)
        return None


def tube(width, thickness, length, velocity, crush, ns, nz, sigma0, voce_q, voce_c,
         elform=2, nip=5):
    if ns < 2 or nz < 2:
        raise DeckError("--ns and --nz must be at least 2")
    if not 0.0 < crush < length:
        raise DeckError("--crush must be between 0 and the length")
    A = AL_TUBE
    m = ShellModel("tube", "Square Al tube crush %gx%g mm, L=%g mm, %g m/s (SI)" % (
        width * 1e3, thickness * 1e3, length * 1e3, velocity), "SI (m, kg, s, N, Pa)")
    per_side = ns
    nper = 4 * per_side
    h = width / per_side
    corners = [(0.5 * width, -0.5 * width), (0.5 * width, 0.5 * width),
               (-0.5 * width, 0.5 * width), (-0.5 * width, -0.5 * width)]

    def perim(i):
        side, k = divmod(i % nper, per_side)
        p0, p1 = corners[side], corners[(side + 1) % 4]
        f = k / per_side
        return (p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1]))

    ring = [[None] * (nz + 1) for _ in range(nper + 1)]
    for i in range(nper):
        for j in range(nz + 1):
            x, y = perim(i)
            ring[i][j] = m.node((x, y, length * j / nz))
    for j in range(nz + 1):
        ring[nper][j] = ring[0][j]
    add_shell_part(m, 1, "tube", 1, elform, nip, thickness)
    for i in range(nper):
        for j in range(nz):
            m.shell(1, [ring[i][j], ring[i + 1][j], ring[i + 1][j + 1], ring[i][j + 1]])

    m.expected_normals = lambda c: ((1.0 if c[0] > 0 else -1.0, 0.0, 0.0)
                                    if abs(c[0]) > abs(c[1])
                                    else (0.0, 1.0 if c[1] > 0 else -1.0, 0.0))
    # rigid plate above the top end
    plate_n = 4
    half = 0.75 * width
    z_plate = length + thickness
    add_shell_part(m, 2, "rigid plate", 2, 2, 2, thickness)
    m.grid(plate_n, plate_n, lambda i, j: (-half + 2 * half * i / plate_n,
                                           -half + 2 * half * j / plate_n, z_plate), 2)
    # the plate faces down (towards the tube): flip its node order
    for k, (eid, pid, ns_) in enumerate(m.shells):
        if pid == 2:
            m.shells[k] = (eid, pid, [ns_[0], ns_[3], ns_[2], ns_[1]])
    base = m.expected_normals
    m.expected_normals = lambda c: (0.0, 0.0, -1.0) if c[2] > length + 0.5 * thickness \
        else base(c)
    pts = [0.0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 2.0]
    curve = [(e_, r6(voce(sigma0, voce_q, voce_c, e_))) for e_ in pts]
    m.curves.append((2, "effective stress - plastic strain (Voce)", curve))
    m.materials.append(("MAT_PIECEWISE_LINEAR_PLASTICITY", [
        (["MID", "RO", "E", "PR", "SIGY", "ETAN", "FAIL", "TDEL"],
         [1, A["rho"], A["E"], A["nu"], r6(sigma0), 0.0, 1.0e21, 0.0]),
        (["C", "P", "LCSS", "LCSR", "VP"], [0.0, 0.0, 2, 0, 0.0])], "aluminium (Voce curve)"))
    m.materials.append(("MAT_RIGID", [
        (["MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"], [2, 7850.0, 2.1e11, 0.3]),
        (["CMO", "CON1", "CON2"], [1.0, 4.0, 7.0]),
        (["LCO", "A2", "A3", "V1", "V2", "V3"], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0])],
        "rigid plate"))
    bottom = [ring[i][0] for i in range(nper)]
    m.spc("tube bottom z = 0: clamped", bottom, (1, 1, 1, 1, 1, 1))
    # nodout: the centre line of the side x = +width/2 (its lobes give the fold length)
    m.history = [ring[per_side // 2][j] for j in range(nz + 1)] if per_side % 2 == 0 else []
    t_end = r6(crush / velocity + thickness / velocity)
    m.end_time = t_end
    m.out_dt = r6(t_end / 200.0)
    m.curves.append((3, "constant plate velocity", [(0.0, 1.0), (10.0 * t_end, 1.0)]))
    m.rigid_motion.append((2, 3, 0, 3, -velocity))
    m.contacts.append(("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", [1, 1, 2, 3, 3, 0, 0, 0, 0],
                       "tube on the rigid plate"))
    m.contacts.append(("CONTACT_AUTOMATIC_SINGLE_SURFACE", [2, 1, 0, 3, 0, 0, 0, 0, 0],
                       "tube self contact (folds)"))
    m.extra_db = ["RCFORC", "RBDOUT"]
    support = contact_support()
    if support == "simulated":
        m.notes.append("self contact: *CONTACT_AUTOMATIC_SINGLE_SURFACE is simulated")
    else:
        m.notes.append("self contact: *CONTACT_AUTOMATIC_SINGLE_SURFACE is %s by Pontoon "
                       "(keywords/contact); without it the folds pass through each other and "
                       "the crush force is low" % ("read but not simulated" if support ==
                                                  "parsed" else "not known"))
    uts, eps_u = voce_uts(sigma0, voce_q, voce_c)
    flow = 0.5 * (sigma0 + uts)
    m0 = flow * thickness ** 2 / 4.0
    pm = 52.22 * m0 * (width / thickness) ** (1.0 / 3.0)
    pm_wa = 38.12 * m0 * (width / thickness) ** (1.0 / 3.0)
    m.references.append(reference(
        "mean crush force", pm, "rigid plate (rcforc of contact 1, or the rbdout force of "
        "part 2)", "Abramowicz, W. and Jones, N. (1984), Dynamic axial crushing of square "
        "tubes, Int. J. Impact Engng 2(2), 179-208: symmetric mode with the effective "
        "crushing distance, P_m / M_0 = 52.22 (C/t)^(1/3), M_0 = sigma_0 t^2 / 4, sigma_0 = "
        "(sigma_0.2 + sigma_u) / 2; static, no strain rate (the deck's material has none)",
        "Abramowicz-Jones 1984", {"quantity": "force on the plate", "statistic": "mean over "
                                 "the plate travel after contact (energy / crush distance)",
                                 "window": [r6(thickness / velocity), t_end]},
        approximate="theory for progressive folding, +-20 % against tests; "
        "the coefficient is the commonly quoted form, check it against the paper before a "
        "pass/fail use", wierzbicki_abramowicz_1983=pm_wa, flow_stress=flow,
        sigma_u=uts, eps_uniform=eps_u))
    m.notes.append(AL_NOTE)
    m.notes.append("no trigger: the first fold forms where the mesh and the end conditions "
                   "put it")
    m.parameters = {"width": width, "thickness": thickness, "length": length,
                    "velocity": velocity, "crush": crush, "ns": ns, "nz": nz,
                    "sigma0": sigma0, "voce_Q": voce_q, "voce_C": voce_c, "elform": elform,
                    "nip": nip, "self_contact_support": support}
    return m


# --------------------------------------------------------------------------------------
# elastic-plastic strip in pure bending
# --------------------------------------------------------------------------------------

def plastic_moment_factor(nip):
    """Sum w_i |z_i| of the NIP-point Gauss rule on [-1, 1] (exact integral: 1): the share of
    the fully plastic moment that the through-thickness rule can carry."""
    pts, wts = gauss_legendre(nip)
    return sum(w * abs(z) for z, w in zip(pts, wts))


def strip_bending(length, width, thickness, e, nu, rho, sigy, nx, ny, drive, fraction=0.95,
                  curvature_ratio=5.0, elform=2, nip=5, periods=8):
    if nx < 2 or ny < 1:
        raise DeckError("--nx must be at least 2 and --ny at least 1")
    mp = sigy * width * thickness ** 2 / 4.0
    my = sigy * width * thickness ** 2 / 6.0
    mp_nip = mp * plastic_moment_factor(nip)
    ei = e * width * thickness ** 3 / 12.0
    kappa_y = 2.0 * sigy / (e * thickness)
    m = ShellModel("strip-bending", "Elastic-plastic strip in pure bending, %s drive (SI)"
                   % drive, "SI (m, kg, s, N, Pa)")
    h = length / nx
    m.expected_normals = lambda c: (0.0, 0.0, 1.0)
    m.materials.append(("MAT_PIECEWISE_LINEAR_PLASTICITY", [
        (["MID", "RO", "E", "PR", "SIGY", "ETAN", "FAIL", "TDEL"],
         [1, rho, e, nu, sigy, 0.0, 1.0e21, 0.0])], "elastic-perfectly plastic"))
    add_shell_part(m, 1, "strip", 1, elform, nip, thickness)
    ids = m.grid(nx, ny, lambda i, j: (h * i, width * j / ny, 0.0), 1)
    root = [ids[0][j] for j in range(ny + 1)]
    tip = [ids[nx][j] for j in range(ny + 1)]
    m.spc("clamped end x = 0", root, (1, 1, 1, 1, 1, 1))
    area = width * thickness
    period = cantilever_period(e, width * thickness ** 3 / 12.0, rho, area, length)
    m.period_estimate = period
    t_end = r6(periods * period)
    m.end_time = t_end
    m.out_dt = r6(t_end / 400.0)
    m.history = tip
    m.parameters = {"length": length, "width": width, "thickness": thickness, "E": e,
                    "nu": nu, "rho": rho, "sigma_y": sigy, "nx": nx, "ny": ny,
                    "drive": drive, "elform": elform, "nip": nip, "M_p": mp, "M_y": my,
                    "kappa_y": kappa_y}
    if drive == "rotation":
        # a rigid last column of shells rotated about y; its translations are free, so the
        # strip carries no shear or axial force: pure bending
        add_shell_part(m, 2, "rigid end", 2, 2, 2, thickness)
        m.materials.append(("MAT_RIGID", [
            (["MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"], [2, rho, e, nu])],
            "rigid end"))
        ext = m.grid(1, ny, lambda i, j: (length + h * i, width * j / ny, 0.0), 2,
                     nid_grid=[[ids[nx][j] for j in range(ny + 1)], [None] * (ny + 1)])
        theta = curvature_ratio * kappa_y * length
        # rotation ramped smoothly to theta: the angular velocity (VAD 0) is the rate of
        # (1 - cos(pi t / T)) / 2, theta pi / (2 T) sin(pi t / T), then zero; M_y < 0 lifts
        # the tip
        t_ramp = r6(0.8 * t_end)
        k = 24
        rate = [(r6(t_ramp * i / k), r6(math.sin(math.pi * i / k))) for i in range(k + 1)]
        rate[-1] = (t_ramp, 0.0)
        rate.append((r6(10.0 * t_end), 0.0))
        m.curves.append((m.load_curve, "end rotation rate (sine pulse, then zero)", rate))
        m.ramp = (t_ramp, t_end)
        m.rigid_motion.append((2, 6, 0, m.load_curve, r6(-theta * math.pi / (2.0 * t_ramp))))
        m.extra_db = ["SPCFORC", "RBDOUT"]
        ratio = curvature_ratio
        m_final = mp * (1.0 - 1.0 / (3.0 * ratio * ratio))
        m.history = tip + [ext[1][0]]
        m.references.append(reference(
            "reaction moment about y at the clamped end", mp, "clamped nodes %d-%d (sum of "
            "the SPC moments about y, magnitude)" % (root[0], root[-1]),
            "fully plastic moment of a rectangular section, M_p = sigma_y b t^2 / 4; "
            "elastic-perfectly plastic moment-curvature M = M_p (1 - (kappa_y/kappa)^2 / 3) "
            "for kappa >= kappa_y = 2 sigma_y / (E t) (e.g. Lubliner, Plasticity Theory, "
            "beam bending)", "M_p = sigma_y b t^2 / 4",
            {"nodes": root, "component": "y-moment (spcforc)", "statistic": "value at the "
             "end, kappa = %g kappa_y" % ratio}, at_final_curvature=m_final,
            with_nip_gauss=mp_nip, nip_note="a %d-point Gauss rule through the thickness "
            "integrates the fully plastic stress block to %.4f M_p" % (
                nip, plastic_moment_factor(nip)), M_y=my, end_rotation=theta))
        m.notes.append("end rotation %.4g rad about y (curvature %g x kappa_y) by the rigid "
                       "end part 2, *BOUNDARY_PRESCRIBED_MOTION_RIGID DOF 6" % (theta, ratio))
    elif drive == "moment":
        if not 0.0 < fraction < 1.0:
            raise DeckError("--fraction must be between 0 and 1")
        moment = fraction * mp
        w = split_edge(tip, m.coords)
        for nid, wk in zip(tip, w):
            m.add_load(nid, 6, -moment * wk)
        t_ramp = r6(0.75 * t_end)
        m.curves.append((m.load_curve, "end moment", smooth_ramp(t_ramp, t_end)))
        m.ramp = (t_ramp, t_end)
        if moment <= my:
            kappa = moment / ei
        else:
            kappa = kappa_y / math.sqrt(3.0 * (1.0 - fraction))
        m.references.append(reference(
            "tip rotation about y", -kappa * length, "tip nodes x = %g (mean)" % length,
            "elastic-perfectly plastic moment-curvature of a rectangular section: kappa = "
            "kappa_y / sqrt(3 (1 - M/M_p)) for M_y <= M < M_p, kappa = M / EI below M_y; "
            "rotation = kappa L", "M-kappa, M_p = sigma_y b t^2 / 4",
            {"nodes": tip, "component": "y-rotation", "statistic": "mean over the nodes and "
             "the hold window", "window": m.window()}, moment=moment, M_p=mp,
            M_p_with_nip_gauss=mp_nip, note="with NIP Gauss points the section saturates at "
            "%.4f M_p: keep M below that" % plastic_moment_factor(nip)))
        m.notes.append("end moment %.6g N m (%.3g M_p) as *LOAD_NODE_POINT DOF 6 on the tip "
                       "nodes" % (moment, fraction))
    else:
        raise DeckError("unknown drive %r" % drive)
    searle = width ** 2 * curvature_ratio * kappa_y / thickness
    m.notes.append("beam (uniaxial stress) answer; Searle parameter b^2 kappa / t = %.3g at "
                   "the final curvature (well below 1: beam; well above: plate strip, M_p "
                   "larger by 2/sqrt(3))" % searle)
    m.parameters["searle"] = searle
    return m


# --------------------------------------------------------------------------------------
# laminate strip
# --------------------------------------------------------------------------------------

T300_5208 = {"EA": 181.0e9, "EB": 10.3e9, "GAB": 7.17e9, "PRBA": r6(0.28 * 10.3 / 181.0),
             "RO": 1600.0, "source": "T300/5208 carbon/epoxy: E1 = 181 GPa, E2 = 10.3 GPa, "
             "G12 = 7.17 GPa, nu12 = 0.28 (Tsai and Hahn, Introduction to Composite "
             "Materials, 1980); PRBA = nu21 = nu12 E2 / E1"}


def parse_layup(text):
    """'0/45/-45/90' -> [0, 45, -45, 90]; a trailing 's' mirrors it (symmetric layup)."""
    raw = text.strip().strip("[]")
    sym = raw.lower().endswith("s")
    if sym:
        raw = raw[:-1].rstrip("]").rstrip()
    try:
        angles = [float(a) for a in raw.split("/") if a.strip() != ""]
    except ValueError:
        raise DeckError("layup %r: expected angles in degrees separated by '/'" % text)
    if not angles:
        raise DeckError("layup %r has no plies" % text)
    if sym:
        angles = angles + angles[::-1]
    return angles


def read_mat054(path, mid=None):
    """EA, EB, PRBA, GAB, RO of a *MAT_054 / *MAT_ENHANCED_COMPOSITE_DAMAGE block of a deck
    (fixed or comma format); the first one, or the one with MID `mid`."""
    blocks, cur = [], None
    with open(path, errors="replace") as fh:
        for line in fh:
            line = line.rstrip("\r\n")
            if line.startswith("$"):
                continue
            if line.startswith("*"):
                kw = line[1:].strip().upper()
                cur = None
                if kw.startswith("MAT_054") or kw.startswith("MAT_ENHANCED_COMPOSITE_DAMAGE"):
                    cur = {"title": kw.endswith("_TITLE"), "lines": []}
                    blocks.append(cur)
            elif cur is not None:
                cur["lines"].append(line)

    def split(line):
        if "," in line:
            return [f.strip() for f in line.split(",")]
        return [line[i:i + 10].strip() for i in range(0, 80, 10)]

    for b in blocks:
        lines = b["lines"][1:] if b["title"] else b["lines"]
        if len(lines) < 2:
            continue
        c1, c2 = split(lines[0]), split(lines[1])
        try:
            this_mid = int(float(c1[0]))
            vals = {"RO": float(c1[1]), "EA": float(c1[2]), "EB": float(c1[3]),
                    "PRBA": float(c1[5]), "GAB": float(c2[0])}
        except (ValueError, IndexError):
            raise DeckError("%s: cannot read the *MAT_054 cards" % path)
        if mid is None or this_mid == mid:
            vals["source"] = "%s, *MAT_054 MID %d" % (os.path.basename(path), this_mid)
            return vals
    raise DeckError("%s: no *MAT_054 block%s" % (path, "" if mid is None else " with MID %d"
                                                 % mid))


def edge_pair(m, plus, minus, dof, value):
    """Equal and opposite edge loads: +value on the nodes of `plus`, -value on those of
    `minus`, each split over its edge by split_edge()."""
    for nids, sign in ((plus, 1.0), (minus, -1.0)):
        for nid, wk in zip(nids, split_edge(nids, m.coords)):
            m.add_load(nid, dof, sign * value * wk)


def hold_three_corners(m, ids, nx, ny):
    """Statically determinate supports of a free x-y panel: corner (0,0) in x, y, z, (L,0) in y,
    z, (0,b) in z; they take rigid motion only."""
    m.spc("corner (0,0): ux = uy = uz = 0", [ids[0][0]], (1, 1, 1, 0, 0, 0))
    m.spc("corner (L,0): uy = uz = 0", [ids[nx][0]], (0, 1, 1, 0, 0, 0))
    m.spc("corner (0,b): uz = 0", [ids[0][ny]], (0, 0, 1, 0, 0, 0))


def laminate_strip(layup, ply_t, ply, drive, length, width, nx, ny, value, elform=2,
                   ramp_periods=4, hold_periods=2):
    angles = parse_layup(layup)
    h = ply_t * len(angles)
    m = ShellModel("laminate-strip", "Laminate strip [%s], %s (SI)" % (
        "/".join("%g" % a for a in angles), drive), "SI (m, kg, s, N, Pa)")
    m.expected_normals = lambda c: (0.0, 0.0, 1.0)
    m.materials.append(("MAT_ENHANCED_COMPOSITE_DAMAGE", [
        (["MID", "RO", "EA", "EB", "EC", "PRBA", "PRCA", "PRCB"],
         [1, ply["RO"], ply["EA"], ply["EB"], ply["EB"], ply["PRBA"], ply["PRBA"],
          ply["PRBA"]]),
        (["GAB", "GBC", "GCA", "KF", "AOPT", "2WAY", "TI"],
         [ply["GAB"], ply["GAB"], ply["GAB"], 0.0, 0.0, 0.0, 0.0]),
        (["XP", "YP", "ZP", "A1", "A2", "A3", "MANGLE"], [0.0] * 7),
        (["V1", "V2", "V3", "D1", "D2", "D3", "DFAILM", "DFAILS"], [0.0] * 8),
        (["TFAIL", "ALPH", "SOFT", "FBRT", "YCFAC", "DFAILT", "DFAILC", "EFS"],
         [0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0, 0.0]),
        (["XC", "XT", "YC", "YT", "SC", "CRIT", "BETA"],
         [1.0e20, 1.0e20, 1.0e20, 1.0e20, 1.0e20, 54.0, 0.0])],
        "ply (AOPT 0: a along N1-N2 = x; strengths 1e20: elastic)"))
    m.composites.append({"pid": 1, "title": "laminate", "elform": elform, "shrf": 0.833333,
                         "plies": [(1, ply_t, a) for a in angles]})
    ids = m.grid(nx, ny, lambda i, j: (length * i / nx, width * j / ny, 0.0), 1)
    left = [ids[0][j] for j in range(ny + 1)]
    right = [ids[nx][j] for j in range(ny + 1)]
    bottom = [ids[i][0] for i in range(nx + 1)]
    top = [ids[i][ny] for i in range(nx + 1)]
    rho_t = ply["RO"] * h
    c_wave = math.sqrt(min(ply["EA"], ply["EB"]) / ply["RO"])
    common = {"layup": angles, "ply_thickness": ply_t, "laminate_thickness": h,
              "length": length, "width": width, "nx": nx, "ny": ny, "drive": drive,
              "value": value, "elform": elform, "ply": {k: ply[k] for k in
                                                        ("EA", "EB", "GAB", "PRBA", "RO")},
              "ply_source": ply.get("source")}
    m.parameters = common
    if drive in ("tension", "tension-free"):
        if drive == "tension":
            m.spc("end x = 0: ux = 0, uz = 0", left, (1, 0, 1, 0, 0, 0))
            m.spc("corner (0,0): uy = 0", [ids[0][0]], (0, 1, 0, 0, 0, 0))
        else:
            # free to bend and curl (an unsymmetric laminate's B couples tension to curvature):
            # x = 0 held along x only, w held at three corners (rigid motion)
            m.spc("end x = 0: ux = 0", left, (1, 0, 0, 0, 0, 0))
            m.spc("corner (0,0): uy = uz = 0", [ids[0][0]], (0, 1, 1, 0, 0, 0))
            m.spc("corners (0,b), (L,0): uz = 0", [ids[0][ny], ids[nx][0]], (0, 0, 1, 0, 0, 0))
        for nid, wk in zip(right, split_edge(right, m.coords)):
            m.add_load(nid, 1, value * wk)
        period = 4.0 * length / c_wave
        if drive == "tension-free":
            # the curl is a bending motion: ramp over the strip's bending period (the clamped-free
            # estimate, the longer one), not the axial one
            ei = min(ply["EA"], ply["EB"]) * width * h ** 3 / 12.0
            period = max(period, cantilever_period(1.0, ei, rho_t / h, width * h, length))
        m.static_ramp(period, ramp_periods, hold_periods)
        m.history = right + [ids[nx // 2][0], ids[nx // 2][ny]]
        m.references.append(reference(
            "Ex", None, "end nodes x = L", "classical laminate theory (tools/clt): the "
            "laminate's effective in-plane modulus Ex = 1 / (h a11)", "CLT",
            {"nodes": right, "component": "x-displacement", "statistic": "mean over the "
             "nodes and the hold window", "window": m.window(),
             "measured": "Ex = (F / (b h)) / (u_x / L)", "F": value, "b": width, "h": h,
             "L": length}, clt_quantity="Ex", secondary={"clt_quantity": "nuxy",
                                                         "measured": "-(v(top) - v(bottom)) "
                                                         "/ b / (u_x / L) at x = L/2"}))
    elif drive == "shear":
        # in-plane shear tractions tau h on all four edges, balanced
        tau_h = value / length
        for nid, wk in zip(top, split_edge(top, m.coords)):
            m.add_load(nid, 1, value * wk)
        for nid, wk in zip(bottom, split_edge(bottom, m.coords)):
            m.add_load(nid, 1, -value * wk)
        side = value * width / length
        edge_pair(m, right, left, 2, side)
        hold_three_corners(m, ids, nx, ny)
        period = 4.0 * max(length, width) / c_wave
        m.static_ramp(period, ramp_periods, hold_periods)
        corners = [ids[0][0], ids[nx][0], ids[nx][ny], ids[0][ny]]
        m.history = corners
        m.references.append(reference(
            "Gxy", None, "panel corners", "classical laminate theory (tools/clt): the "
            "laminate's effective shear modulus Gxy = 1 / (h a66)", "CLT",
            {"nodes": corners, "component": "x- and y-displacement", "statistic": "hold-window "
             "mean", "window": m.window(), "measured": "Gxy = tau / gamma, tau = F / (L h), "
             "gamma = (u_x(0,b) - u_x(0,0)) / b + (u_y(L,0) - u_y(0,0)) / L",
             "F": value, "L": length, "h": h}, clt_quantity="Gxy", shear_flow=tau_h))
        m.notes.append("pure shear: force F = %g along each of the edges y = 0, b (x-direction) "
                       "and F b / L along x = 0, L (y-direction), balanced; three corner "
                       "constraints remove the rigid motion" % value)
    elif drive == "cantilever":
        m.spc("clamped end x = 0", left, (1, 1, 1, 1, 1, 1))
        for nid, wk in zip(right, split_edge(right, m.coords)):
            m.add_load(nid, 3, value * wk)
        # period from the 0-degree-ply-free estimate D11 ~ EB h^3 / 12 (slowest case)
        ei = min(ply["EA"], ply["EB"]) * width * h ** 3 / 12.0
        period = cantilever_period(1.0, ei, rho_t / h, width * h, length)
        m.static_ramp(period, ramp_periods, hold_periods)
        m.history = right
        m.references.append(reference(
            "d11", None, "tip nodes x = L", "classical laminate theory (tools/clt): bending "
            "compliance d11 = (D^-1)_11 of a free-edge strip; w_tip = P L^3 d11 / (3 b)",
            "CLT", {"nodes": right, "component": "z-displacement", "statistic": "mean over "
                    "the nodes and the hold window", "window": m.window(),
                    "measured": "d11 = 3 b w_tip / (P L^3)", "P": value, "b": width,
                    "L": length}, clt_quantity="d11",
            note="D11 applies instead when the transverse curvature is restrained (wide "
            "plate): w_tip = P L^3 / (3 b D11)"))
    elif drive == "moment":
        # pure bending of a free strip: equal and opposite end moments about y, three point
        # supports against rigid motion only (statically determinate): Mx = M / b uniform,
        # My = Mxy = 0, the state CLT's compliances d11, d12, d16 describe
        # +M about y at x = L turns the end so that w_x = -theta_y falls: kx = -w_xx > 0
        edge_pair(m, right, left, 6, value)
        hold_three_corners(m, ids, nx, ny)
        ei = min(ply["EA"], ply["EB"]) * width * h ** 3 / 12.0
        period = cantilever_period(1.0, ei, rho_t / h, width * h, length)
        m.static_ramp(period, ramp_periods, hold_periods)
        every = [ids[i][j] for i in range(nx + 1) for j in range(ny + 1)]
        m.history = every
        m.references.append(reference(
            "d11", None, "every node", "classical laminate theory (tools/clt): bending "
            "compliance d11 = (D^-1)_11 of a free strip under a uniform moment Mx = M / b "
            "(My = Mxy = 0); the curvatures kx = d11 Mx, ky = d12 Mx, kxy = d16 Mx",
            "CLT", {"nodes": every, "component": "z-displacement", "statistic": "hold-window "
                    "means; w(x, y) fitted by c0 + c1 x + c2 y + c3 x^2 + c4 y^2 + c5 x y",
                    "window": m.window(), "measured": "d11 = -2 c3 b / M, d12 = -2 c4 b / M, "
                    "d16 = -2 c5 b / M (kxy = -2 w_xy, engineering twist)", "M": value,
                    "b": width, "L": length}, clt_quantity="d11"))
        m.notes.append("pure moment: M = %g N m about +y at x = L (and -M at x = 0), split over "
                       "the edge nodes as *LOAD_NODE_POINT DOF 6; corners (0,0), (L,0), (0,b) "
                       "held against rigid motion" % value)
    else:
        raise DeckError("unknown drive %r" % drive)
    m.notes.append("one integration point per ply (*PART_COMPOSITE); ply angles B from the "
                   "element's N1-N2 direction = x (AOPT 0)")
    return m


# --------------------------------------------------------------------------------------
# writing
# --------------------------------------------------------------------------------------

def write(model, path, command=""):
    """Write the deck and its sidecar `path`.json atomically; returns the sidecar dict."""
    text = model.deck_text(command)
    side = model.sidecar(os.path.basename(path), command)
    for target, data in ((path, text), (path + ".json",
                                        json.dumps(side, indent=1, sort_keys=True) + "\n")):
        tmp = target + ".tmp"
        try:
            with open(tmp, "w", newline="\n") as fh:
                fh.write(data)
            os.replace(tmp, target)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise
    return side
