#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Response spectra of seakeep runs and RAOs of a seakeep sweep, as PNG figures.

Usage:
  python3 scripts/plot_responses.py spectra OUT.png RUN_DIR [RUN_DIR ...]
      Spectral densities of heave, pitch, relative motion and relative velocity at the probe against the
      encounter frequency, over each run's analysis window (summary.json `analysis_start`, else the second
      half of the record); runs overlaid (e.g. levels 1 and 2 of an irregular-sea case). Welch's estimate:
      Hann-windowed segments of 1/4 of the window, half overlapping; one-sided, so that the integral of
      S over omega is the variance of the response.
  python3 scripts/plot_responses.py rao OUT.png SWEEP_DIR_OR_CSV X_COLUMN [GROUP_COLUMN]
      heave/A and pitch/(kA) from a sweep's merged table (DIR/sweep.csv, docs/sweep.md) against the varied
      column X_COLUMN (e.g. wave.length_ratio), one line per value of GROUP_COLUMN (e.g. level or
      speed.froude) when given; cases whose status is not `ok` are left out and counted on stderr.

Units: heave m, pitch degrees, relative motion m, relative velocity m/s; omega in rad/s (encounter).
"""
import csv
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ beside the scripts
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seakeep_runs  # noqa: E402

# (column, label of the spectral density, scale from the CSV's SI unit to the plotted one)
RESPONSES = [
    ("heave", "heave S [m² s/rad]", 1.0),
    ("pitch", "pitch S [deg² s/rad]", 180.0 / math.pi),
    ("rel_motion", "relative motion S [m² s/rad]", 1.0),
    ("rel_velocity", "relative velocity S [m² s⁻¹/rad]", 1.0),
]


def fail(message):
    sys.exit(f"plot_responses: {message}")


def welch_spectrum(t, x, segments=4):
    """One-sided spectral density of x(t) sampled at a constant step: (omega [rad/s], S [x² s/rad]).

    Welch's method: Hann-windowed segments of len(x)/segments samples overlapping by half, each
    periodogram normalised by the window's energy so that sum(S) * d_omega equals the variance of x
    (the mean is removed per segment)."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.size < 16 or x.size != t.size:
        raise ValueError(f"need at least 16 equally spaced samples, got {t.size}")
    dt = float(np.median(np.diff(t)))
    if dt <= 0.0 or np.max(np.abs(np.diff(t) - dt)) > 1e-6 * dt:
        raise ValueError("the samples are not equally spaced in time")
    n = max(16, t.size // segments)
    step = n // 2
    window = np.hanning(n)
    energy = np.sum(window**2)
    total = None
    count = 0
    for start in range(0, t.size - n + 1, step):
        seg = x[start:start + n] - np.mean(x[start:start + n])
        p = np.abs(np.fft.rfft(seg * window)) ** 2
        total = p if total is None else total + p
        count += 1
    p = total / count
    # Two-sided |X|^2 dt / (energy) per rad/s is dt / (2 pi energy); one-sided doubles all but DC (and Nyquist).
    s = p * dt / (2.0 * math.pi * energy)
    s[1:] *= 2.0
    if n % 2 == 0:
        s[-1] /= 2.0
    omega = 2.0 * math.pi * np.fft.rfftfreq(n, dt)
    return omega, s


def read_run(folder):
    summary, columns = seakeep_runs.read_run(folder, [r[0] for r in RESPONSES], "plot_responses")
    data = {k: np.array(v) for k, v in columns.items()}
    label = os.path.basename(os.path.normpath(folder))
    if summary:
        label = f"{summary.get('title') or label}, level {summary.get('level', '?')}"
    start = float(summary.get("analysis_start", 0.5 * data["t"][-1]))
    return label, start, data


def plot_spectra(out, folders):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(RESPONSES), 1, figsize=(8, 10), sharex=True)
    for folder in folders:
        label, start, data = read_run(folder)
        keep = data["t"] >= start
        if np.count_nonzero(keep) < 64:
            fail(f"{folder}: the analysis window from t = {start} s holds {np.count_nonzero(keep)} samples (64 needed)")
        for ax, (key, ylabel, scale) in zip(axes, RESPONSES):
            omega, s = welch_spectrum(data["t"][keep], scale * data[key][keep])
            ax.plot(omega, s, label=f"{label} (t ≥ {start:g} s)", linewidth=1.0)
            ax.set_ylabel(ylabel)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0.0, 3.0)
    axes[0].legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("encounter frequency ω [rad/s]")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


def read_sweep(path):
    if os.path.isdir(path):
        path = os.path.join(path, "sweep.csv")
    try:
        with open(path, newline="") as f:
            return path, list(csv.DictReader(f))
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")


def rao_table(rows, x_column, group_column=None):
    """{group value: [(x, heave_rao, pitch_rao), ...] sorted by x} from the rows of a sweep.csv, and the
    number of rows left out (status not ok, or no RAO: an irregular sea)."""
    if not rows:
        raise ValueError("the sweep table has no rows")
    for c in [x_column] + ([group_column] if group_column else []):
        if c not in rows[0]:
            raise ValueError(f"no column '{c}'; the varied columns are "
                             f"{[k for k in rows[0] if k not in ('id', 'status') and not k.startswith(('heave', 'pitch', 'rel_', 'wave_', 'encounter', 'slams'))]}")
    groups, skipped = {}, 0
    for r in rows:
        if r.get("status") != "ok" or not r.get("heave_rao") or not r.get("pitch_rao"):
            skipped += 1
            continue
        key = r[group_column] if group_column else ""
        groups.setdefault(key, []).append((float(r[x_column]), float(r["heave_rao"]), float(r["pitch_rao"])))
    for v in groups.values():
        v.sort()
    return groups, skipped


def plot_rao(out, source, x_column, group_column=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path, rows = read_sweep(source)
    try:
        groups, skipped = rao_table(rows, x_column, group_column)
    except ValueError as e:
        fail(f"{path}: {e}")
    if skipped:
        print(f"plot_responses: {skipped} of {len(rows)} cases of {path} left out (status not ok, or no RAO)", file=sys.stderr)
    if not groups:
        fail(f"{path}: no case with an RAO (regular waves, status ok)")
    fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for key, points in sorted(groups.items()):
        x = [p[0] for p in points]
        label = f"{group_column} = {key}" if group_column else None
        axes[0].plot(x, [p[1] for p in points], "o-", label=label)
        axes[1].plot(x, [p[2] for p in points], "o-", label=label)
    axes[0].set_ylabel("heave / A [-]")
    axes[1].set_ylabel("pitch / (kA) [-]")
    axes[1].set_xlabel(x_column)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    if group_column:
        axes[0].legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


def main(argv):
    if len(argv) >= 4 and argv[1] == "spectra":
        plot_spectra(argv[2], argv[3:])
    elif len(argv) in (5, 6) and argv[1] == "rao":
        plot_rao(argv[2], argv[3], argv[4], argv[5] if len(argv) == 6 else None)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
