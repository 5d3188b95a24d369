#!/bin/sh
# tools.run exits non-zero naming the output it cannot write: an --out below a regular file,
# and files of the output folder that cannot be created because a directory or a file stands
# where they go (unlike permissions, this stops root too).
#   output_errors_test.sh BIN_DIR SOURCE_DIR OUT_DIR   (inside tools/netns-run)
set -eu
BIN="$1"; SRC="$2"; OUT="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT"
# run NAME EXPECTED_EXIT PATH_IN_MESSAGE: a short run into $OUT/NAME.
run() {
  status=0
  log="$OUT/$(echo "$1" | tr / _).log"
  "$BIN/mrslam" run "$SRC/scenarios/small.yaml" --controller wander \
    --without slam,merge,render --time-limit 2 --quiet --out "$OUT/$1" > "$log" 2>&1 ||
    status=$?
  [ "$status" -eq "$2" ] || fail "$1: exit $status, expected $2: $(tail -3 "$log")"
  grep -Eq "mrslam run: (.*cannot.*$3|$3.*cannot)" "$log" ||
    fail "$1: no message naming $3: $(tail -3 "$log")"
}
touch "$OUT/a_file"
run a_file/run 2 "$OUT/a_file/run"
mkdir -p "$OUT/report_is_a_folder/report.json"
run report_is_a_folder 4 "$OUT/report_is_a_folder/report.json"
mkdir -p "$OUT/csv_is_a_folder/coverage.csv"
run csv_is_a_folder 4 "$OUT/csv_is_a_folder/coverage.csv"
for file in coverage.png report.md; do
  mkdir -p "$OUT/${file}_is_a_folder/$file"
  run "${file}_is_a_folder" 4 "$OUT/${file}_is_a_folder/$file"
done
mkdir -p "$OUT/maps_is_a_file" && touch "$OUT/maps_is_a_file/maps"
run maps_is_a_file 4 "$OUT/maps_is_a_file/maps"
echo "PASS"
