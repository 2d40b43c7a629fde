#!/usr/bin/env bash
# Run every test: the Rust workspace (unit, integration against ../shared/data, properties,
# CLI) and the Python package (after installing it).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/env.sh
SECONDS=0
bash install.sh
echo "== install.sh: ${SECONDS} s"
PY="${PYTHON:-python3}"
# The test extras of python/pyproject.toml: pytest, dask (the map on a cluster), pandas,
# matplotlib (cablerank.plot), nbclient/nbformat/ipykernel (the example notebook).
"$PY" -m pip install --quiet --disable-pip-version-check pytest numpy pandas "dask[distributed]" matplotlib nbclient nbformat ipykernel
# pytest needs only the installed package: it runs beside cargo test, whose long single tests
# leave a core idle for minutes on a 2-core machine; its output is printed when both are done.
pylog="$(mktemp)"
trap 'rm -f "$pylog"; [ -n "${pypid:-}" ] && kill "$pypid" 2>/dev/null || true' EXIT
"$PY" -m pytest -q python/tests >"$pylog" 2>&1 &
pypid=$!
echo "== cargo test (release), pytest beside it (${SECONDS} s)"
# The whole workspace but the benchmarks: cablerank-python has no Rust tests (pytest below) but is
# selected so that the shared dependencies get the features of the wheel install.sh just built,
# and cargo reuses that build of the core and the CLI instead of compiling them again.
rc=0
cargo test --release --workspace --exclude cablerank-bench || rc=$?
echo "== cargo test done (${SECONDS} s); pytest"
pyrc=0
wait "$pypid" || pyrc=$?
pypid=
cat "$pylog"
echo "== pytest done (${SECONDS} s)"
[ "$rc" = 0 ] || { echo "test.sh: cargo test failed" >&2; exit "$rc"; }
[ "$pyrc" = 0 ] || { echo "test.sh: pytest failed" >&2; exit "$pyrc"; }
