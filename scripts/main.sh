#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The main job: set up, build, and run the Wigley hull at Fn 0.2 in head regular waves (lambda/L 1.2,
# kA 0.08: Singh & Sen 2007 Figs. 6-9) at levels 1 and 2, then plot heave and pitch (with the
# relative motion and velocity at the bow) to out/wigley_heave_pitch.png. The hydrostatics and a VTK
# mesh come first. A few minutes on 2 cores (level 2 integrates the pressures on ~8000 fine panels).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
seakeep=build/release/bin/seakeep
"$seakeep" hydrostatics wigley --panels 2000 | tee out/wigley_hydrostatics.txt
"$seakeep" mesh wigley --panels 2000 --vtk out/wigley_wetted.vtk
case=examples/cases/fig06_wigley_fn020_wl12_ka008.toml
for level in 1 2; do
  "$seakeep" run "$case" --set level=$level --out out/wigley_level$level
done
py=python3; [[ -x /usr/bin/python3 ]] && py=/usr/bin/python3  # Debian python3-matplotlib is for the system Python
"$py" scripts/plot_motions.py out/wigley_heave_pitch.png out/wigley_level1 out/wigley_level2
echo "results in out/: wigley_heave_pitch.png, wigley_level{1,2}/timeseries.csv and summary.json, wigley_hydrostatics.txt, wigley_wetted.vtk"
