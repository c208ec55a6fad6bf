"""Controllers written in Python run in trials and sweeps like C++ ones."""
import subprocess

import numpy as np

import limbmpc
import my_controller
from conftest import FOLLOW_CONTACTS, short_yaml


def test_python_follow_contacts_gives_the_cpp_ones_steps_csv(tmp_path):
    config = short_yaml(tmp_path)
    subprocess.run([FOLLOW_CONTACTS, config, tmp_path / "cpp", "controller.type=follow_contacts",
                    "controller.follow_contacts.step_limit=0.004"], check=False)
    name = my_controller.register()
    cfg = limbmpc.load_config(config, set={"controller.type": name, f"controller.{name}.step_limit": 0.004})
    r = limbmpc.run_trial(cfg, out=tmp_path / "py")
    cpp = (tmp_path / "cpp" / "steps.csv").read_bytes()
    assert len(cpp.splitlines()) > 10
    assert (tmp_path / "py" / "steps.csv").read_bytes() == cpp
    assert "step_scale" in r.steps and np.all((r.steps["step_scale"] > 0) & (r.steps["step_scale"] <= 1))
    assert r.steps["q_thigh"].max() > 0.28  # it lifted the leg toward the 0.30 rad goal


def test_options_are_validated_and_reach_the_controller(tmp_path):
    name = my_controller.register()
    try:
        limbmpc.load_config(None, set={"controller.type": name, f"controller.{name}.step_limit": 0.5})
        raise AssertionError("an out-of-range option was accepted")
    except limbmpc.ConfigError as e:
        assert "step_limit" in str(e)
    seen = {}

    class Probe(limbmpc.Controller):
        diagnostic_names = ["n"]

        def __init__(self, context):
            super().__init__(context)
            seen.update(self.options, name=context.name, joints=self.model.joints)

        def step(self, state, dq_des):
            seen["period"] = state.period
            return limbmpc.ControlStep(dx_eq=np.zeros(len(state.force)), diagnostics=[len(state.q)])

    limbmpc.register_controller("probe", "records what it is given", Probe, options={"gain": 2.0, "label": "x"})
    cfg = limbmpc.load_config(short_yaml(tmp_path), set={"controller.type": "probe", "controller.probe.gain": 3.5,
                                                         "protocol.cap_factor": 1.0})
    r = limbmpc.run_trial(cfg)
    assert seen == {"gain": 3.5, "label": "x", "name": "probe", "joints": 2, "period": 1.0 / 3.0}
    assert list(r.steps["n"][:3]) == [2, 2, 2]
    assert not r.success and r.failure.startswith("timeout in lift")  # it never moved


def test_a_sweep_with_a_python_controller_runs_in_two_threads(tmp_path):
    name = my_controller.register()
    table = limbmpc.run_sweep("configs/smoke_sweep.yaml", out=tmp_path / "run", jobs=2,
                              set={"controller.type": name})
    assert table.attrs["exit_code"] == 0
    assert len(table) == 4 and not table["crashed"].any()
    # One trial of it, run alone, is the sweep's (threads do not change results).
    alone = limbmpc.run_trial(limbmpc.load_config(tmp_path / "run" / "trials" / "up-k1000" / "trial.yaml"))
    assert alone.steps_csv == (tmp_path / "run" / "trials" / "up-k1000" / "steps.csv").read_text()
