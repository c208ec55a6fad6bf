"""run_trial, run_sweep, model and configs give what the CLI gives."""
import json

import numpy as np
import pytest

import limbmpc
from conftest import SHORT, cli, short_yaml


def test_run_trial_writes_the_same_files_as_limbmpc_trial(tmp_path):
    config = short_yaml(tmp_path)
    cli("trial", "--config", config, "--out", tmp_path / "cli", check=False)
    r = limbmpc.run_trial(limbmpc.load_config(config), out=tmp_path / "py")
    assert (tmp_path / "py" / "steps.csv").read_bytes() == (tmp_path / "cli" / "steps.csv").read_bytes()
    assert (tmp_path / "py" / "trial.yaml").read_bytes() == (tmp_path / "cli" / "trial.yaml").read_bytes()
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    py_summary = json.loads((tmp_path / "py" / "summary.json").read_text())
    cli_summary["id"] = py_summary["id"] = ""  # the folders' names
    assert json.dumps(py_summary) == json.dumps(cli_summary)
    # The result in memory is the files.
    assert json.dumps(r.summary, sort_keys=True) == json.dumps(
        json.loads((tmp_path / "py" / "summary.json").read_text()), sort_keys=True)
    assert r.steps_csv == (tmp_path / "py" / "steps.csv").read_text()
    assert r.success == r.summary["success"] and r.success, r.failure
    header = r.steps_csv.splitlines()[0].split(",")
    assert list(r.steps) == header
    rows = len(r.steps_csv.splitlines()) - 1
    assert all(len(v) == rows for v in r.steps.values())
    assert r.steps["time"].dtype == np.float64 and np.all(np.diff(r.steps["time"]) > 0)
    assert set(r.steps["phase"]) <= {"lift", "hold_goal", "lower", "hold_start"}


def test_run_trial_without_a_folder_is_the_same_trial(tmp_path):
    a = limbmpc.run_trial(limbmpc.load_config(None, set=SHORT))
    b = limbmpc.run_trial(limbmpc.load_config(short_yaml(tmp_path)), out=tmp_path / "b")
    assert a.steps_csv == b.steps_csv


def test_run_sweep_writes_the_same_summary_as_limbmpc_run(tmp_path):
    cli("run", "configs/smoke_sweep.yaml", "--jobs", "2", "--out", tmp_path / "cli")
    table = limbmpc.run_sweep("configs/smoke_sweep.yaml", out=tmp_path / "py", jobs=2)
    assert (tmp_path / "py" / "summary.csv").read_bytes() == (tmp_path / "cli" / "summary.csv").read_bytes()
    assert table.attrs["exit_code"] == 0
    assert len(table) == 4 and list(table["id"]) == ["up-k1000", "up-k2000", "bend-k1000", "bend-k2000"]
    # resume keeps every finished trial
    again = limbmpc.run_sweep("configs/smoke_sweep.yaml", out=tmp_path / "py", jobs=2, resume=True)
    assert again.equals(table)


def test_model_is_what_limbmpc_model_prints():
    printed = json.loads(cli("model", "--q", "0.2,-0.1").stdout)
    m = limbmpc.model(None, q=[0.2, -0.1])
    for key in ("g", "J", "dq_dxeq", "df_dxeq", "x", "normals"):
        assert isinstance(m[key], np.ndarray)
        np.testing.assert_array_equal(m[key], np.array(printed[key]))
    assert m["J"].shape == (4, 2) and m["dq_dxeq"].shape == (2, 4)
    assert m["condition_number"] == printed["condition_number"]


def test_with_and_set_layer_as_the_cli_does(tmp_path):
    layer = tmp_path / "layer.yaml"
    layer.write_text("protocol:\n  hold_time: 3.0\ncontroller:\n  rate_hz: 6.0\n")
    cfg = limbmpc.load_config(None, with_=[layer], set={"protocol.hold_time": 2.5})
    d = cfg.to_dict()
    assert d["protocol"]["hold_time"] == 2.5  # --set after --with
    assert d["controller"]["rate_hz"] == 6.0
    # The same resolved config as `limbmpc trial --with --set` writes (trial.yaml).
    cli("trial", "--with", layer, "--set", "protocol.hold_time=2.5", "--set", "protocol.goal=[0.25,-0.05]",
        "--set", "protocol.settle_time=0.5", "--out", tmp_path / "cli", check=False)
    cfg.set("protocol.goal", [0.25, -0.05]).set("protocol.settle_time", 0.5)
    assert cfg.yaml() == (tmp_path / "cli" / "trial.yaml").read_text()


def test_set_validates_as_the_cli_does():
    cfg = limbmpc.load_config(None)
    cfg.set("paddles[0].stiffness", 500)
    assert cfg.to_dict()["paddles"][0]["stiffness"] == 500
    with pytest.raises(limbmpc.ConfigError) as e:
        cfg.set("paddles[0].stiffness", -1)
    assert "paddles[0].stiffness" in str(e.value)
    assert cfg.to_dict()["paddles"][0]["stiffness"] == 500  # unchanged by the refused value
    assert "paddles[0].stiffness=500" in cfg.overrides
