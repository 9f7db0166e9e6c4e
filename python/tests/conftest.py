"""The fdcmac package's tests: `/usr/bin/python3 -m pytest python/tests` (scripts/test runs them).
They read the stored results (results/) and tests/data of this source tree; the run() tests call
the built program (build/app/fdcmac or FDCMAC_BIN) and are skipped with a reason without it."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "python"))
os.environ.setdefault("MPLBACKEND", "Agg")
