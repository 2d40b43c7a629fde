#!/usr/bin/env bash
# Shared by bench/limits.sh and bench/uncertain.sh: runs one criterion bench of
# crates/cablerank-bench and prints its medians as a markdown table (operation, median, target).
#
#   bench/criterion_table.sh SCRIPT BENCH "name|target" ...
#
# SCRIPT names the caller in the error message; each "name|target" is a criterion benchmark id
# and its target ("-" for none). Honours CARGO_TARGET_DIR (default <repo>/target).
set -euo pipefail
script="$1" bench="$2"; shift 2
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
source scripts/env.sh
target="${CARGO_TARGET_DIR:-$repo/target}"
cargo bench -p cablerank-bench --bench "$bench" >/dev/null 2>&1 || { echo "$script: cargo bench failed" >&2; exit 1; }
printf '| operation | median | target |\n|---|---|---|\n'
for id in "$@"; do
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
