#!/usr/bin/env bash
# Tension limits and tilt benchmarks (crates/cablerank-bench/benches/limits.rs), printed as a table:
# operation, median, target.   bench/limits.sh
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
source scripts/env.sh
target="${CARGO_TARGET_DIR:-$repo/target}"
cargo bench -p cablerank-bench --bench limits >/dev/null 2>&1 || { echo "bench/limits.sh: cargo bench failed" >&2; exit 1; }
printf '| operation | median | target |\n|---|---|---|\n'
for id in "rank with limits [0.5, 8] at (0,1,2)|< 20 ms" "rank --index-only with limits [0.5, 8] at (0,1,2)|-" "rank --tilt 0.035 at (0,1,2)|< 200 ms" "rank --rotation-index at (0,1,2)|-"; do
    name="${id%%|*}"; goal="${id##*|}"
    dir="$target/criterion/$name"
    f="$dir/new/estimates.json"
    if [[ -f "$f" ]]; then
        ns=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['median']['point_estimate'])" "$f")
        t=$(awk -v x="$ns" 'BEGIN { if (x < 1e6) printf "%.2f µs", x/1e3; else if (x < 1e9) printf "%.2f ms", x/1e6; else printf "%.3f s", x/1e9 }')
    else
        t="? (no estimates in $dir)"
    fi
    printf '| %s | %s | %s |\n' "$name" "$t" "$goal"
done
