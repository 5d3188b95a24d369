#!/bin/sh
# tools.bad section: a typo in a process's own scenario section (merge:, slam:, nav:, decide:,
# render:) makes `mrslam run` exit 2 with the file and the key named, before anything starts.
#   bad_section_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT"
check() {  # check NAME SECTION_LINE KEY
  scenario="$OUT/$1.yaml"
  sed "s|image: small.png|image: $SRC/scenarios/small.png|" "$SRC/scenarios/small.yaml" > "$scenario"
  echo "$2" >> "$scenario"
  status=0
  "$BIN/mrslam" run "$scenario" --quiet --time-limit 3 --out "$OUT/$1_run" > "$OUT/$1.log" 2>&1 ||
    status=$?
  [ "$status" -eq 2 ] || fail "$1: exit $status, expected 2: $(tail -3 "$OUT/$1.log")"
  grep -qF "$scenario: key '$3'" "$OUT/$1.log" || fail "$1: '$3' not named: $(cat "$OUT/$1.log")"
  [ ! -e "$OUT/$1_run" ] || fail "$1: the run started ($OUT/$1_run exists)"
}
check merge_typo "merge: {methd: paper}" "merge.methd"
check merge_nested_typo "merge: {hysteresis: {confirmations: 2}}" "merge.hysteresis.confirmations"
check slam_nested_typo "slam: {loop_closure: {min_gap: 30}}" "slam.loop_closure.min_gap"
check nav_typo "nav: {goal_tolerence: 0.3}" "nav.goal_tolerence"
check decide_value "decide: {policy: greedy}" "decide.policy"
check render_typo "render: {evry: 5}" "render.evry"
echo "PASS"
