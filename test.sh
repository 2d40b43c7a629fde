#!/usr/bin/env bash
# Run every test: the Rust workspace (unit, integration against ../shared/data, properties,
# CLI) and the Python package (after installing it).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/env.sh
bash install.sh
PY="${PYTHON:-python3}"
# The test extras of python/pyproject.toml: pytest, dask (the map on a cluster), pandas,
# matplotlib (cablerank.plot), nbclient/nbformat/ipykernel (the example notebook).
"$PY" -m pip install --quiet --disable-pip-version-check pytest numpy pandas "dask[distributed]" matplotlib nbclient nbformat ipykernel
echo "== cargo test (release)"
cargo test --release --workspace --exclude cablerank-python
echo "== pytest"
"$PY" -m pytest -q python/tests
