"""Reading fdcmac results (docs/outputs.md, docs/sweeps.md) into pandas DataFrames: run
directories (iterations.csv, trace.csv, summary.json, config.yaml), sweep directories
(sweep.csv and their runs) and whole trees of them (`load`).

Numbers are read back exactly as written: every float cell is the double whose shortest text is
the cell (pandas' round-trip parser), so a DataFrame equals the CSV bit for bit.
"""

import json
import math
import os

import numpy as np
import pandas as pd
import yaml


class DataError(Exception):
    """A missing or malformed input: the scripts report it as one line, exit status 1."""


class Frame(pd.DataFrame):
    """A DataFrame read from a file: .path names it, and a missing column raises DataError
    naming the file and its columns."""

    _metadata = ["path"]

    @property
    def _constructor(self):
        return Frame

    def __getitem__(self, key):
        if isinstance(key, str) and key not in self.columns:
            raise DataError(f"{getattr(self, 'path', '?')}: no column '{key}' "
                            f"(columns: {', '.join(map(str, self.columns))})")
        return super().__getitem__(key)


def read_csv(path):
    """A CSV file as fdcmac writes it (RFC 4180, one header line) as a Frame: a column of whole
    numbers as int64, of other numbers as float64 (an empty cell NaN), any other column as text
    ('' for an empty cell). Every float is the double nearest the cell's decimal text (Python's
    correctly rounded parsing, what pandas' float_precision='round_trip' gives), so the Frame
    equals the file bit for bit."""
    rows = read_rows_raw(path)
    header, body = rows[0], rows[1:]
    columns = {}
    for k, name in enumerate(header):
        cells = [r[k] for r in body]
        columns[name] = _column(cells)
    frame = Frame(columns, columns=header) if header else Frame()
    frame.path = path
    return frame


def _column(cells):
    if cells and all(c.isdigit() or (c[:1] == "-" and c[1:].isdigit()) for c in cells):
        return np.array([int(c) for c in cells], dtype=np.int64)
    try:
        return np.array([float(c) if c != "" else math.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=object)


def read_rows_raw(path):
    """The header and rows of a CSV file as lists of cell texts, every row as long as the header."""
    import csv
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f, strict=True))
    except FileNotFoundError:
        raise DataError(f"{path}: No such file or directory") from None
    except OSError as e:
        raise DataError(f"{path}: {e.strerror}") from None
    except (csv.Error, UnicodeDecodeError) as e:
        raise DataError(f"{path}: not CSV: {e}") from None
    if not rows:
        raise DataError(f"{path}: empty file (expected a header line)")
    if any(len(r) != len(rows[0]) for r in rows[1:]):
        raise DataError(f"{path}: rows of different lengths (expected {len(rows[0])} cells)")
    return rows


# Every scalar as written (0.50 stays '0.50'): labels show the config's own text.
_YAML_TEXT_LOADER = getattr(yaml, "CBaseLoader", yaml.BaseLoader)


def read_config(path):
    """The keys of a resolved config.yaml, flattened, as text: {'controller.gain': '0.5',
    'task.center': '[0, 1.2]'}: every scalar as written, a sequence as its flow text."""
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


def value_of(text):
    """A config or sweep.csv text as a number where it is one ('0.5' -> 0.5, '3' -> 3), else
    the text."""
    try:
        return int(text)
    except (TypeError, ValueError):
        pass
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


def cell_text(value):
    """A sweep.csv cell as its canonical text: numbers in shortest form without a '.0' (0.5, 5,
    1.25, as the run ids write them), other cells as they are."""
    if isinstance(value, (float, np.floating)):
        text = repr(float(value))
        return text[:-2] if text.endswith(".0") else text
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return str(value)


def cell_matches(value, wanted):
    """Whether a sweep.csv cell is the value wanted (numbers compare as numbers: 0.50 = 0.5)."""
    if isinstance(value, (int, float, np.integer, np.floating)):
        try:
            return float(value) == float(wanted)
        except (TypeError, ValueError):
            return False
    return str(value) == str(wanted)


class Run:
    """One run directory: iterations.csv, trace.csv, config.yaml, summary.json."""

    def __init__(self, path):
        self.path = path
        if not os.path.isfile(os.path.join(path, "iterations.csv")):
            raise DataError(f"{path}: not a run directory (no iterations.csv; see docs/outputs.md)")
        summary = os.path.join(path, "summary.json")
        self.summary = {}
        if os.path.isfile(summary):
            with open(summary) as f:
                self.summary = json.load(f)
        config = os.path.join(path, "config.yaml")
        self.config = read_config(config) if os.path.isfile(config) else {}
        self.name = self.summary.get("name") or os.path.basename(os.path.normpath(path))
        self.swept = {}  # {key path: value text} for a run of a sweep (Sweep.runs)
        self._iterations = self._trace = None

    def __repr__(self):
        return f"Run({self.path!r})"

    @property
    def iterations(self):
        """iterations.csv: one row per lap."""
        if self._iterations is None:
            self._iterations = read_csv(os.path.join(self.path, "iterations.csv"))
        return self._iterations

    @property
    def trace(self):
        """trace.csv: the traced laps' samples."""
        if self._trace is None:
            path = os.path.join(self.path, "trace.csv")
            if not os.path.isfile(path):
                raise DataError(f"{self.path}: no trace.csv (set output.trace_iterations, and run without --no-trace)")
            self._trace = read_csv(path)
        return self._trace

    def has_trace(self):
        return os.path.isfile(os.path.join(self.path, "trace.csv"))

    @property
    def joints(self):
        """The arm's number of joints, from the columns of iterations.csv."""
        return joint_count(self.iterations.columns)

    @property
    def urdf(self):
        """Whether the arm is a described (URDF) arm, whose payload sits at the tool."""
        return "arm.description" in self.config

    def require_cmac(self, what):
        """Raises unless the trace has the forward_cmac columns; what: the figure needing them."""
        from . import labels
        if "cmac_minv_11_per_kg_m2" not in self.trace.columns:
            raise DataError(f"{self.path}: {what} need a forward_cmac run's trace.csv "
                            f"(this run: {labels.run_label(self)})")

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
            rows = trace[(trace["iteration"] == lap).to_numpy()].reset_index(drop=True)
            rows["lap_time_s"] = rows["t_s"] - rows["t_s"].min()
            result.append((lap, rows))
        return result


def joint_count(columns):
    """The number of joints named by per-joint columns (rms_q_err_<j>_rad, tau_<j>_Nm)."""
    n = 0
    for c in columns:
        for head in ("rms_q_err_", "q_err_", "tau_", "q_"):
            if c.startswith(head) and c[len(head):].split("_", 1)[0].isdigit():
                n = max(n, int(c[len(head):].split("_", 1)[0]))
    return n


class Sweep:
    """A sweep directory: sweep.csv (one row per run, the swept keys first) and the run dirs."""

    def __init__(self, path):
        if os.path.basename(path) == "sweep.csv":
            path = os.path.dirname(path) or "."
        self.path = path
        self.table = read_csv(os.path.join(self.path, "sweep.csv"))
        header = list(self.table.columns)
        if "status" not in header or "run_dir" not in header:
            raise DataError(f"{self.table.path}: not a sweep.csv (no status or run_dir column)")
        self.keys = header[: header.index("status")]
        self._runs = None

    def __repr__(self):
        return f"Sweep({self.path!r})"

    @property
    def name(self):
        return os.path.basename(os.path.abspath(self.path))

    def select(self, **values):
        """The one run whose swept values are these: select(**{"controller.gain": "5"})."""
        rows = [i for i in range(len(self.table))
                if all(cell_matches(self.table[k].iloc[i], v) for k, v in values.items())]
        if len(rows) != 1:
            raise DataError(f"{self.table.path}: {len(rows)} runs with {values} (expected one)")
        return self.runs()[rows[0]]

    def runs(self):
        """The runs in sweep order, each knowing its swept values (run.swept)."""
        if self._runs is None:
            runs = [self.run(i) for i in range(len(self.table))]
            self._runs = runs
        return self._runs

    def run(self, row):
        """The run of one row of sweep.csv (read once)."""
        if self._runs is not None:
            return self._runs[row]
        cache = self.__dict__.setdefault("_by_row", {})
        if row not in cache:
            run = Run(os.path.join(self.path, self.table["run_dir"].iloc[row]))
            run.swept = {k: cell_text(self.table[k].iloc[row]) for k in self.keys}
            cache[row] = run
        return cache[row]


def is_sweep(path):
    return os.path.isfile(os.path.join(path, "sweep.csv")) or os.path.basename(path) == "sweep.csv"


def load_runs(paths):
    """Run directories, a sweep directory standing for its runs in sweep order."""
    runs = []
    for p in paths:
        runs.extend(Sweep(p).runs() if is_sweep(p) else [Run(p)])
    return runs


class Results:
    """A results tree as `fdcmac run CONFIGS --out TREE` leaves it (or one run or sweep directory):
    its runs and sweeps, and their files as DataFrames, one row per lap (iterations), per sample
    (traces) or per run (summaries), each with the columns

      run        the run directory, relative to the tree
      sweep      the sweep directory it belongs to (relative), '' for a single run
      <key>...   the swept keys of its sweep (from sweep.csv) and the config keys asked for
                 (load(tree, keys=[...]), from config.yaml), numbers as numbers

    before the file's own columns."""

    def __init__(self, root, keys=()):
        self.root = root
        self.keys = list(keys)
        self.sweeps = {}  # relative path -> sweep.csv as a Frame
        self.runs = []    # Run, in directory order (a sweep's in sweep order)
        self._sweep_of = {}
        self._cache = {}
        if not os.path.isdir(root):
            raise DataError(f"{root}: not a directory")
        self._walk(root)
        if not self.runs:
            raise DataError(f"{root}: no run directories (iterations.csv) in it")

    def _walk(self, path):
        if is_sweep(path):
            sweep = Sweep(path)
            rel = self._rel(path)
            self.sweeps[rel] = sweep.table
            for run in sweep.runs():
                self._sweep_of[id(run)] = rel
                self.runs.append(run)
            return
        if os.path.isfile(os.path.join(path, "iterations.csv")):
            self.runs.append(Run(path))
            return
        for name in sorted(os.listdir(path)):
            sub = os.path.join(path, name)
            if os.path.isdir(sub) and name != "figures":
                self._walk(sub)

    def _rel(self, path):
        rel = os.path.relpath(path, self.root)
        return "" if rel == "." else rel

    def params(self, run):
        """The parameter columns of one run: its swept values and the keys asked for."""
        p = {k: value_of(v) for k, v in run.swept.items()}
        for k in self.keys:
            p[k] = value_of(run.config[k]) if k in run.config else math.nan
        return p

    def run(self, rel):
        """The run at this path relative to the tree."""
        for r in self.runs:
            if self._rel(r.path) == rel:
                return r
        raise DataError(f"{self.root}: no run '{rel}'")

    def _stack(self, what, frame_of):
        if what not in self._cache:
            parts = []
            for r in self.runs:
                df = frame_of(r)
                if df is None:
                    continue
                front = {"run": self._rel(r.path), "sweep": self._sweep_of.get(id(r), "")}
                front.update(self.params(r))
                head = pd.DataFrame({k: [v] * len(df) for k, v in front.items()}, index=df.index)
                parts.append(pd.concat([head, pd.DataFrame(df)], axis=1))
            self._cache[what] = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()
        return self._cache[what]

    @property
    def iterations(self):
        """Every run's iterations.csv, one row per lap."""
        return self._stack("iterations", lambda r: r.iterations)

    @property
    def traces(self):
        """Every traced run's trace.csv, one row per sample (runs without one are left out)."""
        return self._stack("traces", lambda r: r.trace if r.has_trace() else None)

    @property
    def summaries(self):
        """Every run's summary.json, one row per run: name, status, the final iteration's metrics
        (final_iteration.* flattened without the prefix) and the rest of the file's scalars."""
        def one(r):
            flat = {}
            for k, v in r.summary.items():
                if isinstance(v, dict):
                    flat.update({(sk if k == "final_iteration" else f"{k}.{sk}"): sv
                                 for sk, sv in v.items() if not isinstance(sv, (dict, list))})
                elif not isinstance(v, list):
                    flat[k] = v
            return pd.DataFrame([flat])
        return self._stack("summaries", one)

    def __repr__(self):
        return f"Results({self.root!r}: {len(self.runs)} runs, {len(self.sweeps)} sweeps)"


def load(tree, keys=()):
    """The results under tree (a results tree, a sweep directory or one run directory) as a
    Results: .iterations, .traces, .summaries (DataFrames), .sweeps {path: sweep.csv}, .runs.
    keys: config keys (dotted, as in docs/config.md) to add as columns from each run's
    config.yaml, e.g. load(tree, keys=["controller.gain"])."""
    return Results(tree, keys)


def column_values(df, name, joints=None):
    """A column of df; a per-joint name with '*' for the joint ('rms_tau_*_Nm') is the worst
    joint: the largest value over joints 1..joints (default: as many as df has)."""
    if "*" not in name:
        return df[name]
    n = joints or joint_count(df.columns)
    cols = [name.replace("*", str(j)) for j in range(1, n + 1)]
    return pd.DataFrame({c: df[c] for c in cols}).max(axis=1)


def read_rows(path):
    """A CSV file as a list of {column: cell text} (the reports format numbers from the text as
    written)."""
    rows = read_rows_raw(path)
    return [dict(zip(rows[0], r)) for r in rows[1:]]
