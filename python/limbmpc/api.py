"""Configs, trials, sweeps, the model and Python controllers (docs/python.md)."""
import csv
import io
import math
import os
import sys
from pathlib import Path

from . import _core

# numpy is imported where it is first needed, not by `import limbmpc`
# (it is most of the import's time: results/bench/python.md).


def _yaml(value):
    """A Python value as the YAML text --set takes (key=value)."""
    np = sys.modules.get("numpy")  # a numpy value can only come from a loaded numpy
    if np is not None and isinstance(value, np.ndarray):
        value = value.tolist()
    elif np is not None and isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_yaml(v)}" for k, v in value.items()) + "}"
    if value is None:
        return "null"
    return str(value)


def _assignments(set):
    """--set assignments from a dict {key: value} or a list of "key=value"."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{key}={_yaml(value)}" for key, value in set.items()]
    if isinstance(set, str):
        return [set]
    return [str(s) for s in set]


def _paths(files):
    if files is None:
        return []
    if isinstance(files, (str, os.PathLike)):
        files = [files]
    out = []
    for f in files:
        if not Path(f).is_file():
            raise FileNotFoundError(f"{f}: no such config file")
        out.append(os.fspath(f))
    return out


class Config:
    """A validated config: a file (or the defaults), files laid over it
    (with_, the CLI's --with) and overrides (set, the CLI's --set)."""

    def __init__(self, core):
        self._c = core

    def set(self, key, value):
        """Sets one key as --set key=value would; the whole config is validated
        again (ConfigError names the key), and nothing changes on an error."""
        self._c._assign(f"{key}={_yaml(value)}")
        return self

    def to_dict(self):
        """The resolved config (every key, defaults filled in) as dicts and lists."""
        return self._c.to_dict()

    def yaml(self):
        """The resolved config as limbmpc writes it (trial.yaml)."""
        return self._c.yaml()

    def copy(self):
        return load_config(self._c.path or None, set=list(self._c.overrides), with_=list(self._c.with_))

    @property
    def path(self):
        return self._c.path or None

    @property
    def overrides(self):
        return list(self._c.overrides)

    @property
    def goal(self):
        return list(self._c.goal)

    @property
    def start(self):
        return list(self._c.start)

    @property
    def controller(self):
        return self._c.controller

    @property
    def link_names(self):
        return list(self._c.link_names)

    @property
    def paddle_names(self):
        return list(self._c.paddle_names)

    def config_hash(self):
        return self._c.config_hash()

    def __repr__(self):
        return f"limbmpc.Config(path={self.path!r}, with_={list(self._c.with_)!r}, set={self.overrides!r})"


def load_config(path=None, set=None, with_=None):
    """Reads a config as `limbmpc trial --config PATH --with ... --set ...`
    does: PATH (None: the defaults, i.e. the paper), each with_ file laid over
    it in order, then `set` ({key: value} or ["key=value", ...]). A bad key,
    type or value raises ConfigError with the CLI's file:line:col message."""
    if path is not None and not Path(path).is_file():
        raise FileNotFoundError(f"{path}: no such config file")
    core = _core.Config(os.fspath(path) if path is not None else "", _paths(with_), _assignments(set))
    return Config(core)


def _as_config(config):
    if isinstance(config, Config):
        return config
    if config is None or isinstance(config, (str, os.PathLike)):
        return load_config(config)
    raise TypeError("a limbmpc.Config, a config file's path or None (the defaults)")


def _parse_csv(text):
    import numpy as np
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    columns = {}
    for j, name in enumerate(header):
        values = [r[j] for r in body]
        try:
            columns[name] = np.array([float(v) for v in values], dtype=np.float64)
        except ValueError:
            columns[name] = np.array(values, dtype=str)
    return columns


class TrialResult:
    """One trial's outcome: success, failure (the reason, "" on success),
    summary (summary.json as a dict), steps (steps.csv's columns as numpy
    arrays), steps_csv (its exact text), wall_seconds and physics_seconds."""

    def __init__(self, d):
        self.success = bool(d["success"])
        self.failure = d["failure"]
        self.summary = d["summary"]
        self.steps_csv = d["steps_csv"]
        self.wall_seconds = d["wall_seconds"]
        self.physics_seconds = d["physics_seconds"]
        self.physics_steps = d["physics_steps"]
        self._steps = None

    @property
    def steps(self):
        if self._steps is None:
            self._steps = _parse_csv(self.steps_csv)
        return self._steps

    def __repr__(self):
        what = "success" if self.success else f"failure: {self.failure}"
        return f"<limbmpc.TrialResult {what}, {len(self.steps_csv.splitlines()) - 1} steps>"


def run_trial(config=None, out=None):
    """Runs one lift-hold-lower trial, as `limbmpc trial` does; with `out`,
    writes its folder as `limbmpc trial --out` does (trial.yaml, steps.csv,
    summary.json, timing.csv). A failing trial is a result, not an error.
    The GIL is released while it runs."""
    c = _as_config(config)
    return TrialResult(_core._run_trial(c._c, os.fspath(out) if out is not None else ""))


class SweepRows(list):
    """summary.csv's rows as dicts (when pandas is not importable)."""
    exit_code = 0
    out = ""


def run_sweep(config, out=None, jobs=0, resume=False, set=None, with_=None, fail_fast=False, allow_changed=False,
              shard=None):
    """Runs a sweep as `limbmpc run CONFIG --out OUT --jobs N` does (resume,
    fail_fast, allow_changed and shard=(k, n) as their flags) and returns
    summary.csv's rows: a pandas DataFrame when pandas is importable (its
    attrs hold exit_code and out), else a list of dicts. jobs=0: every core.
    Python controllers run in the sweep's threads, one at a time (the GIL)."""
    if not Path(config).is_file():
        raise FileNotFoundError(f"{config}: no such config file")
    k, n = shard if shard is not None else (0, 1)
    code, folder = _core._run_sweep(os.fspath(config), _paths(with_), _assignments(set),
                                    os.fspath(out) if out is not None else "", int(jobs), bool(resume),
                                    bool(allow_changed), bool(fail_fast), int(k), int(n))
    summary = Path(folder) / "summary.csv"
    try:
        import pandas
    except ImportError:
        pandas = None
    if pandas is not None:
        table = pandas.read_csv(summary, keep_default_na=False, na_values=["nan"], true_values=["true"],
                                false_values=["false"]) if summary.exists() \
            else pandas.DataFrame()
        table.attrs["exit_code"] = code
        table.attrs["out"] = folder
        return table
    rows = SweepRows()
    if summary.exists():
        with open(summary, newline="") as f:
            rows.extend(csv.DictReader(f))
    rows.exit_code = code
    rows.out = folder
    return rows


_MATRICES = ("q", "g", "dg_dq", "h", "dh_dq", "x", "normals", "tangents", "J", "dq_dxeq", "df_dxeq")


def model(config=None, q=None, world=False, geometric=False):
    """What `limbmpc model --q ...` prints, with its vectors and matrices as
    numpy arrays: g, dg_dq, h, dh_dq, contact points x, normals, tangents, J,
    dq_dxeq (Eq. 17), df_dxeq (Eq. 19), condition_number, parameters."""
    import numpy as np
    if q is None:
        raise TypeError("model() needs q, one angle per link")
    c = _as_config(config)
    d = _core._model(c._c, [float(v) for v in np.asarray(q, dtype=float).ravel()], bool(world), bool(geometric))
    for key in _MATRICES:
        if key in d:
            d[key] = np.array(d[key], dtype=np.float64)
    return d


class ControlStep:
    """What a controller's step returns: dx_eq (the change of the paddles'
    equilibrium positions, x and z per paddle, m), kind ("hard", "soft",
    "failed"), reason, the predictions q_predicted and f_predicted (None: it
    makes none), diagnostics (one per diagnostic_names) and solver_iterations."""

    __slots__ = ("dx_eq", "kind", "reason", "q_predicted", "f_predicted", "diagnostics", "solver_iterations")

    def __init__(self, dx_eq, kind="hard", reason="", q_predicted=None, f_predicted=None, diagnostics=(),
                 solver_iterations=0):
        self.dx_eq = dx_eq
        self.kind = kind
        self.reason = reason
        self.q_predicted = q_predicted
        self.f_predicted = f_predicted
        self.diagnostics = list(diagnostics)
        self.solver_iterations = solver_iterations


class Controller:
    """A controller written in Python. Subclass it, set diagnostic_names (the
    steps.csv columns it reports) and write step(state, dq_des) returning a
    ControlStep; register it with register_controller. Made once per trial
    from a ControllerContext: context.model (the controller's LimbModel),
    context.options (its options, from controller.<name> in the config)."""

    diagnostic_names = []

    def __init__(self, context):
        self.context = context
        self.model = context.model
        self.options = context.options

    def step(self, state, dq_des):
        raise NotImplementedError(f"{type(self).__name__}.step")


class Option:
    """A controller option: its default (its type: float, int, bool or str),
    one line of doc, and for numbers the range accepted."""

    def __init__(self, default, doc="", min=None, max=None):
        self.default, self.doc, self.min, self.max = default, doc, min, max


def register_controller(name, description, cls, options=None):
    """Registers a Python controller class under `name` (then controller.type:
    name in a config; its options under controller.<name>). options:
    {option: default or Option(...)}. Replaces a controller of that name."""
    if not (isinstance(cls, type) and callable(getattr(cls, "step", None))):
        raise TypeError("register_controller needs a class with a step(state, dq_des) method")
    keys = []
    for key, o in (options or {}).items():
        o = o if isinstance(o, Option) else Option(o)
        keys.append((key, o.default, o.doc, o.min, o.max))
    _core._register_controller(name, description, cls, keys)
