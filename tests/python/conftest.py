"""Shared by the Python tests: the repository, the CLI binary and short
trial settings (a small lift, short holds: each trial a few seconds)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("LIMBMPC_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("LIMBMPC_BINARY", str(SOURCE / "build" / "limbmpc"))
FOLLOW_CONTACTS = os.environ.get("LIMBMPC_FOLLOW_CONTACTS", str(SOURCE / "build" / "tests" / "follow_contacts_trial"))
sys.path.insert(0, str(SOURCE / "examples" / "python"))

# A short trial: a small lift, 1 s holds and settle.
SHORT = {"protocol.goal": [0.30, 0.05], "protocol.hold_time": 1.0, "protocol.settle_time": 1.0}


def short_yaml(tmp_path, extra=""):
    """SHORT as a config file (for the CLI and the C++ reference)."""
    path = tmp_path / "short.yaml"
    path.write_text("protocol:\n  goal: [0.30, 0.05]\n  hold_time: 1.0\n  settle_time: 1.0\n" + extra)
    return path


def cli(*args, check=True):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, check=check, cwd=SOURCE)


@pytest.fixture(autouse=True)
def _in_source(monkeypatch):
    monkeypatch.chdir(SOURCE)
