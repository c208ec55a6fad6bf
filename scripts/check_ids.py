#!/usr/bin/env python3
"""Do the committed results keep their trial ids? For every run folder under
results/ (a manifest.json beside a config.yaml), `limbmpc run config.yaml
--dry-run` must list the manifest's trials with the same config hashes and the
same sweep hash: a change to how a config is read or written (the key table,
experiment/config/config_schema.cpp) would otherwise silently rename every
trial. No trial is run. Exit 1 and a list of what differs.
Usage: check_ids.py LIMBMPC_BINARY [RESULTS_DIR]"""
import json
import os
import subprocess
import sys


def run_folders(root):
    for d, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if x not in ("trials", "processes", "runs", ".locks"))
        if "manifest.json" in files and "config.yaml" in files:
            yield d


def listing(binary, folder):
    out = subprocess.run([binary, "run", os.path.join(folder, "config.yaml"), "--dry-run",
                          "--out", os.path.join(folder, ".dry-run-not-written")],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return None, None, out.stderr.strip()
    lines = out.stdout.splitlines()
    sweep = lines[0].rsplit("sweep hash ", 1)[-1].strip() if lines and "sweep hash" in lines[0] else None
    header = lines[1].split("\t")
    hashes = {}
    for line in lines[2:]:
        cells = line.split("\t")
        if len(cells) == len(header):
            row = dict(zip(header, cells))
            hashes[row["id"]] = row["config_hash"]
    return sweep, hashes, ""


def main(binary, root="results"):
    bad, folders = [], 0
    for folder in run_folders(root):
        folders += 1
        manifest = json.load(open(os.path.join(folder, "manifest.json")))
        sweep, hashes, err = listing(binary, folder)
        if hashes is None:
            bad.append(f"{folder}: limbmpc run --dry-run failed: {err}")
            continue
        if sweep != manifest["sweep_hash"]:
            bad.append(f"{folder}: sweep hash {sweep}, the manifest's {manifest['sweep_hash']}")
        want = {t["id"]: t["config_hash"] for t in manifest["trials"]}
        for tid in sorted(set(want) | set(hashes)):
            if want.get(tid) != hashes.get(tid):
                bad.append(f"{folder}: trial {tid}: config hash {hashes.get(tid)}, the manifest's {want.get(tid)}")
    for line in bad:
        print(line)
    print(f"check_ids: {folders} run folders, " + ("every trial id and hash as committed" if not bad
                                                    else f"{len(bad)} differences"))
    return 1 if bad or folders == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
