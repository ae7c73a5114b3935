# SPDX-License-Identifier: Apache-2.0
"""Reading the output folders of `seakeep run` (docs/outputs.md), shared by the plotting scripts."""
import csv
import json
import os
import sys


def read_run(folder, required, prog):
    """(summary, data) of a run folder: summary.json as a dict ({} when absent) and the columns of
    timeseries.csv as lists of floats. Exits naming the file when it cannot be read, has no rows or
    lacks a column of `required` (with "t"); `prog` names the calling script in the message."""
    path = os.path.join(folder, "timeseries.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{prog}: cannot read {path}: {e.strerror}")
    # A run writes its rows as it goes: a last row cut short while it is being written is left out.
    if rows and any(v is None or v == "" for v in rows[-1].values()):
        rows.pop()
    if not rows:
        sys.exit(f"{prog}: {path} has no rows")
    missing = [c for c in ["t"] + list(required) if c not in rows[0]]
    if missing:
        sys.exit(f"{prog}: {path} lacks the columns {missing}")
    try:
        data = {k: [float(r[k]) for r in rows] for k in rows[0]}
    except (TypeError, ValueError):
        sys.exit(f"{prog}: {path} holds a value that is not a number")
    summary = {}
    summary_path = os.path.join(folder, "summary.json")
    if os.path.exists(summary_path):
        try:
            with open(summary_path) as f:
                summary = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"{prog}: cannot read {summary_path}: {e}")
    return summary, data
