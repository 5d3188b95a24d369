#!/bin/sh
# tools.logplayer: stock lcm-logplayer playing a `mrslam run --log` log drives `mrslam monitor`
# as the live run did: every robot shows up in operation, with its channels.
#   logplayer_monitor_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
fail() { echo "FAIL: $*"; exit 1; }
command -v lcm-logplayer > /dev/null || fail "lcm-logplayer not found (package liblcm-bin)"
rm -rf "$OUT" && mkdir -p "$OUT"
"$BIN/mrslam" run "$SRC/scenarios/small.yaml" --controller wander --time-limit 15 --quiet \
  --lcm-url "$MRSLAM_LCM_URL" --log "$OUT/run.lcmlog" --out "$OUT/run" > "$OUT/run.out" 2>&1 ||
  [ $? -eq 1 ] || fail "mrslam run: $(tail -5 "$OUT/run.out")"
[ -s "$OUT/run.lcmlog" ] || fail "no log written"

"$BIN/mrslam" monitor --plain --period 1 --lcm-url "$MRSLAM_LCM_URL" > "$OUT/monitor.out" 2>&1 &
monitor_pid=$!
trap 'kill "$monitor_pid" 2> /dev/null || true' EXIT
sleep 1  # let the monitor subscribe before the first message
# Played twice over, so that the monitor has seen full periods of it however it was scheduled.
for pass in 1 2; do
  lcm-logplayer --lcm-url="$MRSLAM_LCM_URL" "$OUT/run.lcmlog" > "$OUT/player$pass.out" 2>&1 ||
    fail "lcm-logplayer: $(cat "$OUT/player$pass.out")"
done
sleep 1.5  # the monitor prints once a second: let it print the last period
kill -INT "$monitor_pid"; wait "$monitor_pid" || true
tail -40 "$OUT/monitor.out"
for robot in Jade Luna Mars; do
  grep -q "robot $robot: state operation" "$OUT/monitor.out" || fail "$robot not seen in operation"
done
for channel in JADE_SCAN LUNA_ODOM MARS_POSE SIM_CLOCK; do
  grep -q "$channel" "$OUT/monitor.out" || fail "channel $channel not listed"
done
echo "PASS"
