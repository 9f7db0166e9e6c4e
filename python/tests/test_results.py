import csv
import math
import os
import shutil

import numpy as np
import pytest

import fdcmac
from conftest import ROOT

THESIS = os.path.join(ROOT, "results", "thesis")


def cells(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.mark.parametrize("rel", ["method3/iterations.csv", "method3/trace.csv", "ch6_payload/sweep.csv",
                                 "ch6_compare/sweep.csv"])
def test_loaded_values_are_the_csv_bit_for_bit(rel):
    """Every numeric cell is the double the text names (Python's float() rounds correctly),
    compared bit for bit; empty cells are NaN; text cells are the text."""
    path = os.path.join(THESIS, rel)
    df = fdcmac.read_csv(path)
    header, body = cells(path)
    assert list(df.columns) == header and len(df) == len(body)
    checked = 0
    for j, name in enumerate(header):
        col = df[name].to_numpy()
        for i, row in enumerate(body):
            text = row[j]
            if df[name].dtype == object:
                assert col[i] == text
                continue
            if text == "":
                assert math.isnan(col[i])
                continue
            want = np.float64(float(text))
            assert np.float64(col[i]).tobytes() == want.tobytes(), (name, i, text, repr(col[i]))
            checked += 1
    assert checked > 40


def test_the_same_values_as_pandas_round_trip_parsing():
    import pandas as pd
    path = os.path.join(THESIS, "method3", "trace.csv")
    a = pd.read_csv(path, float_precision="round_trip").to_numpy()
    assert a.tobytes() == fdcmac.read_csv(path).to_numpy(dtype=a.dtype).tobytes()


def test_default_pandas_parsing_would_not_be_exact():
    """The reason for round-trip parsing: pandas' default float parser misreads some cells."""
    import pandas as pd
    path = os.path.join(THESIS, "method3", "trace.csv")
    assert not (pd.read_csv(path).to_numpy() == fdcmac.read_csv(path).to_numpy()).all()


def test_load_a_sweep_has_the_swept_keys_as_columns():
    res = fdcmac.load(os.path.join(THESIS, "ch6_payload"), keys=["controller.model", "arm.m2"])
    header, body = cells(os.path.join(THESIS, "ch6_payload", "sweep.csv"))
    assert len(res.runs) == len(body)
    it = res.iterations
    assert list(it.columns[:7]) == ["run", "sweep", "arm.payload", "controller.gain", "controller.type",
                                    "controller.model", "arm.m2"]
    # one row per lap of every run, the swept values as sweep.csv has them
    row = body[5]
    run_dir = row[header.index("run_dir")]
    laps = it[it["run"] == run_dir]
    assert len(laps) == 50 and (laps["iteration"].to_numpy() == np.arange(1, 51)).all()
    assert (laps["arm.payload"] == float(row[0])).all() and (laps["controller.type"] == row[2]).all()
    assert (laps["arm.m2"] == 0.6).all()
    # the last lap is the row of sweep.csv, bit for bit
    last = laps.iloc[-1]
    assert np.float64(last["max_pos_err_m"]).tobytes() == np.float64(float(row[header.index("max_pos_err_m")])).tobytes()
    s = res.summaries
    assert len(s) == len(body) and set(s["status"]) <= {"ok", "diverged"}
    assert res.sweeps[""]["run_dir"].tolist() == [r[header.index("run_dir")] for r in body]


def test_load_a_tree_and_a_run():
    res = fdcmac.load(THESIS)
    assert {"ch6_compare", "ch6_payload"} <= set(res.sweeps)
    one = fdcmac.load(os.path.join(THESIS, "method1"))
    assert len(one.runs) == 1 and len(one.iterations) == 50 and one.iterations["sweep"].eq("").all()
    tr = one.traces
    assert {"run", "t_s", "pos_err_m"} <= set(tr.columns) and len(tr) > 1000


def test_bad_inputs_name_the_file(tmp_path):
    with pytest.raises(fdcmac.DataError, match="not a run directory"):
        fdcmac.Run(str(tmp_path))
    with pytest.raises(fdcmac.DataError, match="no run directories"):
        fdcmac.load(str(tmp_path))
    (tmp_path / "empty.csv").write_text("")
    with pytest.raises(fdcmac.DataError, match="empty.csv: empty file"):
        fdcmac.read_csv(str(tmp_path / "empty.csv"))
    run = fdcmac.Run(os.path.join(THESIS, "method1"))
    with pytest.raises(fdcmac.DataError, match="iterations.csv: no column 'nope'"):
        run.iterations["nope"]
    shutil.copytree(run.path, tmp_path / "plain", ignore=shutil.ignore_patterns("trace.csv"))
    with pytest.raises(fdcmac.DataError, match=r"plain: no trace.csv \(set output.trace_iterations, and run without --no-trace\)"):
        fdcmac.Run(str(tmp_path / "plain")).trace


def test_worst_joint_is_the_largest_over_joints():
    from fdcmac.results import column_values
    it = fdcmac.Run(os.path.join(THESIS, "method1")).iterations
    worst = column_values(it, "rms_tau_*_Nm")
    assert (worst == np.maximum(it["rms_tau_1_Nm"], it["rms_tau_2_Nm"])).all()


def _program():
    try:
        return fdcmac.cli.program()
    except fdcmac.DataError as e:
        pytest.skip(str(e))


def test_run_a_config_dict_returns_the_loaded_run(tmp_path):
    _program()
    res = fdcmac.run({"name": "k5", "iterations": 2, "controller": {"type": "computed_torque"}},
                     overrides={"controller.gain": 5}, out=str(tmp_path))
    assert len(res.runs) == 1 and res.runs[0].config["controller.gain"] == "5"
    it = res.iterations
    assert it["iteration"].tolist() == [1, 2]
    # what was loaded is what the program wrote
    header, body = cells(str(tmp_path / "k5" / "iterations.csv"))
    assert np.float64(it["rms_pos_err_m"].iloc[1]).tobytes() == \
        np.float64(float(body[1][header.index("rms_pos_err_m")])).tobytes()
    assert not list(tmp_path.glob("config-*.yaml"))  # the temporary config is removed


def test_run_a_refused_config_raises_with_the_message(tmp_path):
    _program()
    with pytest.raises(fdcmac.DataError, match="controller.gain"):
        fdcmac.run({"name": "bad", "controller": {"gain": -1}}, out=str(tmp_path))
