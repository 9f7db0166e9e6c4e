"""fdcmac's results in Python: load a results tree into pandas DataFrames, run a config, and the
statistics, labels and visual language the project's figures and reports share.

    import sys; sys.path.insert(0, "FDCMAC_SOURCE/python")   # once, in a notebook
    import fdcmac
    res = fdcmac.load("results/thesis/ch6_payload")          # .iterations .traces .summaries .sweeps
    run = fdcmac.run({"name": "k5", "iterations": 3}, overrides={"controller.gain": 5})

Modules: results (reading), cli (running), stats (t intervals and tests), labels (words and
units), style (the figures' visual language), figcheck (the figure check).
"""

from .results import DataError, Results, Run, Sweep, cell_matches, cell_text, is_sweep, load, load_runs, read_config, read_csv  # noqa: F401
from .cli import run  # noqa: F401
from . import plotcli  # noqa: F401

__all__ = ["DataError", "Results", "Run", "Sweep", "load", "load_runs", "read_config", "read_csv", "run",
           "cell_text", "cell_matches", "is_sweep"]
