"""Shared by the fdcmac figure scripts: reading run directories and sweeps (docs/outputs.md,
docs/sweeps.md), labels with units, styling, and writing each figure as PNG and PDF.

Run the scripts with scripts/python, which finds a python3 that has matplotlib and numpy.
"""

import argparse
import collections
import csv
import json
import math
import os
import sys
import textwrap

try:
    import matplotlib

    matplotlib.use("Agg")  # headless: files only, no display needed
    import matplotlib.pyplot as plt
    import numpy as np
    import yaml
except ImportError as e:
    sys.exit(f"{os.path.basename(sys.argv[0])}: {e}: needs python3-matplotlib, python3-numpy and python3-yaml "
             "(scripts/setup installs them); run the scripts with scripts/python")

plt.rcParams.update({
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "lines.linewidth": 1.2,
})


class DataError(Exception):
    """A missing or malformed input: reported as one line, exit status 1."""


# ---- reading ------------------------------------------------------------------------------------

def read_csv(path):
    """A CSV file (RFC 4180, as fdcmac writes it) as (header, rows): lists of cell texts, every
    row as long as the header. The one CSV reader of the scripts."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f, strict=True))
    except OSError as e:
        raise DataError(f"{path}: {e.strerror}") from None
    except csv.Error as e:
        raise DataError(f"{path}: not CSV: {e}") from None
    if not rows:
        raise DataError(f"{path}: empty file (expected a header line)")
    header, body = rows[0], rows[1:]
    if any(len(r) != len(header) for r in body):
        raise DataError(f"{path}: rows of different lengths (expected {len(header)} cells)")
    return header, body


def read_dicts(path):
    """read_csv's rows as dicts {column: cell text}."""
    header, body = read_csv(path)
    return [dict(zip(header, r)) for r in body]


class Table:
    """A CSV file with one header line, as columns: a column whose non-empty cells all parse as
    numbers is a float array (an empty cell is nan), any other column an array of strings."""

    def __init__(self, columns, path):
        self.columns = columns
        self.path = path

    @classmethod
    def read(cls, path):
        header, body = read_csv(path)
        cells = list(zip(*body)) if body else [()] * len(header)
        return cls({name: _column(c) for name, c in zip(header, cells)}, path)

    def __len__(self):
        return len(next(iter(self.columns.values()), []))

    def __contains__(self, name):
        return name in self.columns

    def __getitem__(self, name):
        if name not in self.columns:
            raise DataError(f"{self.path}: no column '{name}' (columns: {', '.join(self.columns)})")
        return self.columns[name]

    def where(self, mask):
        """The rows where mask is true."""
        return Table({k: v[mask] for k, v in self.columns.items()}, self.path)


def _column(cells):
    try:
        return np.array(cells, dtype=float)
    except ValueError:
        pass
    try:
        return np.array([float(c) if c != "" else math.nan for c in cells], dtype=float)
    except ValueError:
        return np.array(cells, dtype=object)


# All scalars as text, exactly as written (0.50 stays '0.50'): labels show the config's own text.
_YAML_TEXT_LOADER = getattr(yaml, "CBaseLoader", yaml.BaseLoader)


def read_config(path):
    """The keys of a resolved config.yaml, flattened, as text: {'controller.gain': '0.5',
    'controller.cmac_f.e_modification': '0.1', 'task.center': '[0, 1.2]'}. Read with a YAML parser
    (python3-yaml), every scalar as written; a sequence as its flow text, a mapping as its keys."""
    try:
        with open(path) as f:
            doc = yaml.load(f, Loader=_YAML_TEXT_LOADER)
    except OSError as e:
        raise DataError(f"{path}: {e.strerror}") from None
    except yaml.YAMLError as e:
        raise DataError(f"{path}: not YAML: {e}") from None
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise DataError(f"{path}: not a config (expected a mapping of keys at the top level)")
    keys = {}

    def flow(value):
        if isinstance(value, list):
            return "[" + ", ".join(flow(v) for v in value) + "]"
        if isinstance(value, dict):
            return "{" + ", ".join(f"{k}: {flow(v)}" for k, v in value.items()) + "}"
        return value

    def flatten(prefix, mapping):
        for key, value in mapping.items():
            if isinstance(value, dict):
                flatten(f"{prefix}{key}.", value)
            elif value != "":
                keys[f"{prefix}{key}"] = flow(value)

    flatten("", doc)
    return keys


# The swept keys a run's label names through its config (Run.label).
LABELLED_KEYS = {"controller.type", "controller.method", "controller.gain", "controller.model",
                 "controller.cmac_m.e_modification", "controller.cmac_f.e_modification",
                "controller.cmac_m.deadzone", "controller.cmac_f.deadzone"}
# The one table of controller names: in figure labels ('computed torque (real model), gain 5'),
# in report tables (docs/BEYOND.md: 'computed torque (nominal), gain 5'), and whether
# controller.gain is theirs. forward_cmac is named by its method (Run.label, variant_name).
ControllerName = collections.namedtuple("ControllerName", "plot report uses_gain")
CONTROLLER_NAMES = {
    "computed_torque": ControllerName("computed torque", "computed torque (nominal)", True),
    "adaptive_ct": ControllerName("adaptive CT", "adaptive computed torque", True),
    "slotine_li": ControllerName("Slotine–Li", "Slotine–Li (adaptive)", False),
    "pd": ControllerName("PD", "PD", False),
}


class Run:
    """One run directory: iterations.csv, trace.csv, config.yaml, summary.json."""

    def __init__(self, path):
        self.path = path
        if not os.path.isfile(os.path.join(path, "iterations.csv")):
            raise DataError(f"{path}: not a run directory (no iterations.csv; see docs/outputs.md)")
        summary = os.path.join(path, "summary.json")
        self.summary = json.load(open(summary)) if os.path.isfile(summary) else {}
        config = os.path.join(path, "config.yaml")
        self.config = read_config(config) if os.path.isfile(config) else {}
        self.name = self.summary.get("name") or os.path.basename(os.path.normpath(path))
        self.swept = {}  # {key path: value text} for a run of a sweep (Sweep.runs)
        self._iterations = self._trace = None

    @property
    def iterations(self):
        if self._iterations is None:
            self._iterations = Table.read(os.path.join(self.path, "iterations.csv"))
        return self._iterations

    @property
    def trace(self):
        if self._trace is None:
            path = os.path.join(self.path, "trace.csv")
            if not os.path.isfile(path):
                raise DataError(f"{self.path}: no trace.csv (set output.trace_iterations)")
            self._trace = Table.read(path)
        return self._trace

    def label(self, skip=()):
        """'FD-CMAC method 3, gain 0.5' or 'computed torque (real model), gain 5', then the swept
        values (of a run of a sweep) that this does not name, except the keys in skip."""
        c = self.config
        kind = c.get("controller.type")
        uses_gain = kind == "forward_cmac"
        if kind == "forward_cmac":
            parts = [f"FD-CMAC method {c.get('controller.method', '?')}"]
            if c.get("controller.cmac_f_prior") == "model":
                parts[-1] += " with C_F on the model"
            for net in ("m", "f"):
                for key, text in (("e_modification", "e-mod"), ("deadzone", "deadzone")):
                    if f"controller.cmac_{net}.{key}" in c:
                        parts[-1] += f" + {text} on C_{net.upper()} ({c[f'controller.cmac_{net}.{key}']})"
        elif kind in CONTROLLER_NAMES:
            name, _, uses_gain = CONTROLLER_NAMES[kind]
            parts = [f"{name} ({c.get('controller.model', '?')} model)"]
        else:
            parts = [] if self.swept else [self.name]
        if uses_gain and "controller.gain" in c and parts:
            parts[-1] += f", gain {c['controller.gain']}"
        named = LABELLED_KEYS if c else set()
        parts += [f"{k.split('.')[-1]}={v}" for k, v in self.swept.items()
                  if k not in named and k not in skip]
        text = ", ".join(parts)
        if self.summary.get("status", "ok") != "ok":
            text += f" [{self.summary['status']}]"
        return text

    def require_cmac(self, what):
        """Raises unless the trace has the forward_cmac columns; what: the figure needing them."""
        if "cmac_minv_11_per_kg_m2" not in self.trace:
            raise DataError(f"{self.path}: {what} need a forward_cmac run's trace.csv "
                            f"(this run: {self.label()})")

    def laps(self, wanted):
        """[(lap, rows of trace.csv for that lap with column 'lap_time_s')] for the wanted laps of
        those traced; a negative number counts from the last traced lap (-1 = last). A lap
        wanted twice appears once."""
        trace = self.trace
        traced = sorted({int(k) for k in trace["iteration"]})
        if not traced:
            raise DataError(f"{trace.path}: no rows")
        chosen = []
        for w in wanted:
            lap = traced[w] if -len(traced) <= w < 0 else w
            if lap not in traced:
                raise DataError(f"{trace.path}: lap {w} not traced (traced: {traced})")
            if lap not in chosen:
                chosen.append(lap)
        result = []
        for lap in chosen:
            rows = trace.where(trace["iteration"] == lap)
            rows.columns["lap_time_s"] = rows["t_s"] - rows["t_s"].min()
            result.append((lap, rows))
        return result


class Sweep:
    """A sweep directory: sweep.csv (one row per run, the swept keys first) and the run dirs."""

    def __init__(self, path):
        if os.path.basename(path) == "sweep.csv":
            path = os.path.dirname(path) or "."
        self.path = path
        self.table = Table.read(os.path.join(self.path, "sweep.csv"))
        header = list(self.table.columns)
        if "status" not in header or "run_dir" not in header:
            raise DataError(f"{self.table.path}: not a sweep.csv (no status or run_dir column)")
        self.keys = header[: header.index("status")]
        self._runs = None

    def select(self, **values):
        """The one run whose swept values are these: select(**{"controller.gain": "5"})."""
        rows = [i for i in range(len(self.table))
                if all(cell_matches(self.table[k][i], v) for k, v in values.items())]
        if len(rows) != 1:
            raise DataError(f"{self.table.path}: {len(rows)} runs with {values} (expected one)")
        return self.runs()[rows[0]]

    def runs(self):
        """The runs in sweep order, each knowing its swept values (run.swept)."""
        if self._runs is None:
            self._runs = [self.run(i) for i in range(len(self.table))]
        return self._runs

    def run(self, row):
        run = Run(os.path.join(self.path, self.table["run_dir"][row]))
        run.swept = {k: cell_text(self.table[k][row]) for k in self.keys}
        return run


def cell_text(value):
    """A sweep.csv cell as its canonical text: numbers in shortest form without a '.0' (0.5, 5,
    1.25, as the run ids write them), other cells as they are."""
    if isinstance(value, float):
        text = repr(float(value))
        return text[:-2] if text.endswith(".0") else text
    return str(value)


def cell_matches(value, wanted):
    """Whether a sweep.csv cell is the value wanted (numbers compare as numbers: 0.50 = 0.5)."""
    if isinstance(value, float):
        try:
            return value == float(wanted)
        except ValueError:
            return False
    return str(value) == str(wanted)


def is_sweep(path):
    return os.path.isfile(os.path.join(path, "sweep.csv")) or os.path.basename(path) == "sweep.csv"


def load_runs(paths):
    """Run directories, a sweep directory standing for its runs in sweep order."""
    runs = []
    for p in paths:
        runs.extend(Sweep(p).runs() if is_sweep(p) else [Run(p)])
    return runs


# ---- labels -------------------------------------------------------------------------------------

COLUMN_LABELS = {
    "rms_q_err_1_rad": "RMS angle error, joint 1 (rad)",
    "rms_q_err_2_rad": "RMS angle error, joint 2 (rad)",
    "rms_dq_err_1_rad_s": "RMS angular velocity error, joint 1 (rad/s)",
    "rms_dq_err_2_rad_s": "RMS angular velocity error, joint 2 (rad/s)",
    "rms_tau_1_Nm": "RMS torque, joint 1 (N·m)",
    "rms_tau_2_Nm": "RMS torque, joint 2 (N·m)",
    "max_tau_1_Nm": "max |torque|, joint 1 (N·m)",
    "max_tau_2_Nm": "max |torque|, joint 2 (N·m)",
    "rms_pos_err_m": "RMS end-effector position error (m)",
    "max_pos_err_m": "max end-effector position error (m)",
    "rms_cmac_m_err": r"RMS $\|\hat C_M - M^{-1}\|_F$ (1/(kg·m$^2$))",
    "rms_cmac_f_err": r"RMS $\|\hat C_F - (-M^{-1}V)\|$ (rad/s$^2$)",
    "rms_model_est_err": r"RMS $\|g - M^{-1}\|_F$ (1/(kg·m$^2$))",
    "tau_1_Nm": "torque, joint 1 (N·m)",
    "tau_2_Nm": "torque, joint 2 (N·m)",
    "pos_err_m": "end-effector position error (m)",
    "rms_tau_applied_1_Nm": "RMS applied (saturated) torque, joint 1 (N·m)",
    "rms_tau_applied_2_Nm": "RMS applied (saturated) torque, joint 2 (N·m)",
    "saturated_time_1_s": "time saturated in the lap, joint 1 (s)",
    "saturated_time_2_s": "time saturated in the lap, joint 2 (s)",
    "arm.payload": "payload added to m$_2$ (kg)",
    "plant.friction.coulomb": "Coulomb friction per joint (N·m)",
    "plant.disturbance.std": "disturbance standard deviation per joint (N·m)",
    "plant.torque_limit": "torque limit per joint (N·m)",
    "plant.payload_schedule.mass": "payload carried from 1/4 to 3/4 of the lap (kg)",
    "plant.gravity": "gravity (m/s$^2$)",
    "plant.sensor_noise.dq_std": "velocity sensor noise, standard deviation (rad/s)",
    "controller.gain": "feedback gain",
    "iteration": "iteration",
}

_UNIT_SUFFIXES = [("_per_kg_m2", "1/(kg·m$^2$)"), ("_rad_s2", "rad/s$^2$"), ("_rad_s", "rad/s"),
                  ("_rad", "rad"), ("_Nm", "N·m"), ("_m", "m"), ("_s", "s")]


# ---- replicates (issue 14: sweep: {seed: {count: N}}) -------------------------------------------

SEED_KEYS = ("replicate", "seed")  # swept keys that make replicates, not settings


def _betacf(a, b, x):
    """Continued fraction of the regularised incomplete beta function (Numerical Recipes 6.4)."""
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        for aa in (m * (b - m) * x / ((qam + m2) * (a + m2)), -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))):
            d = 1.0 + aa * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + aa / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
            if aa == 0:
                break
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def t_cdf(t, dof):
    """P(T <= t) for Student's t with dof degrees of freedom: 1 - I_x(dof/2, 1/2)/2, x = dof/(dof + t²)."""
    x = dof / (dof + t * t)
    a, b = dof / 2.0, 0.5
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x))
    ibeta = front * _betacf(a, b, x) / a if x < (a + 1.0) / (a + b + 2.0) else 1.0 - front * _betacf(b, a, 1.0 - x) / b
    return 1.0 - 0.5 * ibeta if t >= 0 else 0.5 * ibeta


def t_quantile(p, dof):
    """The p quantile (p in (0.5, 1)) of Student's t, by bisection of t_cdf (the same numbers as
    fdcmac's Boost.Math quantile to 1e-9 relative: tests/plot_scripts_test.cpp)."""
    lo, hi = 0.0, 1.0
    while t_cdf(hi, dof) < p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_cdf(mid, dof) < p else (lo, mid)
    return 0.5 * (lo + hi)


def _mean_sd(v):
    """Mean and sample std shifted by the first value (as fdcmac's sample_statistics): equal
    values give exactly their value and a std of exactly 0."""
    d = v - v[0]
    return float(v[0] + d.mean()), (float(d.std(ddof=1)) if len(v) >= 2 else math.nan)


def mean_ci(values, level=0.95):
    """(mean, half-width of the Student t confidence interval of the mean) of the finite values;
    half-width nan for fewer than two."""
    v = np.asarray([x for x in values if math.isfinite(x)], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan
    mean, sd = _mean_sd(v)
    if len(v) < 2:
        return mean, math.nan
    return mean, t_quantile(0.5 + level / 2, len(v) - 1) * sd / math.sqrt(len(v))


def paired_t(a, b):
    """Paired t test of a − b over replicates (pairs with a non-finite member left out):
    (n, mean difference, its 95 % CI half-width, two-sided p)."""
    d = np.asarray([x - y for x, y in zip(a, b) if math.isfinite(x) and math.isfinite(y)], dtype=float)
    n = len(d)
    if n < 2:
        return n, (float(d.mean()) if n else math.nan), math.nan, math.nan
    mean, sd = _mean_sd(d)
    half = t_quantile(0.975, n - 1) * sd / math.sqrt(n)
    if sd == 0:
        return n, mean, half, (1.0 if mean == 0 else 0.0)
    t = mean / (sd / math.sqrt(n))
    return n, mean, half, 2.0 * (1.0 - t_cdf(abs(t), n - 1))


def replicate_sets(runs):
    """Runs of a sweep grouped by their label without the replicate keys, in order of first
    appearance: [(label, [runs])]."""
    groups = {}
    for run in runs:
        groups.setdefault(run.label(skip=SEED_KEYS), []).append(run)
    return list(groups.items())


def band(ax, x, arrays, colour, label, **line):
    """The mean of arrays (one per replicate, equal length) against x with its 95 % confidence
    band (Student t, pointwise) shaded."""
    a = np.asarray(arrays, dtype=float)
    mean = a.mean(axis=0)
    if len(a) >= 2:
        half = t_quantile(0.975, len(a) - 1) * a.std(axis=0, ddof=1) / math.sqrt(len(a))
        ax.fill_between(x, mean - half, mean + half, color=colour, alpha=0.2, linewidth=0)
    ax.plot(x, mean, color=colour, label=f"{label} (mean of {len(a)}, 95 % CI)", **line)
    return mean


def column_label(name, note=""):
    """An axis label with the unit, from the table above or the column's unit suffix; note goes
    before the unit ('max position error, final iteration (m)')."""
    label = COLUMN_LABELS.get(name)
    if label is None:
        label = name
        for suffix, unit in _UNIT_SUFFIXES:
            if name.endswith(suffix):
                label = f"{name[: -len(suffix)].replace('_', ' ')} ({unit})"
                break
    if note:
        head, sep, unit = label.rpartition(" (")
        label = f"{head}, {note} ({unit}" if sep else f"{label}, {note}"
    return label


def ordinal(n):
    return f"{n}{'th' if 10 <= n % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(n % 10, 'th')}"


# ---- figures ------------------------------------------------------------------------------------

LINE_STYLES = ["-", "--", ":", "-."]
MARKERS = ["o", "s", "^", "v", "D", "x"]


def color(i):
    return f"C{i % 10}"


def figure(nrows, ncols, title, panel_size=(4.6, 2.5), **subplots):
    """A figure of nrows x ncols panels (axes always a 2-D array) with the title wrapped on top;
    subplots: more plt.subplots arguments (sharey=...)."""
    size = (panel_size[0] * ncols, panel_size[1] * nrows + 0.6)
    fig, axes = plt.subplots(nrows, ncols, squeeze=False, constrained_layout=True, figsize=size,
                             **subplots)
    width = 110 if ncols > 1 else 70
    fig.suptitle("\n".join(textwrap.fill(line, width) for line in title.split("\n")), fontsize=10)
    return fig, axes


def lap_figure(nrows, laps, title, panel_size=(4.6, 2.5), **subplots):
    """One column per lap, titled with the lap number, x = time within the lap (shared down a
    column)."""
    fig, axes = figure(nrows, len(laps), title, panel_size, sharex="col", **subplots)
    for col, lap in enumerate(laps):
        axes[0][col].set_title(f"iteration {lap}")
        axes[-1][col].set_xlabel("time within the iteration (s)")
    return fig, axes


def set_scale(ax, arrays, yscale="auto"):
    """yscale 'log', 'linear', or 'auto': log when the values are all >= 0 and their positive part
    spans more than a factor 30 (1st to 99th percentile); for a time trace (>= 200 values) the
    bottom then leaves out the tail of near-zero samples (e.g. the zero error at t = 0)."""
    v = np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in arrays] or [np.zeros(0)])
    v = v[np.isfinite(v)]
    pos = v[v > 0]
    if yscale == "auto":
        spread = len(pos) and (v >= 0).all() and np.percentile(pos, 99) > 30 * np.percentile(pos, 1)
        yscale = "log" if spread else "linear"
    if yscale == "log" and len(pos):
        ax.set_yscale("log")
        bottom = np.percentile(pos, 0.5) if len(pos) >= 200 else pos.min()
        ax.set_ylim(bottom=bottom / 2, top=pos.max() * 2)
    return yscale


def save(fig, out, quiet=False):
    """Writes out as PNG and PDF (out with either extension, or none), prints both paths unless
    quiet; returns them."""
    base, ext = os.path.splitext(out)
    if ext.lower() not in (".png", ".pdf"):
        base = out
    os.makedirs(os.path.dirname(base) or ".", exist_ok=True)
    paths = [base + ".png", base + ".pdf"]
    fig.savefig(paths[0], dpi=110)
    fig.set_layout_engine("none")  # keep the layout just computed: the PDF needs no second pass
    fig.savefig(paths[1])
    plt.close(fig)
    if not quiet:
        print("\n".join(paths))
    return paths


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
                   help="y axis scale; auto = log when the values (all >= 0) span more than "
                        "a factor 30 "
                        f"(default: {yscale})")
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
