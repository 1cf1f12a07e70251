"""Running `pontoon run` from the study tools: one way to start the solver, log its output and
name why it failed (used by wedge_study and mesh_study)."""
import os
import shlex
import signal
import subprocess
import time


def tail(text, lines=3):
    """The last `lines` non-blank lines of `text`, joined with " | "."""
    rows = [ln.strip() for ln in (text or "").splitlines() if ln.strip()]
    return " | ".join(rows[-lines:])


def run_solver(pontoon, deck, run_dir, extra_args=(), timeout=None):
    """Run `pontoon run DECK -o RUN_DIR EXTRA_ARGS`, with stdout and stderr in RUN_DIR/pontoon.log.

    Returns a dict: "command" (the command line), "wall_s" (None when it did not start),
    "returncode" (None on a time-out or a failed start), "stderr", and "error" (None on exit 0,
    otherwise why: time-out, start failure, a signal by name, or the exit status with the last
    lines of standard error or of the log)."""
    os.makedirs(run_dir, exist_ok=True)
    cmd = [pontoon, "run", deck, "-o", run_dir, *extra_args]
    res = {"command": shlex.join(cmd), "wall_s": None, "returncode": None, "stderr": "", "error": None}
    log_path = os.path.join(run_dir, "pontoon.log")
    t0 = time.monotonic()
    try:
        with open(log_path, "w") as out:
            proc = subprocess.run(cmd, stdout=out, stderr=subprocess.PIPE, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        res["wall_s"] = time.monotonic() - t0
        res["error"] = "solver timed out after %.0f s (--timeout)" % timeout
        return res
    except OSError as e:
        res["error"] = "cannot start %s: %s" % (pontoon, e)
        return res
    res["wall_s"] = time.monotonic() - t0
    res["returncode"] = proc.returncode
    res["stderr"] = proc.stderr or ""
    with open(log_path, "a") as out:
        out.write(res["stderr"])
    if proc.returncode == 0:
        return res
    if proc.returncode < 0:
        try:
            name = signal.Signals(-proc.returncode).name
        except ValueError:
            name = "signal %d" % -proc.returncode
        what = "solver killed by %s" % name
    else:
        what = "solver exit %d" % proc.returncode
    if tail(res["stderr"]):
        res["error"] = "%s: %s" % (what, tail(res["stderr"]))
    else:
        try:
            with open(log_path) as fh:
                last = tail(fh.read()[-2000:])
        except OSError:
            last = ""
        res["error"] = "%s; last output: %s" % (what, last or "none")
    return res
