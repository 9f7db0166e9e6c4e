"""The command line shared by the figure scripts (scripts/plot/*.py): the input directories,
--out, --title, --yscale, --laps, and one line on stderr with exit status 1 for bad input."""

import argparse
import os
import sys

from .results import DataError


def parser(description, inputs_help, default_out, many=False, yscale="auto"):
    """An argument parser with the input directory (or several: many) and the common --out,
    --title and --yscale (default: yscale) options."""
    p = argparse.ArgumentParser(description=description,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    if many:
        p.add_argument("inputs", nargs="+", metavar="DIR", help=inputs_help)
    else:
        p.add_argument("input", metavar="DIR", help=inputs_help)
    p.add_argument("--out", help="output file; both .png and .pdf are written "
                                 f"(default: {default_out})")
    p.add_argument("--title", help="figure title")
    p.add_argument("--yscale", choices=["auto", "log", "linear"], default=yscale,
                   help="y axis scale of every panel; auto = log when the values (all >= 0) span "
                        f"more than a factor 30 (default: {yscale})")
    return p


def add_laps_arg(p, default):
    p.add_argument("--laps", type=int, nargs="+", default=default, metavar="K",
                   help="traced laps to show, one panel column each; negative counts from the last "
                        f"traced lap, -1 = last (default: {' '.join(map(str, default))})")


def run_main(main):
    """Calls main(), turning a DataError into one line on stderr and exit status 1."""
    try:
        main()
    except DataError as e:
        sys.exit(f"{os.path.basename(sys.argv[0])}: error: {e}")
