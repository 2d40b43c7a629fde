#!/usr/bin/env bash
# Criterion 3 benchmarks (crates/cablerank-bench/benches/uncertain.rs), printed as a table:
# operation, median, target.   bench/uncertain.sh
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/criterion_table.sh" bench/uncertain.sh uncertain \
    "uncertain paper case [3..8] at (0,1,2)|< 0.2 s" "uncertain not robust [3..8] at (-0.43,0.40,1.994)|-" "uncertain margins of every valid CC at (0,1,2)|< 10 s" "uncertain paper case tightened 1000 boxes|-"
