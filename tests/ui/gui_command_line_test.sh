#!/bin/bash
# The GUI's command line: a screenshot path that is no image file is refused before the run and
# the file there is left as it was; a good one is written; a NaN time and an unknown language are
# refused.
# Usage: gui_command_line_test.sh FINGERJOINT_BINARY SCRATCH_DIR
set -u
gui=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" || exit 1
export QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME=$dir/config XDG_DATA_HOME=$dir/data
fail() { echo "FAIL: $*"; exit 1; }

printf 'calibration_format: keep me\n' > "$dir/calibration.yaml"
timeout 60 "$gui" --demo --quit-after 1 --screenshot "$dir/calibration.yaml" 2> "$dir/err1"
rc=$?
[ $rc -eq 2 ] || fail "a .yaml screenshot path gave exit code $rc, not 2"
grep -q "not an image file name" "$dir/err1" || fail "no reason given: $(cat "$dir/err1")"
[ "$(cat "$dir/calibration.yaml")" = "calibration_format: keep me" ] || fail "the .yaml file was changed"

timeout 60 "$gui" --demo --quit-after 1 --screenshot "$dir/shot.png" 2> "$dir/err2"
rc=$?
[ $rc -eq 0 ] || fail "a good screenshot gave exit code $rc: $(cat "$dir/err2")"
head -c 8 "$dir/shot.png" | od -An -tx1 | grep -q "89 50 4e 47" || fail "shot.png is no PNG"

timeout 60 "$gui" --demo --quit-after nan 2> "$dir/err3"
rc=$?
[ $rc -eq 2 ] || fail "--quit-after nan gave exit code $rc, not 2"
timeout 60 "$gui" --language xx --demo --quit-after 1 2> "$dir/err4"
rc=$?
[ $rc -eq 2 ] || fail "--language xx gave exit code $rc, not 2"
grep -q "no such translation" "$dir/err4" || fail "no reason given: $(cat "$dir/err4")"
echo "PASS"
