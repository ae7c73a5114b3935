#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Tests of scripts/paper_case.sh, run by CTest with the seakeep binary as argv[1]: one of the paper's
case files at levels 1 and 3 on a tiny mesh writes a folder per level (the summary names its level,
the time series has one row per step) and both figures; a failing run is recorded per level with its
exit status and the script exits non-zero; levels outside 1-4 are refused before anything runs."""
import csv
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
from script_checks import SCRIPTS, check, finish  # noqa: E402

SCRIPT = os.path.join(SCRIPTS, "paper_case.sh")
CASE = os.path.join(SCRIPTS, "..", "examples", "cases", "fig06_wigley_fn020_wl12_ka008.toml")
# 8 x 3 panels per side, 32 steps of 0.25 s: seconds per level.
TINY = ["--set", "hull.panels_length=8", "--set", "hull.panels_girth=3", "--set", "hull.fk_subdivision=1",
        "--set", "time.duration=8", "--set", "time.ramp=1", "--set", "time.dt=0.25", "--set", "output.transient=1",
        "--quiet"]

if len(sys.argv) != 2:
    sys.exit("usage: test_paper_case.py SEAKEEP_BINARY")
env = dict(os.environ, SEAKEEP=sys.argv[1])


def run(*args):
    return subprocess.run(["bash", SCRIPT, *args], capture_output=True, text=True, env=env)


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "fig06")
    r = run(CASE, out, "1 3", *TINY)
    check(r.returncode == 0, f"levels 1 and 3 run: exit {r.returncode} {r.stderr.strip()[-400:]}")
    with open(os.path.join(out, "status.txt")) as f:
        status = f.read().split("\n")
    check(status[:2] == ["level 1: exit 0", "level 3: exit 0"], f"status per level: {status}")
    for level in (1, 3):
        folder = os.path.join(out, f"level{level}")
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        with open(os.path.join(folder, "timeseries.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        check(summary.get("level") == level and len(rows) == 33,
              f"level {level}: summary level {summary.get('level')}, {len(rows)} rows (33: t = 0 and 32 steps)")
    for name in ("figure.png", "figure_split.png"):
        path = os.path.join(out, name)
        check(os.path.exists(path) and os.path.getsize(path) > 10000, f"{name} drawn")

    bad = os.path.join(tmp, "bad")
    r = run(CASE, bad, "1 2", *TINY, "--set", "time.dt=-1")
    with open(os.path.join(bad, "status.txt")) as f:
        status = f.read().split("\n")
    check(r.returncode != 0 and status[0].startswith("level 1: exit ") and status[0] != "level 1: exit 0"
          and status[1].startswith("level 2: exit ") and "nothing to plot" in r.stderr,
          f"a failing case: every level recorded, non-zero exit: {r.returncode} {status}")

    r = run(CASE, os.path.join(tmp, "never"), "5", *TINY)
    check(r.returncode == 2 and "LEVELS '5'" in r.stderr and not os.path.exists(os.path.join(tmp, "never")),
          f"level 5 refused before anything runs: {r.returncode} {r.stderr.strip()}")
    r = run(os.path.join(tmp, "nosuch.toml"), os.path.join(tmp, "never"))
    check(r.returncode == 2 and "nosuch.toml" in r.stderr, f"a missing case file named: {r.stderr.strip()}")

finish()
