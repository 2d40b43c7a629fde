#!/usr/bin/env bash
# Tension limits and tilt benchmarks (crates/cablerank-bench/benches/limits.rs), printed as a table:
# operation, median, target.   bench/limits.sh
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/criterion_table.sh" bench/limits.sh limits \
    "rank with limits [0.5, 8] at (0,1,2)|< 20 ms" "rank --index-only with limits [0.5, 8] at (0,1,2)|-" "rank --tilt 0.035 at (0,1,2)|< 200 ms" "rank --rotation-index at (0,1,2)|-"
