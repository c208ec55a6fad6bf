#!/usr/bin/python3
"""Compares two folders of limbmpc outputs file by file, byte for byte, less
what records the binary or the machine rather than the physics. Shared by
scripts/compare_outputs.sh (two binaries) and scripts/check_results.sh (a
fresh run against the committed results/).

  compare_trees.py A B [--skip-file NAME]... [--skip-dir NAME]... [--skip-key KEY]...
                       [--details N] [--label-a A] [--label-b B]

--skip-file NAME   leave out every file called NAME (at any depth)
--skip-dir NAME    leave out every folder called NAME (at any depth)
--skip-key KEY     take KEY out before comparing: the lines of a JSON file that
                   hold "KEY" (a value that opens a list or object on that line
                   goes with it, up to its closing line), the column KEY of a
                   CSV file (the rest of each row as written) and the
                   top-level "KEY:" lines of a YAML file
--details N        show up to N differences per differing file: CSV cells
                   (row, column, both values), else differing lines
--only-in-a        compare only the files A has (A holds a selection of B)

Prints "differs: PATH" or "only in A|B: PATH" per file, then the counts.
Exit 0 when every file matches, 1 otherwise.
"""
import argparse
import csv
import difflib
import io
import os
import re
import sys


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--skip-file", action="append", default=[])
    p.add_argument("--skip-dir", action="append", default=[])
    p.add_argument("--skip-key", action="append", default=[])
    p.add_argument("--details", type=int, default=0)
    p.add_argument("--only-in-a", action="store_true")
    p.add_argument("--label-a", default="a")
    p.add_argument("--label-b", default="b")
    return p.parse_args()


def files(top, skip_files, skip_dirs):
    out = set()
    for root, dirs, names in os.walk(top):
        dirs[:] = [d for d in dirs if d not in skip_dirs]
        out |= {os.path.relpath(os.path.join(root, n), top) for n in names if n not in skip_files}
    return out


def json_text(data, keys):
    """JSON text less the lines of `keys`; a key whose value opens a list or
    an object on its line is dropped with everything up to its closing line."""
    out = []
    closing = None  # the indentation and bracket that end a dropped value
    for line in data.splitlines(True):
        if closing is not None:
            if line.startswith(closing):
                closing = None
            continue
        if any(f'"{k}"' in line for k in keys):
            stripped = line.rstrip()
            if stripped.endswith("[") or stripped.endswith("{"):
                indent = line[: len(line) - len(line.lstrip())]
                closing = indent + ("]" if stripped.endswith("[") else "}")
            continue
        out.append(line)
    return "".join(out)


def csv_rows(data):
    return list(csv.reader(io.StringIO(data)))


def text(path, keys):
    """The file's bytes as text, less what names the binary or the machine:
    JSON lines of `keys`, CSV columns of `keys`, top-level YAML keys. None for
    a file that is not UTF-8 text (compared as bytes)."""
    raw = open(path, "rb").read()
    try:
        data = raw.decode()
    except UnicodeDecodeError:
        return None
    if not keys:
        return data
    if path.endswith(".json"):
        return json_text(data, keys)
    if path.endswith(".csv") and any(k in data.split("\n", 1)[0] for k in keys):
        rows = csv_rows(data)
        keep = [i for i, c in enumerate(rows[0]) if c not in keys]
        out = io.StringIO()
        csv.writer(out, lineterminator="\n").writerows([[r[i] for i in keep if i < len(r)] for r in rows])
        return out.getvalue()
    if path.endswith(".yaml"):
        pattern = re.compile(r"^(%s):" % "|".join(re.escape(k) for k in keys))
        return "".join(l for l in data.splitlines(True) if not pattern.match(l))
    return data


def csv_details(ta, tb, limit):
    """Up to `limit` differing cells: row (its first cell names it), column, values."""
    ra, rb = csv_rows(ta), csv_rows(tb)
    out = []
    if not ra or not rb:
        return out
    if ra[0] != rb[0]:
        out.append(f"    header: {','.join(ra[0])}  vs  {','.join(rb[0])}")
        return out
    header = ra[0]
    if len(ra) != len(rb):
        out.append(f"    rows: {len(ra) - 1} vs {len(rb) - 1}")
    total = 0
    for n, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=1):
        for i in range(max(len(x), len(y))):
            u = x[i] if i < len(x) else "(none)"
            v = y[i] if i < len(y) else "(none)"
            if u != v:
                total += 1
                if len(out) < limit:
                    name = header[i] if i < len(header) else f"column {i + 1}"
                    out.append(f"    row {n} ({x[0] if x else ''}), {name}: {u} vs {v}")
    if total > limit:
        out.append(f"    ... {total} cells differ in all")
    return out


def line_details(ta, tb, limit):
    diff = [l.rstrip("\n") for l in difflib.unified_diff(ta.splitlines(True), tb.splitlines(True), n=0)
            if not l.startswith(("---", "+++"))]
    out = ["    " + l for l in diff[:limit]]
    if len(diff) > limit:
        out.append(f"    ... {len(diff)} diff lines in all")
    return out


def main():
    args = parse_args()
    keys = tuple(args.skip_key)
    fa = files(args.a, set(args.skip_file), set(args.skip_dir))
    fb = files(args.b, set(args.skip_file), set(args.skip_dir))
    if args.only_in_a:
        fb &= fa
    same = differ = 0
    for rel in sorted(fa | fb):
        pa, pb = os.path.join(args.a, rel), os.path.join(args.b, rel)
        if rel not in fa or rel not in fb:
            print(f"only in {args.label_a if rel in fa else args.label_b}:", rel)
            differ += 1
            continue
        ta, tb = text(pa, keys), text(pb, keys)
        if ta is None or tb is None:
            ok = open(pa, "rb").read() == open(pb, "rb").read()
        else:
            ok = ta == tb
        same += ok
        differ += not ok
        if ok:
            continue
        print("differs:", rel)
        if args.details > 0:
            if ta is None or tb is None:
                print(f"    binary: {os.path.getsize(pa)} vs {os.path.getsize(pb)} bytes")
            elif rel.endswith(".csv"):
                print("\n".join(csv_details(ta, tb, args.details)))
            else:
                print("\n".join(line_details(ta, tb, args.details)))
    print(f"{same} files the same, {differ} different")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
