#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Whole-run cost of the force levels in one run (issue 6, Cost): the Wigley case of Singh & Sen (2007)
# Figs. 6-9 (examples/cases/fig06_wigley_fn020_wl12_ka008.toml: lambda/L 1.2, kA 0.08, Fn 0.2) at each
# level in turn, the same mesh, time step and record, one thread each (-j for more), and a table of wall time, its
# ratio to the first level's, the peak memory, and at levels 3-4 where the time went (summary.json
# level_profile). Not part of CTest: at the issue's size (25 x 8 panels per side = 400 wetted panels,
# 60 s of ship time) level 3 takes hours on one core.
#
# With -m "T1 T2 ...", level 3 is also run with each memory length T_mem [s]
# (bem::BodyNonlinearOptions::memory_length, the approximation of issue 6; the case file's
# nonlinear.memory_length) through benchmarks/levels/level3_memory_length (build it: -DSEAKEEP_BUILD_BENCHMARKS=ON,
# target level3_memory_length), one line each: wall time, ratio to the first level's CLI run,
# heave and pitch first harmonics and their change against the driver's own T_mem = inf run.
# -a sets the wave steepness kA (the case file's 0.08 by default).
# With -f "T_FAR:STRIDE ...", level 3 is also run through the CLI with each far-history coarsening
# (nonlinear.far_history_lag = T_FAR s, nonlinear.far_history_stride = STRIDE; issue 6, Cost), one
# row each in the table, labelled 3f<T_FAR>:<STRIDE>, with its heave and pitch changes against the
# table's level-3 row when there is one.
# With -r "T_REF ...", level 3 is also run through the CLI with the far history beyond T_REF s on the
# mean wetted surface (nonlinear.reference_lag; issue 6, Cost), one row each, labelled 3r<T_REF>, with
# its heave and pitch changes against the table's level-3 row when there is one.
# -j sets OMP_NUM_THREADS for every run (1 by default; the OpenMP loops are the level-1 history sums and
# level 3's memory sums over the current points).
#
# Usage: benchmarks/levels/run_levels.sh [-b BUILD_DIR] [-n PANELS_LENGTH] [-g PANELS_GIRTH]
#                                        [-d DURATION_S] [-t DT_S] [-l "1 3"] [-o OUT_DIR]
#                                        [-a STEEPNESS] [-m "T_MEM_S ..."] [-f "T_FAR:STRIDE ..."] [-r "T_REF_S ..."]
#                                        [-j THREADS]
#   defaults: build/release, 25, 8, 60, 0.1 (the case file's), levels "1 3", out/bench_levels, 1 thread
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build/release n=25 g=8 duration=60 dt=0.1 levels="1 3" out=out/bench_levels ka=0.08 tmem="" far="" ref="" threads=1
while getopts "b:n:g:d:t:l:o:a:m:f:r:j:" opt; do
  case $opt in
    b) build=$OPTARG ;; n) n=$OPTARG ;; g) g=$OPTARG ;; d) duration=$OPTARG ;; t) dt=$OPTARG ;;
    l) levels=$OPTARG ;; o) out=$OPTARG ;; a) ka=$OPTARG ;; m) tmem=$OPTARG ;; f) far=$OPTARG ;; r) ref=$OPTARG ;; j) threads=$OPTARG ;;
    *) echo "run_levels.sh: unknown option; see the usage at the top of $0" >&2; exit 2 ;;
  esac
done
sk=$build/bin/seakeep
[[ -x $sk ]] || { echo "run_levels.sh: no $sk: build first (bash scripts/test.sh or cmake --build $build)" >&2; exit 2; }
py=python3; [[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
mkdir -p "$out"
for level in $levels; do
  echo "run_levels.sh: level $level, $n x $g panels per side, dt $dt s, $duration s" >&2
  OMP_NUM_THREADS=$threads "$sk" run examples/cases/fig06_wigley_fn020_wl12_ka008.toml --quiet --out "$out/level$level" \
    --set level="$level" --set hull.panels_length="$n" --set hull.panels_girth="$g" \
    --set time.dt="$dt" --set time.duration="$duration" --set wave.steepness="$ka"
done
runs=$levels
for f in $far; do
  lag=${f%%:*} stride=${f##*:}
  [[ $f == *:* && -n $lag && -n $stride ]] || { echo "run_levels.sh: -f takes T_FAR:STRIDE pairs, got '$f'" >&2; exit 2; }
  echo "run_levels.sh: level 3, far-history coarsening beyond $lag s, stride $stride" >&2
  OMP_NUM_THREADS=$threads "$sk" run examples/cases/fig06_wigley_fn020_wl12_ka008.toml --quiet --out "$out/level3f$lag:$stride" \
    --set level=3 --set hull.panels_length="$n" --set hull.panels_girth="$g" \
    --set time.dt="$dt" --set time.duration="$duration" --set wave.steepness="$ka" \
    --set nonlinear.far_history_lag="$lag" --set nonlinear.far_history_stride="$stride"
  runs="$runs 3f$lag:$stride"
done
for lag in $ref; do
  echo "run_levels.sh: level 3, far history beyond $lag s on the mean wetted surface" >&2
  OMP_NUM_THREADS=$threads "$sk" run examples/cases/fig06_wigley_fn020_wl12_ka008.toml --quiet --out "$out/level3r$lag" \
    --set level=3 --set hull.panels_length="$n" --set hull.panels_girth="$g" \
    --set time.dt="$dt" --set time.duration="$duration" --set wave.steepness="$ka" \
    --set nonlinear.reference_lag="$lag"
  runs="$runs 3r$lag"
done
if [[ -n $tmem ]]; then
  drv=$build/benchmarks/levels/level3_memory_length
  [[ -x $drv ]] || { echo "run_levels.sh: no $drv: configure with -DSEAKEEP_BUILD_BENCHMARKS=ON and build level3_memory_length" >&2; exit 2; }
  : > "$out/memory_length.txt"
  for tm in inf $tmem; do
    echo "run_levels.sh: level 3 with T_mem $tm s (driver)" >&2
    OMP_NUM_THREADS=$threads "$drv" 3 "$n" "$g" "$dt" "$duration" "$ka" 0.2 "$tm" >> "$out/memory_length.txt"
  done
fi
"$py" - "$out" $runs <<'PY'
import json, os, sys
out, levels = sys.argv[1], sys.argv[2:]
uptime = os.popen("uptime").read().strip()
print(f"load: {uptime}")
rows = [json.load(open(os.path.join(out, f"level{l}", "summary.json"))) for l in levels]
base = rows[0]["wall_time_s"]
amp = lambda s: (s["responses"]["heave"]["amplitude"][0], s["responses"]["pitch"]["amplitude"][0] * 57.29577951308232)
ref3 = next((amp(s) for l, s in zip(levels, rows) if l == "3"), None)
print(f"{'level':>9} {'panels':>6} {'steps':>5} {'wall s':>9} {'ratio':>6} {'peak MiB':>9} {'heave a1':>9} {'pitch a1 deg':>12}  profile (s)")
for l, s in zip(levels, rows):
    h, p = amp(s)
    prof = s.get("level_profile")
    ptxt = "" if prof is None else ", ".join(f"{k[:-2]} {v:.3g}" for k, v in prof.items() if k.endswith("_s"))
    if prof is not None: ptxt += f", kernels {prof['kernel_evaluations']}"
    if l[:2] in ("3f", "3r") and ref3 is not None:
        ptxt += f"; against level 3: heave {100 * (h / ref3[0] - 1):+.3f} %, pitch {100 * (p / ref3[1] - 1):+.3f} %"
    print(f"{l:>9} {s['wetted_panels']:>6} {s['steps']:>5} {s['wall_time_s']:>9.4g} {s['wall_time_s'] / base:>6.2f} "
          f"{s.get('peak_memory_mib', 0):>9.1f} {h:>9.4f} {p:>12.4f}  {ptxt}")
path = os.path.join(out, "memory_length.txt")
if os.path.exists(path):
    runs = [dict(kv.split("=", 1) for kv in line.split()) for line in open(path) if line.strip()]
    ref = runs[0]
    print(f"level 3 through the driver, by memory length (changes against its T_mem = inf run):")
    print(f"{'T_mem s':>7} {'wall s':>9} {'ratio':>6} {'peak MiB':>9} {'heave a1':>9} {'d heave':>8} {'pitch a1 deg':>12} {'d pitch':>8}  coefficients s, kernels")
    for r in runs:
        dh = float(r["heave_a1"]) / float(ref["heave_a1"]) - 1.0
        dp = float(r["pitch_a1_deg"]) / float(ref["pitch_a1_deg"]) - 1.0
        print(f"{r['t_mem']:>7} {float(r['wall_s']):>9.4g} {float(r['wall_s']) / base:>6.2f} {float(r['peak_mib']):>9.1f} "
              f"{float(r['heave_a1']):>9.4f} {100 * dh:>7.3f}% {float(r['pitch_a1_deg']):>12.4f} {100 * dp:>7.3f}%  "
              f"{r['coefficients_s']}, {r['kernel_evaluations']}")
PY
