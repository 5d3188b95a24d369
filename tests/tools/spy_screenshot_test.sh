#!/bin/sh
# tools.spy: `mrslam spy` opens the real lcm-spy on a live run, under Xvfb. A Java agent
# (spy_probe.jar, given through JAVA_TOOL_OPTIONS so the command line is mrslam's own) waits
# until lcm-spy lists the run's channels with their mrslam types, screenshots the window,
# opens the map plugin on JADE_MAP and screenshots the drawn map; both must not be blank.
#   spy_screenshot_test.sh BIN_DIR SOURCE_DIR PROBE_JAR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; PROBE="$3"; OUT="$4"
for tool in xvfb-run java; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool not found (scripts/setup.sh)"; exit 1; }
done
rm -rf "$OUT" && mkdir -p "$OUT"
# Paced to the wall clock and long, so that it is still going however slowly lcm-spy starts.
"$BIN/mrslam" run "$SRC/scenarios/small.yaml" --controller wander --realtime 1 \
  --time-limit 600 --quiet --lcm-url "$MRSLAM_LCM_URL" --out "$OUT/run" > "$OUT/run.log" 2>&1 &
run_pid=$!
stop_run() { kill -INT "$run_pid" 2> /dev/null || true; wait "$run_pid" 2> /dev/null || true; }
trap stop_run EXIT
channels="JADE_SCAN=laser_scan_t,JADE_POSE=pose2d_cov_t,JADE_MAP=occupancy_grid_t"
channels="$channels,LUNA_ODOM=odometry_t,MARS_STATUS=robot_status_t,SIM_CLOCK=clock_tick_t"
channels="$channels,MAP_TRANSFORMS=map_transform_set_t,PARTICIPANTS=participant_t"
# SPY_TEST_GRIDS: how many maps the plugin must draw before its screenshot (default 2; more
# for the README's screenshot of a larger map).
probe_args="$OUT/spy.png;$channels;JADE_MAP;$OUT/spy_map.png;${SPY_TEST_GRIDS:-2}"
status=0
JAVA_TOOL_OPTIONS="-javaagent:$PROBE=$probe_args" \
  xvfb-run -a -s "-screen 0 1280x1024x24" "$BIN/mrslam" spy --lcm-url "$MRSLAM_LCM_URL" \
  > "$OUT/spy.log" 2>&1 || status=$?
cat "$OUT/spy.log"
grep -q "SPY_PROBE OK" "$OUT/spy.log" || status=1
[ -s "$OUT/spy.png" ] && [ -s "$OUT/spy_map.png" ] || status=1
if [ "$status" -ne 0 ]; then echo "FAIL: mrslam spy exited $status"; tail -20 "$OUT/run.log"; fi
exit "$status"
