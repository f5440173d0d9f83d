#!/usr/bin/env bash
# LeakSanitizer with the repository's suppressions fails a leak in our code
# and passes the Vulkan driver's own leaks (issue 25):
#   leak_check_test.sh LEAK_PROBE SUPPRESSIONS_FILE
# Runs tests/sanitizers/leak_probe.cpp in each of its modes with the options
# tools/test-sanitizers.sh uses.
set -u
probe=$1
suppressions=$2
export SDFC_DEVICE=cpu
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS="suppressions=$suppressions:print_suppressions=1"
failures=0
log=$(mktemp)
trap 'rm -f "$log"' EXIT

run() {  # run MODE: the probe's exit status, its output in $log
  "$probe" "$1" > "$log" 2>&1
}

expect_clean() {
  if run "$1"; then
    echo "ok: '$1' exits 0 with leak checking on"
    # What the suppressions absorbed, so a log shows the driver's leak was there.
    sed -n '/Suppressions used:/,/^-*$/p' "$log"
  else
    echo "FAIL: '$1' should pass leak checking; it exited $?:"
    cat "$log"
    failures=$((failures + 1))
  fi
}

expect_driver_leak_suppressed() {
  if ! run "$1"; then
    echo "FAIL: '$1' leaks only inside lavapipe, which the suppressions should absorb; it exited $?:"
    cat "$log"
    failures=$((failures + 1))
  elif grep -A3 "Suppressions used:" "$log" | grep -q "libvulkan_lvp.so"; then
    # Without keep_loaded_libraries_resident() the driver's frames have no
    # module name by exit, no suppression matches, and this fails (issue 25).
    echo "ok: '$1' exits 0, its leak matched by libvulkan_lvp.so"
  else
    echo "FAIL: '$1' exited 0 but no suppression for libvulkan_lvp.so was used (did the driver leak?):"
    cat "$log"
    failures=$((failures + 1))
  fi
}

expect_leak_reported() {
  if run "$1"; then
    echo "FAIL: '$1' leaks 200 bytes in our code but exited 0:"
    cat "$log"
    failures=$((failures + 1))
  elif grep -q "ERROR: LeakSanitizer: detected memory leaks" "$log" && grep -q "leak_on_purpose" "$log"; then
    echo "ok: '$1' fails, LeakSanitizer names leak_on_purpose"
  else
    echo "FAIL: '$1' failed, but not with a leak report naming leak_on_purpose:"
    cat "$log"
    failures=$((failures + 1))
  fi
}

expect_clean clean
expect_leak_reported leak
expect_clean render                    # a validated render leaks nothing we do not suppress
expect_driver_leak_suppressed driver-leak  # a leak inside the driver passes...
expect_leak_reported render-then-leak      # ...and ours still fails with the driver loaded and pinned

echo "$((5 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
