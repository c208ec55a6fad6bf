"""README's worked example controller ("Controllers": follow_contacts) in
Python: each paddle's equilibrium follows its contact point's desired
motion J dq_des, at most step_limit a step; the holding forces are left as
they are. It gives the same steps.csv, byte for byte, as the C++ one
(tests/python/test_controllers.py).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/my_controller.py
"""
import numpy as np

import limbmpc


class FollowContacts(limbmpc.Controller):
    diagnostic_names = ["step_scale"]  # a column of steps.csv

    def __init__(self, context):
        super().__init__(context)
        self.step_limit = self.options["step_limit"]  # m per step and coordinate

    def step(self, state, dq_des):
        J = self.model.contact_jacobian(state.q)  # the controller's own model (model.* in the config)
        # J dq_des, summed link by link as Eigen's product does (so that the
        # last bit matches the C++ controller's).
        dx_eq = J[:, 0] * dq_des[0]
        for j in range(1, len(dq_des)):
            dx_eq = dx_eq + J[:, j] * dq_des[j]
        largest = np.max(np.abs(dx_eq))
        scale = self.step_limit / largest if largest > self.step_limit else 1.0
        return limbmpc.ControlStep(dx_eq=dx_eq * scale, kind="hard", diagnostics=[scale])  # predicts nothing


def register(name="follow_contacts_py"):
    limbmpc.register_controller(
        name, "each paddle follows J dq_des, at most step_limit a step (Python)", FollowContacts,
        options={"step_limit": limbmpc.Option(0.005, "m: the most a paddle moves per step and coordinate",
                                              min=0.0, max=0.1)})
    return name


if __name__ == "__main__":
    register()
    cfg = limbmpc.load_config(None, set={"controller.type": "follow_contacts_py",
                                         "controller.follow_contacts_py.step_limit": 0.004,
                                         "protocol.goal": [0.35, 0.0], "protocol.hold_time": 1.0})
    r = limbmpc.run_trial(cfg)
    print("success:", r.success, r.failure)
    print("highest thigh angle: %.3f rad" % r.steps["q_thigh"].max() if "q_thigh" in r.steps else r.steps.keys())
