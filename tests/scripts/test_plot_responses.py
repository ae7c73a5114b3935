#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Tests of scripts/plot_responses.py: Welch's spectral density against Parseval and white noise, the
RAO table of a sweep (grouping, failed cases left out, a bad column named), and both figures end to end
on synthetic run folders. Run by CTest (tests/scripts/CMakeLists.txt) with the system Python."""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
from script_checks import SCRIPTS, check, finish  # noqa: E402
import plot_responses as pr  # noqa: E402

SCRIPT = os.path.join(SCRIPTS, "plot_responses.py")


# A sum of two sinusoids: the spectrum peaks at both frequencies, and its integral is the variance
# (Parseval; the Hann window's leakage stays inside the integral), within 2 %.
dt = 0.1
t = np.arange(0.0, 600.0, dt)
x = 1.5 * np.sin(0.8 * t + 0.3) + 0.5 * np.sin(1.7 * t)
omega, s = pr.welch_spectrum(t, x)
d_omega = omega[1] - omega[0]
variance = 1.5**2 / 2 + 0.5**2 / 2
check(abs(np.sum(s) * d_omega / variance - 1.0) < 0.02, f"Parseval: {np.sum(s) * d_omega:.4f} against {variance:.4f}")
peak = omega[np.argmax(s)]
check(abs(peak - 0.8) <= d_omega, f"main peak at {peak:.4f} rad/s, 0.8 within one bin {d_omega:.4f}")
high = omega > 1.2
peak2 = omega[high][np.argmax(s[high])]
check(abs(peak2 - 1.7) <= d_omega, f"second peak at {peak2:.4f} rad/s, 1.7 within one bin")

# White noise of variance sigma^2: the one-sided density is flat at sigma^2 dt / pi; its mean over
# the band within 5 % (about 1900 independent bins).
rng = np.random.default_rng(7)
noise = rng.normal(0.0, 2.0, t.size)
omega, s = pr.welch_spectrum(t, noise)
level = np.mean(s[1:-1])
check(abs(level / (4.0 * dt / math.pi) - 1.0) < 0.05, f"white noise level {level:.5f} against {4.0 * dt / math.pi:.5f}")

# Uneven sampling is refused, not silently mis-scaled.
try:
    pr.welch_spectrum(np.concatenate([t[:100], t[101:]]), np.concatenate([x[:100], x[101:]]))
    check(False, "uneven samples refused")
except ValueError as e:
    check("equally spaced" in str(e), f"uneven samples refused: {e}")

# The RAO table of a sweep: grouped, sorted by x, failed and irregular cases left out.
rows = [
    {"id": "a", "status": "ok", "level": "1", "wave.length_ratio": "1.5", "heave_rao": "0.9", "pitch_rao": "1.1"},
    {"id": "b", "status": "ok", "level": "1", "wave.length_ratio": "1.0", "heave_rao": "0.5", "pitch_rao": "0.7"},
    {"id": "c", "status": "ok", "level": "2", "wave.length_ratio": "1.0", "heave_rao": "0.55", "pitch_rao": "0.72"},
    {"id": "d", "status": "stopped", "level": "2", "wave.length_ratio": "1.5", "heave_rao": "", "pitch_rao": ""},
    {"id": "e", "status": "ok", "level": "2", "wave.length_ratio": "2.0", "heave_rao": "", "pitch_rao": ""},
]
groups, skipped = pr.rao_table(rows, "wave.length_ratio", "level")
check(groups == {"1": [(1.0, 0.5, 0.7), (1.5, 0.9, 1.1)], "2": [(1.0, 0.55, 0.72)]} and skipped == 2,
      f"RAO table grouped and sorted, 2 left out: {groups}, {skipped}")
try:
    pr.rao_table(rows, "wave.lenght_ratio")
    check(False, "a misspelt column is refused")
except ValueError as e:
    check("wave.lenght_ratio" in str(e) and "wave.length_ratio" in str(e), f"a misspelt column is named with the valid ones: {e}")

# End to end: both figures from synthetic folders (the system Python with Debian's matplotlib).
with tempfile.TemporaryDirectory() as tmp:
    run = os.path.join(tmp, "run")
    os.makedirs(run)
    columns = ["t", "surge", "sway", "heave", "roll", "pitch", "yaw", "rel_motion", "rw1", "rw2", "rw3",
               "rel_velocity", "rvel1", "rvel2", "rvel3", "slam_pressure"]
    with open(os.path.join(run, "timeseries.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for ti, xi in zip(t, x):
            w.writerow([ti] + [xi if c in ("heave", "rel_motion", "rel_velocity") else 0.01 * xi if c == "pitch" else 0.0
                               for c in columns[1:]])
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"title": "synthetic", "level": 1, "analysis_start": 100.0}, f)
    png = os.path.join(tmp, "spectra.png")
    r = subprocess.run([sys.executable, SCRIPT, "spectra", png, run], capture_output=True, text=True)
    check(r.returncode == 0 and os.path.getsize(png) > 10000, f"spectra figure written: {r.returncode} {r.stderr.strip()}")
    with open(os.path.join(tmp, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    png = os.path.join(tmp, "rao.png")
    r = subprocess.run([sys.executable, SCRIPT, "rao", png, tmp, "wave.length_ratio", "level"], capture_output=True, text=True)
    check(r.returncode == 0 and os.path.getsize(png) > 10000 and "2 of 5 cases" in r.stderr,
          f"RAO figure written, the left-out cases counted: {r.returncode} {r.stderr.strip()}")
    r = subprocess.run([sys.executable, SCRIPT, "spectra", png, os.path.join(tmp, "missing")], capture_output=True, text=True)
    check(r.returncode != 0 and "missing" in r.stderr and "timeseries.csv" in r.stderr, f"a missing run folder is named: {r.stderr.strip()}")

finish()
