"""limbmpc from Python: configs, trials, sweeps, the limb model, controllers
written in Python, and LimbEnv, a Gymnasium-style environment.

The C++ core does the work (limbmpc._core); this package gives it the
documented shape. docs/python.md describes the API.
"""
import os as _os
from pathlib import Path as _Path

# An installed package (<prefix>/lib/python3/dist-packages/limbmpc) finds the
# scenes and limb files in <prefix>/share/limbmpc/models, as bin/limbmpc does.
if "LIMBMPC_MODELS" not in _os.environ:
    for _up in (3, 4, 5):
        _parents = _Path(__file__).resolve().parents
        if len(_parents) > _up:
            _models = _parents[_up] / "share" / "limbmpc" / "models"
            if (_models / "supine_human.xml").exists():
                _os.environ["LIMBMPC_MODELS"] = str(_models)
                break

from . import _core
from ._core import ConfigError, ControllerContext, ControllerState, LimbModel, controller_names
from .api import (Config, ControlStep, Controller, Option, TrialResult, load_config, model, register_controller,
                  run_sweep, run_trial)
from .env import Box, LimbEnv

__version__ = _core.__version__
git_commit = _core.git_commit

__all__ = [
    "Box", "Config", "ConfigError", "ControlStep", "Controller", "ControllerContext", "ControllerState", "LimbEnv",
    "LimbModel", "Option", "TrialResult", "controller_names", "load_config", "model", "register_controller",
    "run_sweep", "run_trial",
]
