#!/bin/sh
# tools.json: `run --json` and `experiment --json` print their summary as one JSON object,
# alone on stdout; run exits 1 at the time limit.
#   json_summary_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT"
# One JSON object on one line, with these keys (python3 -c, Debian's python3).
check_json() {
  [ "$(wc -l < "$1")" -eq 1 ] || fail "$1: stdout is not one line: $(head -c 400 "$1")"
  python3 -c 'import json, sys
summary = json.load(open(sys.argv[1]))
missing = [key for key in sys.argv[2:] if key not in summary]
sys.exit("missing keys: %s" % missing if missing else 0)' "$@" || fail "$1: $(cat "$1")"
}
status=0
"$BIN/mrslam" run "$SRC/scenarios/small.yaml" --controller wander --without merge,render \
  --time-limit 3 --json --out "$OUT/run" > "$OUT/run.json" 2> "$OUT/run.err" || status=$?
[ "$status" -eq 1 ] || fail "run exited $status, expected 1 (time limit): $(tail -3 "$OUT/run.err")"
check_json "$OUT/run.json" end_reason exit_code report sim_time_s coverage
grep -q '"end_reason":"time_limit"' "$OUT/run.json" || fail "end_reason: $(cat "$OUT/run.json")"
grep -q '"exit_code":1' "$OUT/run.json" || fail "exit_code: $(cat "$OUT/run.json")"

"$BIN/mrslam" experiment "$SRC/scenarios/small.yaml" --robots 1 --trials 1 --time-limit 3 \
  --json --out "$OUT/experiment" > "$OUT/experiment.json" 2> "$OUT/experiment.err" ||
  fail "experiment exited $?: $(tail -3 "$OUT/experiment.err")"
check_json "$OUT/experiment.json" rows runs failed_runs table plot
grep -q '"team":"Jade"' "$OUT/experiment.json" || fail "no Jade row: $(cat "$OUT/experiment.json")"
echo "PASS"
