#!/usr/bin/python3
"""Faults during `pontoon run`: each ends with a clear message and leaves readable output.

usage: run_faults_test.py PONTOON DATA_DIR CASE [DECK]

cases:
  file_size   every file may grow to 220 KiB only (RLIMIT_FSIZE, as on a full disk): exit 1,
              "cannot write <path>: File too large", d3hsp records the error, the states listed
              in d3plot.pvd are complete, glstat ends with a complete block, no temporaries
  read_only   the output folder is read-only: exit 1 with "<path>/d3hsp: <reason>"
  nodes_only  a deck with nodes and no elements runs and writes its (empty) states
  far_apart   two SPH particles 1e15 m apart: the run ends (no endless output scheduling)
  stray       an SPH block in free fall with one particle 100 m away: a warning names the
              particle, the smoothing length is the block's and the fall is the free fall
"""
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET


def run(exe, deck, out, limit=None, timeout=300):
    def child():
        if limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return subprocess.run([exe, "run", deck, "-o", out, "--threads", "1", "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=timeout, preexec_fn=child)


def check_states(out):
    """Every state listed in d3plot.pvd exists and is complete; no temporaries left."""
    pvd = ET.parse(os.path.join(out, "d3plot.pvd")).getroot()
    files = [d.get("file") for d in pvd.iter("DataSet")]
    if not files:
        sys.exit("d3plot.pvd lists no state")
    for f in files:
        path = os.path.join(out, f)
        if not os.path.isfile(path):
            sys.exit("d3plot.pvd lists a missing file %s" % f)
        with open(path, "rb") as fh:
            if not fh.read().rstrip().endswith(b"</VTKFile>"):
                sys.exit("state file %s is incomplete" % f)
    leftovers = [n for n in os.listdir(out) if n.endswith(".tmp")]
    if leftovers:
        sys.exit("temporary files left: %s" % leftovers)
    return files


def case_file_size(exe, deck):
    with tempfile.TemporaryDirectory() as out:
        p = run(exe, deck, out, limit=220 * 1024)
        if p.returncode != 1:
            sys.exit("expected exit status 1, got %d\n%s%s" % (p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
        msg = [l for l in p.stderr.splitlines() if "error termination" in l]
        if not msg or "cannot write " + out not in msg[0] or "File too large" not in msg[0]:
            sys.exit("no clear error (path and reason):\n" + p.stderr[-2000:])
        log = open(os.path.join(out, "d3hsp")).read()
        if "E r r o r" not in log or "File too large" not in log or "N o r m a l" in log:
            sys.exit("d3hsp does not record the error:\n" + log[-800:])
        files = check_states(out)
        glstat = open(os.path.join(out, "glstat")).read()
        last = glstat.rfind(" dt of cycle")
        if last < 0 or "total energy / initial energy" not in glstat[last:] or not glstat.endswith("\n"):
            sys.exit("glstat does not end with a complete block")
        with open(os.path.join(out, "binout.h5"), "rb") as fh:
            if fh.read(8) != b"\x89HDF\r\n\x1a\n":
                sys.exit("binout.h5 has no HDF5 signature")
        print("file_size: exit 1, '%s', %d complete states" % (msg[0].split(": ", 2)[-1], len(files)))


def case_read_only(exe, deck):
    with tempfile.TemporaryDirectory() as top:
        out = os.path.join(top, "ro")
        os.mkdir(out)
        mounted = False
        if os.geteuid() == 0:  # root writes through permission bits: a read-only mount instead
            r = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", out],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            if r.returncode != 0:
                print("read_only: skipped (running as root and cannot mount a read-only tmpfs)")
                return
            mounted = True
        else:
            os.chmod(out, 0o555)
        try:
            p = run(exe, deck, out)
        finally:
            if mounted:
                subprocess.run(["umount", out])
            else:
                os.chmod(out, 0o755)
        reason = "Read-only file system" if mounted else "Permission denied"
        if p.returncode == 0:
            sys.exit("a run into a read-only folder succeeded")
        if os.path.join(out, "d3hsp") + ": " + reason not in p.stderr:
            sys.exit("no path and reason in:\n" + p.stderr[-2000:])
        print("read_only: exit %d, %s" % (p.returncode, p.stderr.strip().splitlines()[-1]))


def case_nodes_only(exe, data):
    with tempfile.TemporaryDirectory() as out:
        p = run(exe, os.path.join(data, "nodes_only.k"), out, timeout=60)
        if p.returncode != 0:
            sys.exit("nodes-only deck failed (%d):\n%s%s" % (p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
        files = check_states(out)
        if len(files) != 11:
            sys.exit("expected 11 states (t = 0, 1e-4, ... 1e-3), got %d" % len(files))
        print("nodes_only: %d states" % len(files))


def case_far_apart(exe, data):
    with tempfile.TemporaryDirectory() as out:
        try:
            p = run(exe, os.path.join(data, "far_particles.k"), out, timeout=60)
        except subprocess.TimeoutExpired:
            sys.exit("the run of two particles 1e15 m apart did not end within 60 s")
        if p.returncode != 0:
            sys.exit("far-apart deck failed (%d):\n%s%s" % (p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
        files = check_states(out)
        print("far_apart: ended, %d states" % len(files))


def stray_deck(path):
    lines = ["*KEYWORD", "*TITLE", "SPH block of 1000 particles, one stray particle 100 m away, gravity",
             "*CONTROL_TERMINATION", "2.0e-3", "*SECTION_SPH", "         1", "*MAT_NULL",
             "         1    1000.0     -10.0", "*EOS_GRUNEISEN", "        21    1482.0      1.79", "*PART",
             "water", "         1         1         1        21", "*DEFINE_CURVE", "1", "0.0,9.81",
             "100.0,9.81", "*LOAD_BODY_Z", "1,1.0", "*NODE"]
    n = 0
    for k in range(10):
        for j in range(10):
            for i in range(10):
                n += 1
                lines.append("%8d%16.6f%16.6f%16.6f" % (n, 0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.005 + 0.01 * k))
    n += 1
    lines.append("%8d%16.6f%16.6f%16.6f" % (n, 100.0, 0.0, 0.0))
    lines.append("*ELEMENT_SPH")
    lines += ["%8d%8d%16.6e" % (i, 1, 1.0e-3) for i in range(1, n + 1)]
    lines += ["*DATABASE_GLSTAT", "2.0e-4", "*END"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def case_stray(exe):
    with tempfile.TemporaryDirectory() as out:
        deck = os.path.join(out, "stray.k")
        stray_deck(deck)
        p = run(exe, deck, out, timeout=120)
        if p.returncode != 0:
            sys.exit("stray-particle deck failed (%d):\n%s%s" % (p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
        warn = [l for l in p.stdout.splitlines() if l.startswith("warning:") and "isolated" in l]
        if not warn or "particle 1001" not in warn[0] or "spacing 0.01 " not in warn[0]:
            sys.exit("no warning naming the stray particle 1001 and the spacing 0.01:\n" + p.stdout[-2000:])
        if "Warning SPH part 1: 1 isolated" not in open(os.path.join(out, "d3hsp")).read():
            sys.exit("d3hsp has no warning about the isolated particle")
        glstat = open(os.path.join(out, "glstat")).read().splitlines()
        times = [float(l.split()[-1]) for l in glstat if l.strip().startswith("time.")]
        kes = [float(l.split()[-1]) for l in glstat if l.strip().startswith("kinetic energy")]
        if len(kes) < 10:
            sys.exit("expected about 11 glstat blocks, got %d" % len(kes))
        # free fall of 1001 particles of 1e-3 kg (spacing 0.01 m, rho 1000): KE = m (g t)^2 / 2
        expected = 0.5 * 1001e-3 * (9.81 * times[-1]) ** 2
        if abs(kes[-1] - expected) > 0.02 * expected:
            sys.exit("kinetic energy %.4e at t = %.4e, free fall gives %.4e" % (kes[-1], times[-1], expected))
        print("stray: warning names particle 1001, kinetic energy %.4e (free fall %.4e)" % (kes[-1], expected))


def main():
    exe, data, case = sys.argv[1], sys.argv[2], sys.argv[3]
    deck = sys.argv[4] if len(sys.argv) > 4 else None
    if case == "file_size":
        case_file_size(exe, deck)
    elif case == "read_only":
        case_read_only(exe, deck)
    elif case == "nodes_only":
        case_nodes_only(exe, data)
    elif case == "far_apart":
        case_far_apart(exe, data)
    elif case == "stray":
        case_stray(exe)
    else:
        sys.exit("unknown case " + case)


if __name__ == "__main__":
    main()
