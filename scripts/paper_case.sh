#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# One of the paper's cases (examples/cases/, METHOD.md section 9) at several force levels, then its
# figures: OUT/level<N>/ per level (timeseries.csv, summary.json; docs/outputs.md), OUT/figure.png
# (heave, pitch, Z_R, V_R with the levels overlaid, as Singh & Sen 2007 Figs. 6-35) and
# OUT/figure_split.png (Z_R and V_R with and without the disturbance terms, rw2 and rvel2:
# scripts/plot_motions.py --split). A level that fails or is stopped by the watchdog does not stop
# the others: its exit status is in OUT/status.txt, whatever it wrote before it stopped is plotted, and
# the script exits with the first non-zero status.
#
# Usage: scripts/paper_case.sh CASE.toml OUT [LEVELS] [seakeep run options...]
#   LEVELS: e.g. "1 2" or "1 2 3 4" (default); further arguments go to every `seakeep run`, e.g.
#   --set hull.panels_length=16 --set hull.panels_girth=4 for a coarse first look.
#   SEAKEEP: the seakeep binary (default build/release/bin/seakeep, built by scripts/setup.sh).
# Levels 3 and 4 re-panelise the hull every step and cost several times level 1 (docs/validation.md).
set -uo pipefail
if (($# < 2)); then
  sed -n '2,/^set -uo/p' "$0" | sed '$d' >&2
  exit 2
fi
case_file=$1 out=$2
shift 2
levels="1 2 3 4"
if (($#)) && [[ $1 =~ ^[1-4]([[:space:]]+[1-4])*$ ]]; then
  levels=$1
  shift
elif (($#)) && [[ $1 != -* ]]; then
  echo "paper_case.sh: LEVELS '$1': give levels 1 to 4 separated by spaces, e.g. \"1 2\"" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
seakeep=${SEAKEEP:-$here/../build/release/bin/seakeep}
if [[ ! -x $seakeep ]]; then
  echo "paper_case.sh: no seakeep binary at $seakeep (run scripts/setup.sh, or set SEAKEEP)" >&2
  exit 2
fi
if [[ ! -f $case_file ]]; then
  echo "paper_case.sh: no case file $case_file (the paper's cases are in examples/cases/)" >&2
  exit 2
fi
py=python3
[[ -x /usr/bin/python3 ]] && py=/usr/bin/python3  # Debian's python3-matplotlib is for the system Python

mkdir -p "$out"
: >"$out/status.txt"
first=0
runs=()
for level in $levels; do
  echo "paper_case.sh: $case_file at level $level -> $out/level$level" >&2
  "$seakeep" run "$case_file" --set level="$level" --out "$out/level$level" "$@"
  status=$?
  echo "level $level: exit $status" >>"$out/status.txt"
  ((status != 0 && first == 0)) && first=$status
  [[ -s $out/level$level/timeseries.csv ]] && runs+=("$out/level$level")
done
if ((${#runs[@]})); then
  "$py" "$here/plot_motions.py" "$out/figure.png" "${runs[@]}" || { ((first == 0)) && first=1; }
  "$py" "$here/plot_motions.py" --split "$out/figure_split.png" "${runs[@]}" || { ((first == 0)) && first=1; }
else
  echo "paper_case.sh: no level wrote a time series: nothing to plot" >&2
  ((first == 0)) && first=1
fi
cat "$out/status.txt" >&2
exit "$first"
