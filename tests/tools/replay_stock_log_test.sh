#!/bin/sh
# tools.replay: a log recorded by stock lcm-logger (no LOG.json beside it) is replayed with
# --scenario: the run id and the robots come from its messages and channel names.
#   replay_stock_log_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
fail() { echo "FAIL: $*"; exit 1; }
command -v lcm-logger > /dev/null || fail "lcm-logger not found (package liblcm-bin)"
rm -rf "$OUT" && mkdir -p "$OUT"
lcm-logger --quiet --lcm-url="$MRSLAM_LCM_URL" "$OUT/stock.lcmlog" > "$OUT/logger.out" 2>&1 &
logger_pid=$!
sleep 1  # let lcm-logger subscribe before the run starts publishing
trap 'kill "$logger_pid" 2> /dev/null || true' EXIT
"$BIN/mrslam" run "$SRC/scenarios/small.yaml" --controller wander --time-limit 20 --quiet \
  --lcm-url "$MRSLAM_LCM_URL" --run-id 4242 --out "$OUT/run" > "$OUT/run.out" 2>&1 ||
  [ $? -eq 1 ] || fail "mrslam run: $(tail -5 "$OUT/run.out")"
kill -INT "$logger_pid"; wait "$logger_pid" || true
[ ! -e "$OUT/stock.lcmlog.json" ] || fail "lcm-logger wrote no sidecar, yet one is there"

# Without --scenario the command says what it needs, exit 2.
status=0
"$BIN/mrslam" replay "$OUT/stock.lcmlog" > "$OUT/no_scenario.out" 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "replay without --scenario exited $status, expected 2"
grep -q -- "--scenario" "$OUT/no_scenario.out" || fail "no hint at --scenario: $(cat "$OUT/no_scenario.out")"

"$BIN/mrslam" replay "$OUT/stock.lcmlog" --scenario "$SRC/scenarios/small.yaml" --only merge \
  --quiet --json --out "$OUT/replay" > "$OUT/replay.out" 2> "$OUT/replay.err" ||
  fail "replay exited $?: $(tail -5 "$OUT/replay.err")"
summary=$(tail -1 "$OUT/replay.out")
echo "$summary"
echo "$summary" | grep -q '"run_id":4242' || fail "run id not inferred"
echo "$summary" | grep -q '"robots":\["Jade","Luna","Mars"\]' || fail "robots not inferred"
echo "$summary" | grep -q '"events_played":0,' && fail "nothing played"
echo "$summary" | grep -q '"outputs_recorded":0,' && fail "the merger published nothing"
# The plain summary counts robots, not the letters of their comma-joined names.
"$BIN/mrslam" replay "$OUT/stock.lcmlog" --scenario "$SRC/scenarios/small.yaml" --only merge \
  --quiet --out "$OUT/replay2" > "$OUT/replay2.out" 2>&1 || fail "second replay failed"
grep -q "into 3 robots'" "$OUT/replay2.out" || fail "summary: $(cat "$OUT/replay2.out")"
echo "PASS"
