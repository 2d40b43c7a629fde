#!/usr/bin/env bash
# The robustness-map benchmark of issue 7: the example robot at z = 2 over x in [-6, 6],
# y in [-4, 4], 121 x 81 = 9801 certified poses (criterion 1, index only, tol 1e-9).
# Prints a markdown table: the CLI with 1 and 2 rayon threads, and, when the Python package
# and dask[distributed] are importable by $PYTHON, cablerank.map on a dask LocalCluster of
# 2 worker processes (1 thread each).
#
#   bench/map.sh
#
# Honours CARGO_TARGET_DIR (default <repo>/target), RUSTFLAGS (default scripts/env.sh) and
# PYTHON (default python3).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/cli.sh"
args=(map examples/merlet2015-8cable.toml --z 2 --x=-6:6:121 --y=-4:4:81)

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| run | wall time | points |"
echo "|---|---|---|"
for t in 1 2; do
    s=$(date +%s.%N)
    out=$(RAYON_NUM_THREADS=$t "$bin" "${args[@]}")
    e=$(date +%s.%N)
    pts=$(echo "$out" | sed -n 's/^status: \([0-9]*\) ok.*/\1 ok/p')
    printf '| `RAYON_NUM_THREADS=%s cablerank %s` | %.1f s | %s |\n' "$t" "${args[*]}" "$(echo "$e - $s" | bc)" "$pts"
done

PY="${PYTHON:-python3}"
if "$PY" -c "import cablerank, dask.distributed" 2>/dev/null; then
    RAYON_NUM_THREADS=1 "$PY" bench/map_dask.py
else
    echo "(dask run skipped: $PY cannot import cablerank and dask.distributed)"
fi
