#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (gtest unit tests and rostest integration
# tests), ending with catkin_test_results' pass/fail summary. Exit status: non-zero on any failure.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

install_deps
build
rm -rf "$WS/build/test_results"
log "running tests"
set +e
(cd "$WS" && catkin_make run_tests -j1 2>&1) | tail -n 400
source_ws
log "summary"
catkin_test_results --verbose "$WS/build/test_results" > "$WS/test_summary.txt" 2>&1
rc=$?
grep -v '^\s*$' "$WS/test_summary.txt" | grep -v -E '^Skipping' | tail -n 200
exit $rc
