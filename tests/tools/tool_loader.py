#!/usr/bin/python3
"""Calling a tool script's main() inside a test process (shared by the tool tests)."""

import contextlib
import importlib.machinery
import importlib.util
import io


def load_tool(path, name):
    """A tool script as a module, to call its main() in this process."""
    loader = importlib.machinery.SourceFileLoader(name, path)
    spec = importlib.util.spec_from_loader(name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def run_main(module, args):
    """(exit status, stdout, stderr) of module.main(args)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            status = module.main(args)
        except SystemExit as exc:
            status = exc.code
    return status, out.getvalue(), err.getvalue()
