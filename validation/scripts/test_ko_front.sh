#!/usr/bin/env bash
# Checks the measured-series table of the boundary comparison (ctest
# validation.ko_front_report_regenerates): validation/scripts/ko_front_figures.sh must remake
# validation/results/boundaries/ko_front.md and .csv from the committed runs to the byte, and
# validation/boundaries.md must hold that table as it is.
#   bash validation/scripts/test_ko_front.sh SCRATCH_DIR      (PYTHON: as ko_front_figures.sh)
set -uo pipefail
out=${1:?scratch directory}
case $out in /*) ;; *) out=$PWD/$out ;; esac
cd "$(dirname "$0")/../.." || exit 2
rm -rf "$out"
bash validation/scripts/ko_front_figures.sh "$out" || { echo "ko_front_figures.sh failed"; exit 1; }
bad=0
for f in ko_front.md ko_front.csv; do
  cmp "$out/$f" "validation/results/boundaries/$f" || { diff "$out/$f" "validation/results/boundaries/$f" | head -n 6; bad=1; }
done
"${PYTHON:-python3}" - validation/results/boundaries/ko_front.md validation/boundaries.md <<'PY' || bad=1
import sys
table, report = (open(p, encoding="utf-8").read() for p in sys.argv[1:3])
if table.strip() not in report:
    sys.exit("validation/boundaries.md does not hold validation/results/boundaries/ko_front.md as it is: "
             "run validation/boundaries.sh (KO_FRONT=0 TANK_RESOLUTION=0 remakes the report from kept runs)")
PY
[ $bad = 0 ] && echo "ko_front.md and .csv regenerate to the byte, and validation/boundaries.md holds the table"
exit $bad
