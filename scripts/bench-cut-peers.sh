#!/usr/bin/env bash
# The cut benchmark side by side with its peers, on the same inputs in one run:
# our cut with caps, the one-pass floor and CGAL's clip (Google Benchmark), and
# Blender 3.4's bisect + fill (installed from Debian when missing).
# Usage: scripts/bench-cut-peers.sh BUILD_DIR   (times in milliseconds, 3 significant digits)
set -euo pipefail
build_dir=${1:-build/default}
if ! command -v blender >/dev/null; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends blender
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ARCHCOLLAGE_BENCH_EXPORT="$work/inputs" "$build_dir/tests/archcollage_bench" \
  --benchmark_filter='^Cut/(floor|caps|cgal_clip)/' --benchmark_format=json >"$work/ours.json"
blender --background --factory-startup --python "$(dirname "$0")/../tests/bench/peers/blender_cut.py" \
  -- "$work/inputs" 2>/dev/null | grep '^{' >"$work/blender.jsonl" || true
python3 - "$work/ours.json" "$work/blender.jsonl" <<'PY'
import json, sys
ours = json.load(open(sys.argv[1]))
rows = {}
for b in ours["benchmarks"]:
    if b.get("error_occurred"):
        kind, name = b["name"].split("/")[1:3]
        rows.setdefault(name, {})[kind] = None
        continue
    kind, name = b["name"].split("/")[1:3]
    rows.setdefault(name, {})[kind] = b["cpu_time"]
for line in open(sys.argv[2]):
    b = json.loads(line)
    rows.setdefault(b["name"], {})["blender"] = b["ms"] if b["ok"] else None
def f(v): return "fails" if v is None else ("-" if v == "" else f"{v:.3g}")
print(f"{'input':40} {'floor':>8} {'caps':>8} {'CGAL clip':>10} {'Blender':>9} {'vs floor':>8} {'vs faster peer':>14}")
for name, r in rows.items():
    caps, floor = r.get("caps"), r.get("floor")
    peers = [v for v in (r.get("cgal_clip"), r.get("blender")) if v]
    ratio_floor = f"{caps / floor:.1f}x" if caps and floor else "-"
    ratio_peer = f"{min(peers) / caps:.1f}x" if caps and peers else "-"
    print(f"{name:40} {f(floor):>8} {f(caps):>8} {f(r.get('cgal_clip', '')):>10} {f(r.get('blender', '')):>9} "
          f"{ratio_floor:>8} {ratio_peer:>14}")
PY
