#!/usr/bin/env bash
# Compare iwb's Euro NCAP colour bands (iwb/experiments/ncap_points.py) with Euro NCAP's own
# rating calculator (PyPI euroncap-rating-2026, which pins pandas < 3 and so cannot share the
# project's venv): colours of CPNA, CPLA and CPTA cells at every test speed for impact speeds
# 0..70 km/h in 0.1 km/h steps. Needs `make test`'s .venv; builds the calculator's venv in a
# private temporary folder (mktemp -d, mode 0700, removed on exit), or re-uses the venv at
# $ENC_VENV when that is set (created there if it has no bin/python).
set -euo pipefail
cd "$(dirname "$0")/.."
WORK=$(mktemp -d "${TMPDIR:-/tmp}/iwb-ncap-check.XXXXXXXXXX")
trap 'rm -rf -- "$WORK"' EXIT
ENC=${ENC_VENV:-$WORK/venv}
[ -x "$ENC/bin/python" ] || { python3 -m venv "$ENC"; "$ENC/bin/pip" install -q euroncap-rating-2026==5.4.9; }
GRID=$WORK/grid.csv
"$ENC/bin/python" - > "$GRID" <<'PY'
import csv, logging, sys
logging.disable(logging.CRITICAL)
from euroncap_rating_2026 import common
from euroncap_rating_2026.crash_avoidance import matrix_processing as mp
w = csv.writer(sys.stdout)
for test, speeds, turning in (("CPNA day", (10, 20, 30, 40, 50, 60), 0),
                              ("CPLA day", (10, 20, 30, 40, 50, 60), 0),
                              ("CPTAfs & CPTAns", (10, 15, 20, 25), 1)):
    for vut in speeds:
        for i in range(701):
            tp = mp.TestPoint(row=0, col=0, color=common.PredictionColor.GREEN,
                              test_range=mp.TestRange.STANDARD,
                              attributes={"VUT speed": f"{vut} km/h"})
            c = mp.ComputedTestPoint(tp, test_name=test, value=i / 10).measured_color.value
            w.writerow([test, vut, i / 10, turning, c])
PY
.venv/bin/python - "$GRID" <<'PY'
import csv, sys
from iwb.experiments.ncap_points import colour
rows = list(csv.reader(open(sys.argv[1])))
bad = [r for r in rows if colour(float(r[1]), float(r[2]), r[3] == "1") != r[4].lower()]
print(f"{len(rows)} cells compared with euroncap-rating-2026: {len(bad)} differ")
for r in bad[:10]:
    print("  differs:", r)
sys.exit(1 if bad else 0)
PY
