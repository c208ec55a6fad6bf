"""Reading limbmpc's files from Python, with the project's one rule for
numbers that are not finite: null in JSON, an empty field in CSV; both read
back as NaN ("no value") here."""
import csv
import json
import math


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
