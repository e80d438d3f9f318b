#!/usr/bin/env bash
# Runs ctest in BUILD_DIR with a private Xvfb display, so window tests run on
# machines without a screen. Extra arguments go to ctest.
#
# Xvfb picks a free display number itself (-displayfd), so several test runs
# on one machine never fight over a display, as xvfb-run -a's guess can.
set -euo pipefail
build_dir=$1; shift
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
display_file=$(mktemp)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$display_file" 2>/dev/null &
xvfb_pid=$!
trap 'kill $xvfb_pid 2>/dev/null || true; rm -f "$display_file"' EXIT
for _ in $(seq 100); do
  [ -s "$display_file" ] && break
  sleep 0.1
done
if [ ! -s "$display_file" ]; then
  if [ "${CI:-}" = true ]; then
    echo "run-tests: Xvfb did not start; under CI the window tests must run, so this fails" >&2
    exit 1
  fi
  echo "run-tests: Xvfb did not start; window tests will skip" >&2
  unset DISPLAY
else
  export DISPLAY=":$(head -n1 "$display_file")"
fi
ctest --test-dir "$build_dir" --output-on-failure -j 2 "$@"
