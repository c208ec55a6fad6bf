"""Every error path: bad configs raise ConfigError with the CLI's text; a
Python controller that raises or answers wrongly fails its trial, with a
reason naming the controller and the step; nothing crashes."""
import numpy as np
import pytest

import limbmpc
from conftest import SHORT, cli, short_yaml


def cli_error(*args):
    p = cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    return p.stderr.strip().removeprefix("limbmpc: ")


def test_a_bad_file_raises_the_clis_file_line_col_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("protocol:\n  hold_time: 2.0\n  hold_tme: 3\n")
    with pytest.raises(limbmpc.ConfigError) as e:
        limbmpc.load_config(bad)
    assert str(e.value) == cli_error("trial", "--config", bad, "--out", tmp_path / "x")
    assert f"{bad}:3:" in str(e.value) and "hold_tme" in str(e.value)
    assert not (tmp_path / "x").exists()


def test_a_bad_override_raises_the_clis_message(tmp_path):
    with pytest.raises(limbmpc.ConfigError) as e:
        limbmpc.load_config(None, set={"paddles[0].stiffness": -5})
    assert str(e.value) == cli_error("trial", "--set", "paddles[0].stiffness=-5", "--out", tmp_path / "x")


def test_an_unknown_controller_is_refused(tmp_path):
    with pytest.raises(limbmpc.ConfigError) as e:
        limbmpc.load_config(None, set={"controller.type": "no_such_controller"})
    assert "no_such_controller" in str(e.value) and "paper_mpc" in str(e.value)
    cli_text = cli_error("trial", "--set", "controller.type=no_such_controller", "--out", tmp_path / "x")
    # The CLI's text, whose list of controllers also names those this process registered in Python.
    python_only = sorted(set(limbmpc.controller_names()) - set(cli_text.split("one of ")[1].split(" (got")[0].split(", ")))
    expected = cli_text
    if python_only:
        names = ", ".join(sorted(limbmpc.controller_names()))
        expected = cli_text.split("one of ")[0] + "one of " + names + " (got" + cli_text.split(" (got")[1]
    assert str(e.value) == expected


def test_an_out_folder_that_is_a_file_is_refused_before_the_trial(tmp_path):
    (tmp_path / "file").write_text("")
    with pytest.raises(limbmpc.ConfigError) as e:
        limbmpc.run_trial(None, out=tmp_path / "file")
    assert "is a file, not a folder" in str(e.value)


class _Scripted(limbmpc.Controller):
    """Holds still for two steps, then does what `answer` says."""
    diagnostic_names = []
    answer = None

    def __init__(self, context):
        super().__init__(context)
        self.calls = 0

    def step(self, state, dq_des):
        self.calls += 1
        if self.calls <= 2:
            return limbmpc.ControlStep(dx_eq=np.zeros(len(state.force)))
        return type(self).answer(state)


def _run(name, answer):
    cls = type(name, (_Scripted,), {"answer": staticmethod(answer)})
    limbmpc.register_controller(name, "a test controller", cls)
    return limbmpc.run_trial(limbmpc.load_config(None, set=dict(SHORT, **{"controller.type": name})))


def test_a_controller_that_raises_fails_its_trial():
    def boom(state):
        raise ValueError("boom")
    r = _run("raises", boom)
    assert not r.success
    assert r.failure.startswith("controller raises failed at step 3 (t = 0.667 s, lift): ValueError: boom"), r.failure
    assert r.summary["failure"] == r.failure
    assert len(r.steps["time"]) == 2  # the two steps before it


def test_a_wrong_sized_dx_eq_fails_its_trial():
    r = _run("short_dx", lambda state: limbmpc.ControlStep(dx_eq=[0.0, 0.0, 0.0]))
    assert not r.success
    assert r.failure == ("controller short_dx failed at step 3 (t = 0.667 s, lift): dx_eq has 3 values, "
                         "the limb needs 4 (x and z per paddle)"), r.failure


def test_other_wrong_answers_fail_their_trials():
    r = _run("returns_none", lambda state: None)
    assert not r.success and "controller returns_none failed at step 3" in r.failure
    r = _run("bad_kind", lambda state: limbmpc.ControlStep(dx_eq=np.zeros(4), kind="maybe"))
    assert "kind is 'maybe'" in r.failure
    r = _run("bad_diag", lambda state: limbmpc.ControlStep(dx_eq=np.zeros(4), diagnostics=[1.0]))
    assert "diagnostics has 1 values" in r.failure


def test_a_controller_whose_constructor_raises_is_an_error():
    class Broken(limbmpc.Controller):
        def __init__(self, context):
            raise RuntimeError("no model for me")

        def step(self, state, dq_des):
            pass
    limbmpc.register_controller("broken", "cannot be made", Broken)
    with pytest.raises(RuntimeError, match="controller broken could not be made: RuntimeError: no model for me"):
        limbmpc.run_trial(limbmpc.load_config(None, set=dict(SHORT, **{"controller.type": "broken"})))
