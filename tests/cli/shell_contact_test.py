#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Shell-to-shell contact (*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE, *CONTACT_AUTOMATIC_SINGLE_SURFACE)
run end to end through `pontoon run` (docs/contact.md, "Structural contact").

usage: shell_contact_test.py PONTOON CASE

  plates    two free elastic plates meet at 10 m/s: total momentum kept, the struck plate takes
            the momentum, no node nearer the other plate than 90 % of the contact thickness,
            energy ratio within 2 % after the impact (1 % throughout at TSSFAC 0.3), rcforc slave force = -master force; 1 and 2 threads give the
            same binout bytes for the histories
  friction  a plate pressed by a body load slides on a held plate: deceleration mu a and
            stopping distance v^2 / (2 mu a) within 5 %, friction work in the sliding energy
  fold      a hairpin strip whose legs are thrown at each other: with the single-surface contact
            no leg node crosses the other leg (gap >= 90 % of the thickness), without it they
            pass through; 1 and 2 threads identical
  tube_threads  a 50 x 1.5 mm tube of 10 x 40 shells crushed 25 mm: 1 and 2 threads identical
  tube      decks/shells/tube_al_50x1.5.k (slow, minutes): mean crush force against
            Wierzbicki-Abramowicz / Abramowicz-Jones, progressive folds, energy ratio
"""
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

EXE = None


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def expect(cond, msg):
    if not cond:
        fail(msg)
    print("ok:", msg)


class Deck:
    def __init__(self, title, t_end, dt_out):
        self.lines = ["*KEYWORD", "*TITLE", title, "*CONTROL_TERMINATION", f"{t_end:10.4e}"]
        self.nodes = []
        self.shells = []
        self.dt_out = dt_out
        self.extra = []

    def node(self, x, y, z):
        self.nodes.append((x, y, z))
        return len(self.nodes)

    def grid(self, pid, nx, ny, pos):
        ids = [[self.node(*pos(i, j)) for j in range(ny + 1)] for i in range(nx + 1)]
        for i in range(nx):
            for j in range(ny):
                self.shells.append((pid, [ids[i][j], ids[i + 1][j], ids[i + 1][j + 1], ids[i][j + 1]]))
        return [n for row in ids for n in row]

    def node_set(self, sid, nids):
        out = ["*SET_NODE_LIST", f"{sid:10d}"]
        for k in range(0, len(nids), 8):
            out.append("".join(f"{n:10d}" for n in nids[k:k + 8]))
        self.extra += out

    def text(self):
        out = list(self.lines)
        out.append("*NODE")
        for k, (x, y, z) in enumerate(self.nodes, 1):
            out.append(f"{k:8d}{x:16.8e}{y:16.8e}{z:16.8e}")
        out.append("*ELEMENT_SHELL")
        for k, (pid, n) in enumerate(self.shells, 1):
            out.append(f"{k:8d}{pid:8d}" + "".join(f"{v:8d}" for v in n))
        out += self.extra
        d = self.dt_out
        out += ["*DATABASE_GLSTAT", f"{d:10.4e}", "*DATABASE_MATSUM", f"{d:10.4e}",
                "*DATABASE_RCFORC", f"{d:10.4e}", "*DATABASE_NODOUT", f"{d:10.4e}",
                "*DATABASE_HISTORY_NODE_SET", f"{999:10d}"]
        self.node_set_all()
        out += self.all_set
        out.append("*END")
        return "\n".join(out) + "\n"

    def node_set_all(self):
        ids = list(range(1, len(self.nodes) + 1))
        out = ["*SET_NODE_LIST", f"{999:10d}"]
        for k in range(0, len(ids), 8):
            out.append("".join(f"{n:10d}" for n in ids[k:k + 8]))
        self.all_set = out


def section(sid, t, elform=2, nip=2):
    return ["*SECTION_SHELL", f"{sid:10d}{elform:10d}{0.8333:10.4f}{nip:10d}",
            f"{t:10.4e}{t:10.4e}{t:10.4e}{t:10.4e}"]


def part(pid, sid, mid, title):
    return ["*PART", title, f"{pid:10d}{sid:10d}{mid:10d}"]


def elastic(mid, rho, e, nu):
    return ["*MAT_ELASTIC", f"{mid:10d}{rho:10.4e}{e:10.4e}{nu:10.4f}"]


def contact(kind, cid, sa, sb, sat, sbt, fs=0.0, fd=0.0, vdc=0.0, title="contact"):
    return [f"*CONTACT_{kind}_ID", f"{cid:10d}{title}",
            f"{sa:10d}{sb:10d}{sat:10d}{sbt:10d}" + f"{0:10d}" * 4,
            f"{fs:10.4f}{fd:10.4f}{0.0:10.4f}{0.0:10.4f}{vdc:10.4f}{0:10d}{0.0:10.4f}{1e20:10.3e}",
            "".join(f"{v:10.4f}" for v in (1, 1, 0, 0, 1, 1, 1, 1))]


def run(deck_text, threads=1, tag="deck"):
    d = tempfile.mkdtemp(prefix="pontoon_sc_")
    path = os.path.join(d, tag + ".k")
    with open(path, "w") as f:
        f.write(deck_text)
    out = os.path.join(d, "out")
    p = subprocess.run([EXE, "run", path, "-o", out, "--quiet", "--threads", str(threads)],
                       capture_output=True, text=True, errors="replace", timeout=600)
    if p.returncode != 0:
        print(p.stdout + p.stderr)
        fail(f"run {tag} failed (exit {p.returncode})")
    return out


def h5(out):
    return h5py.File(os.path.join(out, "binout.h5"), "r")


def coords(f):
    g = f["nodout"]
    ids = g["ids"][:]
    xyz = np.stack([g["x_coordinate"][:], g["y_coordinate"][:], g["z_coordinate"][:]], axis=2)
    return ids, xyz  # [time, node, 3]


def same_histories(a, b, groups=("glstat", "matsum", "rcforc", "nodout")):
    with h5(a) as fa, h5(b) as fb:
        for g in groups:
            for k in fa[g]:
                if not np.array_equal(fa[g][k][:], fb[g][k][:], equal_nan=True):
                    return f"{g}/{k}"
    return None


# ---------------------------------------------------------------------------------------------
# two plates meeting at speed
# ---------------------------------------------------------------------------------------------
T_PLATE = 0.002
V0 = 10.0


def plates_deck():
    d = Deck("two elastic plates meet at 10 m/s (surface to surface)", 4.0e-4, 1.0e-5)
    n, L = 6, 0.06
    lower = d.grid(1, n, n, lambda i, j: (L * i / n, L * j / n, 0.0))
    # the upper plate is offset in x and y by a third of an element: no node over a node
    s = L / n / 3
    upper = d.grid(2, n, n, lambda i, j: (s + L * i / n, s + L * j / n, T_PLATE + 0.002))
    d.lines += section(1, T_PLATE) + elastic(1, 7800.0, 2.0e11, 0.3)
    d.lines += part(1, 1, 1, "lower plate") + part(2, 1, 1, "upper plate")
    d.node_set(1, lower)
    d.extra += ["*INITIAL_VELOCITY", f"{1:10d}", f"{0.0:10.4f}{0.0:10.4f}{V0:10.4f}"]
    d.extra += contact("AUTOMATIC_SURFACE_TO_SURFACE", 1, 1, 2, 3, 3, title="plates")
    return d, lower, upper


def case_plates():
    d, lower, upper = plates_deck()
    text = d.text()
    out1 = run(text, 1, "plates")
    with h5(out1) as f:
        ms = f["matsum"]
        pz = ms["z_momentum"][:]  # [time, part]
        ids = list(ms["ids"][:])
        p_lo, p_up = pz[:, ids.index(1)], pz[:, ids.index(2)]
        m_lo = ms["mass"][0, ids.index(1)]
        p0 = m_lo * V0
        tot = p_lo + p_up
        expect(np.max(np.abs(tot - p0)) < 1e-6 * p0, f"total z momentum kept: max drift {np.max(np.abs(tot - p0)) / p0:.2e} of {p0:.4g}")
        expect(p_up[-1] > 0.8 * p0 and p_lo[-1] < 0.2 * p0,
               f"the struck plate takes the momentum: upper {p_up[-1] / p0:.3f}, lower {p_lo[-1] / p0:.3f} of the initial")
        nid, xyz = coords(f)
        nid = list(nid)
        zl = xyz[:, [nid.index(k) for k in lower], 2]
        zu = xyz[:, [nid.index(k) for k in upper], 2]
        gap = np.min(zu, axis=1) - np.max(zl, axis=1)
        expect(np.min(gap) > 0.9 * T_PLATE, f"smallest gap between the plates {np.min(gap) * 1e3:.4f} mm >= 90 % of t = {T_PLATE * 1e3} mm")
        g = f["glstat"]
        ratio = g["energy_ratio"][:]
        # one flat impact of every node at once, near the springs' step limit: the discrete
        # impact loses part of its energy (docs/contact.md, "Impacts near the step limit")
        expect(abs(ratio[-1] - 1) < 0.02, f"energy ratio after the impact within 2 %: {ratio[-1]:.5f} (lowest {ratio.min():.5f})")
        si = g["sliding_interface_energy"][:]
        ke0 = g["kinetic_energy"][0]
        expect(np.max(si) > 1e-3 * ke0, f"the contact springs store energy during the impact (max {np.max(si):.4g} J)")
        expect(abs(si[-1]) < 1e-3 * ke0, f"and give it back after separation ({si[-1]:.3g} J)")
        rc = f["rcforc"]
        sz, mz = rc["slave_z_force"][:, 0], rc["master_z_force"][:, 0]
        expect(np.max(np.abs(sz)) > 0 and np.max(np.abs(sz + mz)) <= 1e-9 * np.max(np.abs(sz)),
               f"rcforc: slave force = -master force (peak {np.max(np.abs(sz)):.4g} N)")
        expect(np.min(sz) < 0, "the lower (slave) plate is pushed down by the upper one")
    # a third of the step: within 1 % at every sample, also during the impact
    fine = text.replace("*CONTROL_TERMINATION", "*CONTROL_TIMESTEP\n       0.0       0.3\n*CONTROL_TERMINATION", 1)
    with h5(run(fine, 1, "plates_fine")) as f:
        ratio = f["glstat"]["energy_ratio"][:]
        expect(np.max(np.abs(ratio - 1)) < 0.01, f"TSSFAC 0.3: energy ratio within 1 % at every sample: {ratio.min():.5f} .. {ratio.max():.5f}")
    out2 = run(text, 2, "plates2")
    diff = same_histories(out1, out2)
    expect(diff is None, f"1 and 2 threads give identical histories (first difference: {diff})")


# ---------------------------------------------------------------------------------------------
# friction: a plate sliding on a held plate under a body load
# ---------------------------------------------------------------------------------------------
def case_friction():
    mu, acc, vx = 0.3, 2000.0, 1.0
    t_stop = vx / (mu * acc)
    d = Deck("a plate slides on a held plate with Coulomb friction", 1.6 * t_stop, t_stop / 50)
    n, L = 8, 0.16
    lower = d.grid(1, n, n, lambda i, j: (L * i / n, L * j / n, 0.0))
    m_, l_ = 2, 0.04
    x0 = 0.03
    upper = d.grid(2, m_, m_, lambda i, j: (x0 + l_ * i / m_, 0.06 + l_ * j / m_, T_PLATE))
    d.lines += section(1, T_PLATE) + elastic(1, 7800.0, 2.0e11, 0.3)
    d.lines += part(1, 1, 1, "held plate") + part(2, 1, 1, "slider")
    d.node_set(1, lower)
    d.node_set(2, upper)
    d.extra += ["*BOUNDARY_SPC_SET", f"{1:10d}{0:10d}" + f"{1:10d}" * 6]
    d.extra += ["*INITIAL_VELOCITY", f"{2:10d}", f"{vx:10.4f}{0.0:10.4f}{0.0:10.4f}"]
    # the body load acts on every part; the held plate's nodes are fixed
    d.extra += ["*LOAD_BODY_Z", f"{1:10d}{1.0:10.4f}",
                "*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6e}{acc:20.6e}", f"{1.0:20.6e}{acc:20.6e}"]
    d.extra += contact("AUTOMATIC_SURFACE_TO_SURFACE", 1, 2, 1, 3, 3, fs=mu, fd=mu, vdc=40.0, title="slider")
    out = run(d.text(), 1, "friction")
    with h5(out) as f:
        t = f["matsum"]["time"][:]
        ids = list(f["matsum"]["ids"][:])
        k = ids.index(2)
        mass = f["matsum"]["mass"][0, k]
        vxs = f["matsum"]["x_momentum"][:, k] / mass
        # deceleration from the velocity history while sliding (v between 80 % and 20 % of v0)
        sel = (vxs < 0.8 * vx) & (vxs > 0.2 * vx)
        a_fit = -np.polyfit(t[sel], vxs[sel], 1)[0]
        expect(abs(a_fit / (mu * acc) - 1) < 0.05, f"sliding deceleration {a_fit:.4g} m/s^2 vs mu a = {mu * acc:.4g} (5 %)")
        nid, xyz = coords(f)
        nid = list(nid)
        xs = xyz[:, [nid.index(q) for q in upper], 0].mean(axis=1)
        dist = xs[-1] - xs[0]
        ref = vx * vx / (2 * mu * acc)
        expect(abs(dist / ref - 1) < 0.05, f"sliding distance {dist * 1e3:.4f} mm vs v^2 / (2 mu a) = {ref * 1e3:.4f} mm (5 %)")
        expect(abs(vxs[-1]) < 0.02 * vx, f"the slider stops ({vxs[-1]:.3g} m/s)")
        si = f["glstat"]["sliding_interface_energy"][:]
        ke = 0.5 * mass * vx * vx
        expect(si[-1] > 0.9 * ke, f"friction work in the sliding energy: {si[-1]:.4g} J vs the slider's kinetic energy {ke:.4g} J")


# ---------------------------------------------------------------------------------------------
# single surface: a hairpin strip folds onto itself
# ---------------------------------------------------------------------------------------------
T_FOLD = 0.002


def fold_deck(with_contact=True):
    d = Deck("a hairpin strip whose legs meet (single surface)", 1.5e-3, 2.5e-5)
    h, length, width, nl, nw, nb = 0.006, 0.06, 0.02, 12, 4, 6
    # legs along x at z = +-h, joined at x = 0 by a half circle of radius h (x <= 0)
    ids = []
    nu = nl + nb + nl
    def pos(i, j):
        y = width * j / nw
        if i <= nl:
            return (length * (1 - i / nl), y, -h)
        if i <= nl + nb:
            a = math.pi * (i - nl) / nb
            return (-h * math.sin(a), y, -h * math.cos(a))
        return (length * (i - nl - nb) / nl, y, h)
    all_ = d.grid(1, nu, nw, pos)
    d.lines += section(1, T_FOLD) + elastic(1, 2700.0, 7.0e10, 0.3)
    d.lines += part(1, 1, 1, "hairpin")
    lower = [n for n in all_ if d.nodes[n - 1][2] < -0.99 * h and d.nodes[n - 1][0] > 0.3 * length]
    upper = [n for n in all_ if d.nodes[n - 1][2] > 0.99 * h and d.nodes[n - 1][0] > 0.3 * length]
    d.node_set(1, lower)
    d.node_set(2, upper)
    d.extra += ["*INITIAL_VELOCITY", f"{1:10d}", f"{0.0:10.4f}{0.0:10.4f}{20.0:10.4f}"]
    d.extra += ["*INITIAL_VELOCITY", f"{2:10d}", f"{0.0:10.4f}{0.0:10.4f}{-20.0:10.4f}"]
    if with_contact:
        d.extra += contact("AUTOMATIC_SINGLE_SURFACE", 1, 1, 0, 3, 0, title="self")
    return d, lower, upper


def fold_gap(out, d, lower, upper):
    """Smallest z gap between the legs' nodes over the legs' far part, per sample."""
    with h5(out) as f:
        nid, xyz = coords(f)
    nid = list(nid)
    zl = xyz[:, [nid.index(k) for k in lower], 2]
    zu = xyz[:, [nid.index(k) for k in upper], 2]
    return np.min(zu, axis=1) - np.max(zl, axis=1)


def case_fold():
    d, lower, upper = fold_deck(True)
    text = d.text()
    out1 = run(text, 1, "fold")
    gap = fold_gap(out1, d, lower, upper)
    expect(np.min(gap) > 0.9 * T_FOLD, f"single surface: smallest gap between the legs {np.min(gap) * 1e3:.4f} mm >= 90 % of t = {T_FOLD * 1e3} mm")
    with h5(out1) as f:
        ratio = f["glstat"]["energy_ratio"][:]
        expect(np.max(np.abs(ratio - 1)) < 0.02, f"energy ratio within 2 %: {ratio.min():.5f} .. {ratio.max():.5f}")
        rc = f["rcforc"]
        # A single surface is both sides of its own contact: its net force is zero by action and
        # reaction, so the record of the contact acting is the mass of the nodes in contact.
        expect(np.max(rc["slave_mass"][:, 0]) > 0, f"rcforc records nodes in contact (largest mass {np.max(rc['slave_mass'][:, 0]):.3e} kg)")
    d0, lo0, up0 = fold_deck(False)
    gap0 = fold_gap(run(d0.text(), 1, "fold_free"), d0, lo0, up0)
    expect(np.min(gap0) < 0, f"without the contact the legs pass through each other (gap {np.min(gap0) * 1e3:.3f} mm)")
    out2 = run(text, 2, "fold2")
    diff = same_histories(out1, out2)
    expect(diff is None, f"1 and 2 threads give identical histories (first difference: {diff})")


# ---------------------------------------------------------------------------------------------
# square aluminium tube crushed by a rigid plate (tools/shell_deck tube)
# ---------------------------------------------------------------------------------------------
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def tube_deck(args):
    d = tempfile.mkdtemp(prefix="pontoon_tube_")
    path = os.path.join(d, "tube.k")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "shell_deck"), "tube", *args, "-o", path, "-q"],
                   check=True)
    with open(path) as f:
        return f.read()


def crush_curve(out):
    """(plate travel, plate force) from rcforc of contact 1 (the plate is side B), the self
    contact's peak force, and glstat's energy ratio."""
    with h5(out) as f:
        rc = f["rcforc"]
        ids = list(rc["ids"][:])
        t = rc["time"][:]
        fz = rc["master_z_force"][:, ids.index(1)]
        self_f = np.nanmax(np.abs(rc["slave_z_force"][:, ids.index(2)])) if 2 in ids else 0.0
        ratio = f["glstat"]["energy_ratio"][:]
        disp = -f["rbdout"]["global_dz"][:, 0]
    return t, disp, fz, self_f, ratio


def mean_force(disp, fz, d0):
    """Energy / travel over the plate travel after d0 (trapezoidal rule)."""
    sel = disp >= d0
    x, y = disp[sel], fz[sel]
    return np.trapz(y, x) / (x[-1] - x[0])


def case_tube_threads():
    """A 10 x 40 shell tube crushed 25 mm: 1 and 2 threads identical, both contacts act, energy kept."""
    text = tube_deck(["--width", "0.05", "--thickness", "0.0015", "--ns", "10", "--nz", "40", "--crush", "0.025"])
    out1 = run(text, 1, "tube")
    t, disp, fz, self_f, ratio = crush_curve(out1)
    expect(np.max(fz) > 0, f"the plate pushes the tube (peak {np.max(fz):.4g} N)")
    expect(self_f > 0, f"the single-surface contact acts (peak {self_f:.4g} N)")
    expect(np.max(np.abs(ratio - 1)) < 0.01, f"energy ratio within 1 %: {ratio.min():.5f} .. {ratio.max():.5f}")
    out2 = run(text, 2, "tube2")
    diff = same_histories(out1, out2, groups=("glstat", "rcforc", "rbdout"))
    expect(diff is None, f"1 and 2 threads give identical histories (first difference: {diff})")


def fold_lobes(out, t):
    """Outward lobes of the side x = +b/2 in the last nodout sample: local maxima of the
    x displacement above 2 t along the centre line, and the original z span they cover."""
    with h5(out) as f:
        g = f["nodout"]
        dx = g["x_displacement"][-1, :]
        z0 = g["z_coordinate"][0, :]
    order = np.argsort(z0)
    dx, z0 = dx[order], z0[order]
    lobes = [k for k in range(1, len(dx) - 1) if dx[k] > 2 * t and dx[k] >= dx[k - 1] and dx[k] > dx[k + 1]]
    folded = z0[np.abs(dx) > 2 * t]
    span = (z0[-1] - folded.min()) if len(folded) else 0.0
    return lobes, span, z0, dx


def case_tube():
    """decks/shells/tube_al_50x1.5.k (slow): progressive folding, mean force against theory."""
    import json
    deck = os.path.join(ROOT, "decks", "shells", "tube_al_50x1.5.k")
    with open(deck) as f:
        text = f.read()
    with open(deck + ".json") as f:
        ref = json.load(f)["references"][0]
    out = run(text, 1, "tube_al")
    t, disp, fz, self_f, ratio = crush_curve(out)
    b, tk = 0.05, 0.0015
    # Folding theory is for a rigid-perfectly plastic material. The deck's Voce curve hardens
    # from 80 to 180 MPa; the usual flow stress (sigma_0.2 + sigma_u) / 2 and the saturation
    # stress bound the theory's answer for it.
    sig_lo, sig_hi = ref["flow_stress"], 180.0e6
    aj_lo, aj_hi = ref["value"], ref["value"] * sig_hi / sig_lo
    wa_lo = 9.56 * sig_lo * tk ** (5.0 / 3.0) * b ** (1.0 / 3.0)
    pm = mean_force(disp, fz, 0.005)
    print(f"mean crush force {pm:.1f} N over {disp[-1] * 1e3:.1f} mm of travel (from 5 mm); Abramowicz-Jones "
          f"{aj_lo:.0f} N (sigma_0 {sig_lo / 1e6:.1f} MPa) .. {aj_hi:.0f} N (180 MPa); Wierzbicki-Abramowicz "
          f"{wa_lo:.0f} N (sigma_0 {sig_lo / 1e6:.1f} MPa)")
    expect(aj_lo < pm < aj_hi, f"mean force {pm:.0f} N within Abramowicz-Jones for the curve's flow stress range ({aj_lo:.0f} .. {aj_hi:.0f} N)")
    lobes, span, z0, dx = fold_lobes(out, tk)
    h = 0.99 * tk ** (1.0 / 3.0) * b ** (2.0 / 3.0)
    spacing = np.diff(z0[lobes])
    print("outward lobes at z0 (mm):", [round(z0[k] * 1e3, 1) for k in lobes],
          "spacing (mm):", np.round(spacing * 1e3, 1), f"vs 2 H = 2 x 0.99 t^(1/3) b^(2/3) = {2 * h * 1e3:.1f} mm "
          "(reported, not asserted: docs/validation.md)", f"folded span {span * 1e3:.1f} mm")
    expect(len(lobes) >= 3, f"progressive folding: {len(lobes)} outward lobes on the side's centre line")
    # Abramowicz-Jones: a fold of original length 2H shortens the tube by 0.73 x 2H
    eff = disp[-1] / span
    expect(abs(eff / 0.73 - 1) < 0.2, f"plate travel / folded tube length {eff:.3f} vs the effective crushing distance 0.73 (20 %)")
    expect(self_f > 0, f"the folds touch through the single-surface contact (peak {self_f:.4g} N)")
    expect(np.max(np.abs(ratio - 1)) < 0.01, f"energy ratio within 1 %: {ratio.min():.5f} .. {ratio.max():.5f}")


def case_tube_plastic():
    """decks/shells/tube_al_50x1.5.k with a perfectly plastic curve (slow): the folding shells'
    contact keeps the energy (before the fold-hinge and side rules of docs/contact.md these
    runs ended at 1.064 and 1.110)."""
    deck = os.path.join(ROOT, "decks", "shells", "tube_al_50x1.5.k")
    with open(deck) as f:
        text = f.read()
    card = "         1    2700.0    7.0e10       0.3     8.0e7       0.0    1.0e21       0.0"
    curve = "       0.0       0.0         2         0       0.0"
    if card not in text or curve not in text:
        fail("the tube deck's *MAT_024 cards are not where this test expects them")
    for sigy in (1.08e8, 1.8e8):
        plastic = text.replace(card, card.replace("     8.0e7", f"{sigy:10.3e}")).replace(
            curve, "       0.0       0.0         0         0       0.0")
        out = run(plastic, 1, f"tube_pp_{sigy:.0e}")
        t, disp, fz, self_f, ratio = crush_curve(out)
        with h5(out) as f:
            g = f["glstat"]
            bal = (g["kinetic_energy"][:] + g["internal_energy"][:] + g["hourglass_energy"][:] +
                   g["sliding_interface_energy"][:] - g["external_work"][:])
        jump = np.max(np.abs(np.diff(bal)))
        print(f"SIGY {sigy / 1e6:.0f} MPa: mean force {mean_force(disp, fz, 0.005):.0f} N, energy ratio "
              f"{ratio.min():.5f} .. {ratio.max():.5f}, largest change of the balance between samples {jump:.3g} J")
        expect(np.max(np.abs(ratio - 1)) < 0.01, f"SIGY {sigy / 1e6:.0f} MPa: energy ratio within 1 %: {ratio.min():.5f} .. {ratio.max():.5f}")
        expect(jump < 1.0, f"SIGY {sigy / 1e6:.0f} MPa: no energy jump between history samples ({jump:.3g} J < 1 J)")


CASES = {k[5:]: v for k, v in globals().items() if k.startswith("case_")}

if __name__ == "__main__":
    EXE = sys.argv[1]
    if len(sys.argv) < 3 or sys.argv[2] not in CASES:
        sys.exit(f"usage: {sys.argv[0]} PONTOON {{{','.join(CASES)}}}")
    CASES[sys.argv[2]]()
