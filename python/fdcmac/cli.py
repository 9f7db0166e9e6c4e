"""Running fdcmac from Python: fdcmac.run(config, overrides=..., out=...) calls the program
(build/app/fdcmac of this source tree, or the one FDCMAC_BIN names) and loads what it wrote."""

import os
import subprocess
import tempfile

import yaml

from .results import DataError, load

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def program():
    """The fdcmac program: $FDCMAC_BIN, else build/app/fdcmac of this source tree."""
    path = os.environ.get("FDCMAC_BIN") or os.path.join(_ROOT, "build", "app", "fdcmac")
    if not os.access(path, os.X_OK):
        raise DataError(f"{path}: no fdcmac program there (build it with scripts/setup, "
                        "or set FDCMAC_BIN)")
    return path


def run(config, overrides=None, out=None, jobs=None, keys=()):
    """Runs one config (a dict as the YAML file would hold it, or a file's path) with overrides
    ({'controller.gain': 5} or ['controller.gain=5'], each as `--set`), into out (default: a new
    temporary directory), and returns the loaded run or sweep (load(), with keys as there).
    A refused config raises DataError with the program's message."""
    out = out or tempfile.mkdtemp(prefix="fdcmac-")
    os.makedirs(out, exist_ok=True)
    if isinstance(config, dict):
        fd, path = tempfile.mkstemp(suffix=".yaml", prefix="config-", dir=out)
        with os.fdopen(fd, "w") as f:
            yaml.safe_dump(config, f, sort_keys=False)
        name = config.get("name") or os.path.splitext(os.path.basename(path))[0]
    else:
        path = os.fspath(config)
        name = None
    sets = overrides.items() if isinstance(overrides, dict) else [tuple(o.split("=", 1)) for o in overrides or []]
    args = [program(), "run", path, "--out", out, "--quiet"]
    for key, value in sets:
        args += ["--set", f"{key}={_flow(value)}"]
    if jobs:
        args += ["-j", str(jobs)]
    done = subprocess.run(args, capture_output=True, text=True)
    if isinstance(config, dict):
        os.remove(path)
    if done.returncode != 0:
        raise DataError(f"fdcmac run {path}: exit {done.returncode}: {done.stderr.strip()}")
    if name is None:
        with open(path) as f:
            doc = yaml.safe_load(f) or {}
        names = dict(s for s in sets if len(s) == 2)
        name = names.get("name") or doc.get("name") or os.path.splitext(os.path.basename(path))[0]
    return load(os.path.join(out, str(name)), keys)


def _flow(value):
    """A Python value as the YAML flow text --set takes: [0, 1.2], {a: 1}, true."""
    if isinstance(value, str):
        return value
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()
