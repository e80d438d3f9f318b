#!/usr/bin/env bash
# Runs each libFuzzer target for a set time: scripts/run-fuzz.sh BUILD SECONDS TARGET...
# Seeds come from fuzz/corpus/TARGET (read only); what the fuzzer adds goes to
# BUILD/corpus/TARGET, crashes and their inputs to BUILD/findings/. Exits
# non-zero when any target found something.
set -u
build=$1
seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$build/findings"
failed=0
for target in "$@"; do
  mkdir -p "$build/corpus/$target"
  dict=()
  [ -f "$root/fuzz/$target.dict" ] && dict=(-dict="$root/fuzz/$target.dict")
  echo "== $target: ${seconds}s"
  # Leak checking stays on; -rss_limit_mb bounds the target (the import
  # worker is a child process with limits of its own).
  # The CPU time (user + system, the worker processes of fuzz_import
  # included) goes to the log's last line.
  if ! /usr/bin/time -a -o "$build/findings/$target.log" -f "cpu_seconds: %U user %S system" \
      "$build/fuzz/$target" "${dict[@]}" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/findings/$target-" \
      "$build/corpus/$target" "$root/fuzz/corpus/$target" >"$build/findings/$target.log" 2>&1; then
    echo "   FINDING: see $build/findings/$target.log"
    failed=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::average_exec_per_sec|cov:|^cpu_seconds" "$build/findings/$target.log" \
    | tail -4 | sed 's/^/   /'
done
exit $failed
