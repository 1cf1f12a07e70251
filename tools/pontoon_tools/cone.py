"""Rigid cone dropped onto calm water: the drop tests of Boom, Truscott, Fish and Habtour.

The deck is a quarter of the axisymmetric problem in 3-D: the cone axis is the z axis, the
planes x = 0 and y = 0 are SPH symmetry planes, the cone (a *MAT_RIGID shell part, a quarter
of the body's mass, moving only along z) touches the calm free surface z = 0 with its tip at
t = 0 and enters at the impact speed sqrt(2 g H).  The water, its equation of state, the
SPH controls, the SPH-to-body contact and the histories are written by the helpers of
wedge.py, so that the wedge and the cone decks share one way of writing them.

Source of the geometry and masses: the authors' data set and analysis code,
https://github.com/Illimited-Lab/TwoBodyConeImpactData (ConeImpact.py: R = 0.026 m,
m1 = 522.8 g, bearing 34.28 g, head mass per half angle, spring-seat mass per stiffness,
rho = 997 kg/m^3, sampling 1/4000 s); paper: arXiv 2403.13262.
"""

import math

from . import kfile
from . import water_entry
from . import wedge

# --------------------------------------------------------------------------------------
# The experiment (ConeImpact.py of the data set)
# --------------------------------------------------------------------------------------

BOOM = {
    "radius": 0.026,           # m, cone base radius (diameter 52 mm)
    "body_length": 0.265,      # m, cylindrical rear body behind the cone
    "m1": 0.5228,              # kg, rear body
    "m_bearing": 0.03428,      # kg
    "head_mass": {10: 0.0458, 12: 0.0436, 25: 0.0312, 30: 0.0283, 40: 0.0321, 45: 0.0301,
                  50: 0.0307, 60: 0.0300, 70: 0.0280, 80: 0.0257},   # kg, cone head
    "spring_mass": {"R": 0.0025, "S": 0.0015, "F": 0.004},           # kg, spring or rigid seat
    "rho": 997.0,              # kg/m^3
    "g": 9.81,                 # m/s^2
    "sample_dt": 1.0 / 4000.0,  # s, the authors' nominal sampling interval
}

DATA_URL = "https://github.com/Illimited-Lab/TwoBodyConeImpactData"
PAPER = ("B. Boom, T. Truscott, F. E. Fish, E. Habtour, \"Tuning body shape and stiffness to "
         "mitigate water-entry forces\", arXiv 2403.13262")

PID_CONE, PID_DENSE, PID_COARSE = 1, 2, 3
PART_NAMES = {PID_CONE: "cone (rigid)", PID_DENSE: "water SPH dense",
              PID_COARSE: "water SPH coarse"}
PARAMS_TAG = "$ pontoon-cone: "
PARAMS_FORMAT = 1

# bath sizing (see ConeModel): side walls WIDTH_RADII R from the axis, bottom DEPTH_RADII R
# below the deepest tip position; the dense box reaches DENSE_MARGIN R past the cone radius
# and below the deepest tip position
WIDTH_RADII = 4.0
DEPTH_RADII = 3.0
DENSE_MARGIN = 0.5
END_TIME_SCALE = 2.0   # default end time: 2 h / V, h = R / tan(half angle) the cone height
CYLINDER_MARGIN = 0.5  # the modelled rear cylinder reaches CYLINDER_MARGIN R above the water
SHELL_THICKNESS = wedge.WEDGE_SHELL_THICKNESS
EPS = 1.0e-9


class DeckError(ValueError):
    """Invalid combination of options (reported to the user, exit status 2)."""


def parse_case(name):
    """'SR60100' -> ('R', 60.0, 1.00): stiffness letter, half angle (deg), drop height (m),
    following the data set's README (S, stiffness, two-digit half angle, height in cm)."""
    text = name.strip().upper()
    if len(text) != 7 or text[0] != "S" or text[1] not in "RSF" or not text[2:].isdigit():
        raise DeckError("case %r: expected S<R|S|F><half angle, 2 digits><height in cm, "
                        "3 digits>, e.g. SR60100" % name)
    return text[1], float(text[2:4]), int(text[4:7]) / 100.0


def boom_mass(half_angle, stiffness="R"):
    """Mass of the whole falling body (m1 + bearing + head + seat), kg, as ConeImpact.py."""
    key = int(round(half_angle))
    if abs(half_angle - key) > EPS or key not in BOOM["head_mass"]:
        raise DeckError("no head mass for half angle %g deg in the data set (have %s); give "
                        "--mass" % (half_angle, ", ".join(str(k) for k in sorted(BOOM["head_mass"]))))
    return BOOM["m1"] + BOOM["m_bearing"] + BOOM["head_mass"][key] + BOOM["spring_mass"][stiffness]


def impact_speed(height, g=BOOM["g"]):
    return math.sqrt(2.0 * g * height)


def _count(length, pitch):
    return max(1, int(round(length / pitch - 1e-9)))


def _ceil_multiple(length, pitch):
    return math.ceil(length / pitch - 1e-9) * pitch


class Box:
    """A block of particles: corner lo, lengths size, counts n, part pid."""

    def __init__(self, pid, lo, hi, dx):
        self.pid = pid
        self.lo = tuple(float("%.10g" % v) for v in lo)
        self.size = tuple(float("%.10g" % (b - a)) for a, b in zip(lo, hi))
        self.counts = tuple(_count(s, dx) for s in self.size)
        self.dx = dx

    def count(self):
        return self.counts[0] * self.counts[1] * self.counts[2]

    def pitch(self):
        return tuple(s / n for s, n in zip(self.size, self.counts))


class ConeModel:
    """The quarter-model cone drop.  Lengths in m, angle in degrees (the half angle between the
    axis and the cone surface; the deadrise of the equivalent wedge is 90 - half angle)."""

    def __init__(self, half_angle, radius=BOOM["radius"], mass=None, velocity=None, height=1.0,
                 stiffness="R", end_time=None, dense_dx=0.002, coarse_dx=None,
                 width_radii=WIDTH_RADII, depth_radii=DEPTH_RADII, dense_margin=DENSE_MARGIN,
                 sound_speed=None, bulk_viscosity=None, density_diffusion=None, gravity=True,
                 n_theta=None, density=BOOM["rho"], inset=0.0):
        if not 0.0 < half_angle < 90.0:
            raise DeckError("--half-angle must lie in (0, 90) degrees, got %g" % half_angle)
        self.half_angle = half_angle
        self.radius = radius
        self.height = height
        self.mass = mass if mass is not None else boom_mass(half_angle, stiffness)
        self.velocity = velocity if velocity is not None else impact_speed(height)
        if not self.velocity > 0.0:
            raise DeckError("the impact speed must be positive")
        self.cone_height = radius / math.tan(math.radians(half_angle))
        self.end_time = (end_time if end_time is not None
                         else float("%.4g" % (END_TIME_SCALE * self.cone_height / self.velocity)))
        self.gravity = gravity
        self.bulk_viscosity = bulk_viscosity
        self.density_diffusion = density_diffusion
        self.dense_dx = dense_dx
        self.coarse_dx = coarse_dx if coarse_dx is not None else dense_dx
        if self.coarse_dx < dense_dx - EPS:
            raise DeckError("--coarse-dx must not be smaller than --dense-dx")
        if width_radii <= 1.0 or depth_radii <= 0.0 or dense_margin < 0.0:
            raise DeckError("--width-radii must exceed 1, --depth-radii be positive and "
                            "--dense-margin not negative")
        self.width_radii, self.depth_radii, self.dense_margin = width_radii, depth_radii, dense_margin
        self.water = dict(wedge.WATER)
        self.water["rho"] = density
        self.sound_speed_auto = sound_speed == "auto"
        self.mach_speed = None
        if self.sound_speed_auto:
            self.water["C"], self.mach_speed = self.mach_sound_speed()
        elif sound_speed is not None:
            self.water["C"] = float(sound_speed)
        # deepest tip position over the run: the impact speed (plus gravity) over the end time,
        # an upper bound as the water slows the cone
        g = BOOM["g"] if gravity else 0.0
        self.penetration = self.velocity * self.end_time + 0.5 * g * self.end_time ** 2
        if inset < 0.0 or inset >= 0.5 * radius:
            raise DeckError("--inset must lie in [0, R / 2), got %g" % inset)
        self.inset = inset
        # the shell mid-surface lies face_offset inside the true body surface: half the shell
        # thickness (the contact surface of a shell lies t/2 outside its mid-surface, so the
        # outer contact surface is the true body) plus the diagnostic inset
        self.face_offset = 0.5 * SHELL_THICKNESS + inset
        self.n_theta = n_theta if n_theta is not None else max(6, int(math.ceil(
            0.5 * math.pi * radius / (2.0 * dense_dx))))
        self._layout()

    def mach_sound_speed(self):
        """(C, speed): 10 x the larger of the body speed (impact speed + g T) and the jet speed
        of the wedge with the same deadrise, pi V cot(90 deg - half angle) (the axisymmetric
        Wagner spray root moves at 4/pi V tan(half angle), slower than the plane one, so the
        plane value bounds it), rounded up to four significant digits."""
        g = BOOM["g"] if self.gravity else 0.0
        speed = self.velocity + g * self.end_time
        largest = max(speed, water_entry.jet_tip_speed(90.0 - self.half_angle, speed))
        return wedge.round_up_4(water_entry.MACH_FACTOR * largest), largest

    def _layout(self):
        R, dc, dd = self.radius, self.coarse_dx, self.dense_dx
        self.half_width = _ceil_multiple(self.width_radii * R, dc)
        self.depth = _ceil_multiple(self.penetration + self.depth_radii * R, dc)
        boxes = []
        if dc > dd + EPS:
            a = min(_ceil_multiple((1.0 + self.dense_margin) * R, dc), self.half_width)
            b = min(_ceil_multiple(self.penetration + self.dense_margin * R, dc), self.depth)
            self.dense_box = (a, b)
            X, D = self.half_width, self.depth
            boxes.append(Box(PID_DENSE, (0.0, 0.0, -b), (a, a, 0.0), dd))
            if a < X - EPS:
                boxes.append(Box(PID_COARSE, (a, 0.0, -b), (X, a, 0.0), dc))
                boxes.append(Box(PID_COARSE, (0.0, a, -b), (X, X, 0.0), dc))
            if b < D - EPS:
                boxes.append(Box(PID_COARSE, (0.0, 0.0, -D), (X, X, -b), dc))
        else:
            self.dense_box = None
            boxes.append(Box(PID_DENSE, (0.0, 0.0, -self.depth),
                             (self.half_width, self.half_width, 0.0), dd))
        self.boxes = boxes
        # modelled rear cylinder: up to CYLINDER_MARGIN R above the water at the end
        self.cylinder_length = max(0.0, self.penetration + CYLINDER_MARGIN * R - self.cone_height)

    def particle_counts(self):
        counts = {}
        for b in self.boxes:
            counts[b.pid] = counts.get(b.pid, 0) + b.count()
        return counts

    def model_mass(self):
        return 0.25 * self.mass

    def geometry(self):
        """Quarter shell of the cone (and the rear cylinder): nodes [(x, y, z)], quads
        [(n1, n2, n3, n4)] (0-based; the tip elements are triangles with n3 = n4), area.

        The mid-surface is the body surface moved face_offset inwards along its normal: a cone
        of the same half angle with its tip face_offset / sin(half angle) above the true tip,
        and a cylinder of radius R - face_offset, joined where they meet (just above the true
        shoulder); the top stays where the true body's modelled top is."""
        R, h = self.radius, self.cone_height
        beta = math.radians(self.half_angle)
        s = self.face_offset
        z0 = s / math.sin(beta)
        Ri = R - s
        hi = Ri / math.tan(beta)           # height of the inset cone, tip to shoulder
        top = h + self.cylinder_length
        nt = self.n_theta
        slant = math.hypot(Ri, hi)
        ns = max(2, int(math.ceil(slant / self.dense_dx)))
        # rings along the generatrix (radius, z); ring 0 is the tip
        rings = [(Ri * i / ns, z0 + hi * i / ns) for i in range(ns + 1)]
        length = top - (z0 + hi)
        if length > EPS:
            nc = max(1, int(math.ceil(length / (2.0 * self.dense_dx))))
            rings += [(Ri, z0 + hi + length * k / nc) for k in range(1, nc + 1)]
        tip = (0.0, 0.0, z0)
        nodes = [tip]
        ring_ids = [[0] * (nt + 1)]
        for r, z in rings[1:]:
            ids = []
            for j in range(nt + 1):
                th = 0.5 * math.pi * j / nt
                x = 0.0 if j == nt else r * math.cos(th)
                y = 0.0 if j == 0 else r * math.sin(th)
                ids.append(len(nodes))
                nodes.append((x, y, z))
            ring_ids.append(ids)
        quads = []
        for i in range(len(rings) - 1):
            lo, hi = ring_ids[i], ring_ids[i + 1]
            for j in range(nt):
                if i == 0:
                    quads.append((0, hi[j], hi[j + 1], hi[j + 1]))
                else:
                    quads.append((lo[j], hi[j], hi[j + 1], lo[j + 1]))
        area = 0.0
        for q in quads:
            p = [nodes[k] for k in q]
            area += _tri_area(p[0], p[1], p[2]) + (0.0 if q[2] == q[3] else
                                                   _tri_area(p[0], p[2], p[3]))
        return nodes, quads, area


def _tri_area(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    w = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return 0.5 * math.sqrt(sum(t * t for t in w))


def read_deck_parameters(path):
    return wedge.read_deck_parameters(path, tag=PARAMS_TAG)


class DeckWriter:
    def __init__(self, model, command, title_name, case=None):
        self.m = model
        self.command = command
        self.title_name = title_name
        self.case = case

    def parameters(self, counts, ro):
        m = self.m
        return {
            "format": PARAMS_FORMAT, "case": self.case, "half_angle": m.half_angle,
            "radius": m.radius, "cone_height": float("%.12g" % m.cone_height),
            "cylinder_length": float("%.12g" % m.cylinder_length),
            "mass": float("%.12g" % m.mass), "model_mass": float("%.12g" % m.model_mass()),
            "mass_scale": 4.0, "drop_height": m.height,
            "velocity": float("%.12g" % m.velocity), "end_time": m.end_time,
            "gravity": BOOM["g"] if m.gravity else 0.0, "density": m.water["rho"],
            "sound_speed": float("%.12g" % m.water["C"]), "dense_dx": m.dense_dx, "coarse_dx": m.coarse_dx,
            "half_width": float("%.12g" % m.half_width), "depth": float("%.12g" % m.depth),
            "penetration_bound": float("%.12g" % m.penetration),
            "dense_box": [float("%.12g" % v) for v in m.dense_box] if m.dense_box else None,
            "particles": sum(counts.values()),
            "particles_by_part": {str(k): v for k, v in sorted(counts.items())},
            "body_part": PID_CONE, "vertical_axis": "z",
            "bulk_viscosity": list(m.bulk_viscosity) if m.bulk_viscosity else None,
            "density_diffusion": m.density_diffusion,
            "face_offset": float("%.12g" % m.face_offset), "inset": m.inset,
        }

    def write(self, fh):
        m = self.m
        nodes, quads, area = m.geometry()
        ro = m.model_mass() / (area * SHELL_THICKNESS)
        counts = m.particle_counts()
        sph_pids = sorted(counts)
        w = m.water
        lines = [
            "pontoon deck: %s - rigid cone, half angle %g deg, entering calm water (quarter "
            "model)" % (self.title_name, m.half_angle),
            "generated by: %s" % self.command,
            "run:          pontoon run %s" % self.title_name,
            "",
            "units:    SI (m, kg, s, N, Pa)",
            "axes:     z up along the cone axis (x = y = 0), tip on the calm surface z = 0 at "
            "t = 0; SPH symmetry planes x = 0 and y = 0 (a quarter of the axisymmetric drop)",
            "source:   %s;" % PAPER,
            "          data %s%s" % (DATA_URL, (" case %s" % self.case) if self.case else ""),
            "cone:     radius %.6g m, half angle %g deg, height %.6g m; rear cylinder modelled "
            "over %.6g m" % (m.radius, m.half_angle, m.cone_height, m.cylinder_length),
            "          body mass %.6g kg (modelled quarter %.6g kg: *MAT_RIGID RO %.6g on %.6g m^2 "
            "of %.4g m shells); translations x, y and all rotations fixed"
            % (m.mass, m.model_mass(), ro, area, SHELL_THICKNESS),
            "          impact speed %.6g m/s = sqrt(2 g H), H = %.6g m; gravity %s"
            % (m.velocity, m.height, "on" if m.gravity else "off"),
            "contact:  shell mid-surface %.6g m inside the body surface (half the shell "
            "thickness%s): the contact surface," % (
                m.face_offset, (" + inset %.6g m, a diagnostic" % m.inset) if m.inset else ""),
            "          t/2 outside the mid-surface, is the %s; the particles (SAST = spacing) "
            "stop half a spacing" % ("body surface" if not m.inset else "inset surface"),
            "          from it, so the water's edge, half a spacing beyond the outer particle "
            "centres, meets it",
            "bath:     quarter tank %.6g x %.6g m, depth %.6g m (walls %g R from the axis, bottom "
            "%g R below the deepest tip position %.4g m)" % (
                m.half_width, m.half_width, m.depth, m.width_radii, m.depth_radii,
                m.penetration),
        ]
        if m.dense_box:
            lines.append("          dense particles %.6g m within %.6g m of the axis and %.6g m "
                         "of the surface, coarse %.6g m elsewhere" % (
                             m.dense_dx, m.dense_box[0], m.dense_box[1], m.coarse_dx))
        else:
            lines.append("          uniform particles %.6g m" % m.dense_dx)
        lines.append("          %d particles (%s)" % (sum(counts.values()), ", ".join(
            "part %d: %d" % kv for kv in sorted(counts.items()))))
        lines.append("water:    *MAT_NULL RO %g + *EOS_GRUNEISEN C %g m/s%s" % (
            w["rho"], w["C"], " (Mach rule: 10 x %.4g m/s)" % m.mach_speed
            if m.sound_speed_auto else ""))
        lines.append("compare:  tools/compare_drop RUN_DIR --deck %s" % self.title_name)
        out = ["$ " + t if t else "$" for t in lines]
        out += wedge.params_comment_lines(self.parameters(counts, ro), tag=PARAMS_TAG)
        fh.write("\n".join(out) + "\n")

        d = kfile.Deck()
        d.keyword("KEYWORD")
        d.keyword("TITLE")
        d.raw(("Rigid cone drop, half angle %g deg, V %.4g m/s" % (m.half_angle, m.velocity))[:80])
        d.keyword("CONTROL_TERMINATION")
        d.card(["ENDTIM", "ENDCYC", "DTMIN", "ENDENG", "ENDMAS"], [m.end_time, 0, 0.0, 0.0, 0.0])
        if m.bulk_viscosity is not None:
            d.keyword("CONTROL_BULK_VISCOSITY")
            d.card(["Q1", "Q2", "TYPE"], [m.bulk_viscosity[0], m.bulk_viscosity[1], 1])
        wedge.write_sph_controls(d, 3, m.density_diffusion, m.gravity)
        wedge.write_histories(d, m.end_time)
        # cone
        for pid in [PID_CONE] + sph_pids:
            d.keyword("PART")
            d.raw("$#" + "title".rjust(78))
            d.raw(PART_NAMES[pid] if pid != PID_DENSE or m.dense_box else "water SPH uniform")
            d.card(["PID", "SECID", "MID", "EOSID", "HGID", "GRAV", "ADPOPT", "TMID"],
                   [pid, pid, 1 if pid == PID_CONE else 2, 0 if pid == PID_CONE else 1,
                    0, 0, 0, 0])
            if pid == PID_CONE:
                d.keyword("SECTION_SHELL")
                d.card(["SECID", "ELFORM", "SHRF", "NIP", "PROPT", "QR/IRID", "ICOMP", "SETYP"],
                       [pid, 2, 1.0, 2, 1, 0, 0, 1])
                t = SHELL_THICKNESS
                d.card(["T1", "T2", "T3", "T4", "NLOC", "MAREA", "IDOF", "EDGSET"],
                       [t, t, t, t, 0.0, 0.0, 0.0, 0])
            else:
                wedge.write_sph_section(d, pid)
        d.keyword("MAT_RIGID")
        d.card(["MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"],
               [1, float("%.8g" % ro), wedge.rigid_body_modulus(w["C"]), wedge.WEDGE_PR,
                0.0, 0.0, 0.0])
        d.raw("$ centre-of-mass constraint: translations x and y fixed, all rotations fixed")
        d.card(["CMO", "CON1", "CON2"], [1.0, 4.0, 7.0])
        d.card(["LCO", "A2", "A3", "V1", "V2", "V3"], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        wedge.write_water(d, w, mid=2, eosid=1)
        for cid, pid in enumerate(sph_pids, start=1):
            dx = min(b.pitch()[0] for b in m.boxes if b.pid == pid)
            wedge.write_sph_contact(d, cid, pid, PID_CONE, PART_NAMES[pid] + " - cone", dx)
        d.keyword("BOUNDARY_SPH_SYMMETRY_PLANE")
        d.raw("$#     vtx       vty       vtz       vhx       vhy       vhz")
        X, D = m.half_width, m.depth
        wedge._plane(d.lines, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), "axis plane x = 0")
        wedge._plane(d.lines, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), "axis plane y = 0")
        wedge._plane(d.lines, (X, 0.0, 0.0), (-1.0, 0.0, 0.0), "tank wall x = %.6g" % X)
        wedge._plane(d.lines, (0.0, X, 0.0), (0.0, -1.0, 0.0), "tank wall y = %.6g" % X)
        wedge._plane(d.lines, (0.0, 0.0, -D), (0.0, 0.0, 1.0), "tank bottom z = %.6g" % -D)
        d.keyword("INITIAL_VELOCITY_GENERATION")
        d.card(["ID", "STYP", "OMEGA", "VX", "VY", "VZ", "IVATN", "ICID"],
               [PID_CONE, 2, 0.0, 0.0, 0.0, -float("%.8g" % m.velocity), 0, 0])
        d.card(["XC", "YC", "ZC", "NX", "NY", "NZ", "PHASE", "IRIGID"],
               [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0])
        if m.gravity:
            wedge.write_gravity(d, "z", m.end_time)
        fh.write(d.text())

        fh.write("*NODE\n" + kfile.NODE_HEADER + "\n")
        fh.write("\n".join(kfile.node_line(i + 1, *p) for i, p in enumerate(nodes)) + "\n")
        fh.write("*ELEMENT_SHELL\n" + kfile.SHELL_HEADER + "\n")
        fh.write("\n".join(kfile.element_line(e + 1, PID_CONE, [n + 1 for n in q])
                           for e, q in enumerate(quads)) + "\n")
        for b in m.boxes:
            fh.write("*DEFINE_SPH_MESH_BOX\n")
            fh.write("\n".join(kfile.mesh_box_lines(b.pid, b.lo, b.size, b.counts)) + "\n")
        fh.write("*END\n")
        return {"particles": sum(counts.values()), "particles_by_part": counts,
                "nodes": len(nodes), "elements": len(quads), "ro": ro, "area": area}
