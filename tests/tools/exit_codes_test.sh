#!/bin/sh
# tools.exit codes: `mrslam run` exits 3 when the simulator crashes or cannot be started, apart
# from the time limit's 1. The launcher is copied into a folder whose mrslam-sim segfaults,
# then into one without it.
#   exit_codes_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT/bin"
cp "$BIN/mrslam" "$OUT/bin/mrslam"
printf '#!/bin/sh\nkill -SEGV $$\n' > "$OUT/bin/mrslam-sim"
chmod +x "$OUT/bin/mrslam-sim"
run() {
  status=0
  "$OUT/bin/mrslam" run "$SRC/scenarios/small.yaml" --controller wander \
    --without slam,merge,render --time-limit 3 --quiet --out "$OUT/$1" > "$OUT/$1.log" 2>&1 ||
    status=$?
  [ "$status" -eq 3 ] || fail "$1: exit $status, expected 3: $(tail -3 "$OUT/$1.log")"
}
run crashed_sim
grep -q "the simulator failed" "$OUT/crashed_sim.log" || fail "no reason given"
rm "$OUT/bin/mrslam-sim"
run missing_sim
grep -q "cannot execute" "$OUT/missing_sim.log" || fail "no reason given"
echo "PASS"
