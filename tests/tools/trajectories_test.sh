#!/bin/sh
# tools.trajectories: a run writes TUM trajectories whose ATE equals report.json's
# (check_trajectories.py recomputes it).
#   trajectories_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
rm -rf "$OUT"
"$BIN/mrslam" run "$SRC/scenarios/small.yaml" --controller wander --without merge,render \
  --time-limit 20 --quiet --out "$OUT" > "$OUT.log" 2>&1 || [ $? -eq 1 ] ||
  { tail "$OUT.log"; echo "FAIL: mrslam run"; exit 1; }
exec python3 "$SRC/tests/tools/check_trajectories.py" "$OUT"
