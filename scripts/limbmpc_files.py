"""Reading limbmpc's files from Python, with the project's one rule for
numbers that are not finite: null in JSON, an empty field in CSV; both read
back as NaN ("no value") here."""
import csv
import json
import math
import os


def num(value):
    """A CSV field or JSON value as a float; '' and None are NaN."""
    if value is None or value == "":
        return math.nan
    return float(value)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_json(path):
    with open(path) as f:
        return json.load(f)


def fmt(x, digits):
    """Fixed-point text, or '-' for no value."""
    x = num(x) if not isinstance(x, float) else x
    return "-" if math.isnan(x) else f"{x:.{digits}f}"


def shown_path(path):
    """A study's folder as its report names it, results/<study>/..., wherever
    the run wrote it (LIMBMPC_RESULTS_DIR, as scripts/check_results.sh sets),
    so that a report made in a scratch folder reads as the committed one."""
    p = os.path.abspath(path)
    for root in (os.environ.get("LIMBMPC_RESULTS_DIR"), os.path.join(os.getcwd(), "results")):
        if root:
            root = os.path.abspath(root)
            if p == root or p.startswith(root + os.sep):
                return os.path.join("results", os.path.relpath(p, root))
    return path
