#!/usr/bin/env bash
# The certified-workspace benchmarks of issue 16, on the example robot (28 CCs):
#   - the 12 m x 8 m slice at z = 2 (x -6:6, y -4:4) at 1 cm resolution;
#   - the whole frame's volume (the anchors' rectangle, z 0.5 to 5) at 5 cm;
#   - the point map 121 x 81 (bench/map.sh's grid);
#   - the acceptance test: 10^6 random points against the 1 cm cells (float oracle).
# Prints a markdown table. Threads: RAYON_NUM_THREADS (default 2).
#
#   bench/workspace.sh            # all
#   bench/workspace.sh slice      # one of: slice, volume, map, sampling
#
# Honours CARGO_TARGET_DIR (default <repo>/target) and RUSTFLAGS (default scripts/env.sh).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/cli.sh"
export RAYON_NUM_THREADS="${RAYON_NUM_THREADS:-2}"
what="${1:-all}"
robot=examples/merlet2015-8cable.toml

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average before: $(cut -d' ' -f1-3 /proc/loadavg), RAYON_NUM_THREADS=$RAYON_NUM_THREADS"
echo
echo "| run | wall time | result |"
echo "|---|---|---|"
run() {
    local name="$1"; shift
    local s e out
    s=$(date +%s.%N)
    out=$("$@" --json)
    e=$(date +%s.%N)
    local res
    res=$(echo "$out" | python3 -c '
import json, sys
d = json.load(sys.stdin)
m = "area" if d["region"]["dims"] == 2 else "volume"
share = max(c["boundary_share"] for c in d["configurations"])
print(f"{d[\"cells\"]} cells, largest boundary share {100 * share:.3f}%, complete {d[\"complete\"]}")
' 2>/dev/null || echo "?")
    printf '| %s: `cablerank %s` | %.1f s | %s |\n' "$name" "${*:2}" "$(echo "$e - $s" | bc)" "$res"
}
if [ "$what" = all ] || [ "$what" = slice ]; then
    run "slice 12 m x 8 m at 1 cm" "$bin" workspace "$robot" --z 2 --x=-6:6 --y=-4:4 --resolution 0.01
fi
if [ "$what" = all ] || [ "$what" = volume ]; then
    run "frame volume at 5 cm" "$bin" workspace "$robot" --zrange 0.5:5 --resolution 0.05
fi
if [ "$what" = all ] || [ "$what" = map ]; then
    s=$(date +%s.%N)
    out=$("$bin" map "$robot" --z 2 --x=-6:6:121 --y=-4:4:81)
    e=$(date +%s.%N)
    printf '| point map 121 x 81: `cablerank map %s --z 2 --x=-6:6:121 --y=-4:4:81` | %.1f s | %s |\n' "$robot" "$(echo "$e - $s" | bc)" "$(echo "$out" | sed -n 's/^status: \([0-9]*\) ok.*/\1 ok/p')"
fi
if [ "$what" = all ] || [ "$what" = sampling ]; then
    s=$(date +%s.%N)
    out=$(cargo test --release -q -p cablerank --test workspace -- --ignored --nocapture acceptance 2>&1 | grep -E "verdicts compared|test result")
    e=$(date +%s.%N)
    printf '| 10^6 random points vs the 1 cm cells (`cargo test --release -p cablerank --test workspace -- --ignored acceptance`) | %.1f s | %s |\n' "$(echo "$e - $s" | bc)" "$(echo "$out" | tr '\n' ' ')"
fi
