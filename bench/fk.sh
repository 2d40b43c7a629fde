#!/usr/bin/env bash
# Forward kinematics (issue 14): one timed run of each case with the release CLI, printed
# as a table (case, seconds, complete, equilibria, boxes, target).   bench/fk.sh
# Single runs: the long cases take minutes; the criterion benches of the short ones are in
# crates/cablerank-bench/benches/fk.rs (`cargo bench -p cablerank-bench --bench fk`).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
source scripts/env.sh
cargo build --release -p cablerank-cli >/dev/null 2>&1 || { echo "bench/fk.sh: cargo build failed" >&2; exit 1; }
bin="${CARGO_TARGET_DIR:-$repo/target}/release/cablerank"
robot=examples/merlet2015-8cable.toml
from="--from-pose 0,1,2 --cc 3,4,5,6,7,8 --slack 0.05"
limit="${FK_TIME_LIMIT:-120}"
printf '| case | seconds | complete | equilibria | boxes | target |\n|---|---|---|---|---|---|\n'
run() {
    local name="$1" goal="$2"; shift 2
    "$bin" fk "$@" --json --time-limit "$limit" > /tmp/fk_bench.json
    python3 - "$name" "$goal" <<'PY'
import json, sys
d = json.load(open("/tmp/fk_bench.json"))
print(f"| {sys.argv[1]} | {d['seconds']:.2f} | {d['complete']} | {len(d.get('equilibria', d.get('solutions', [])))} | {d['boxes']} | {sys.argv[2]} |")
PY
}
run "paper case, within 0.05 m and 0.1 rad of (0,1,2)" "-" $robot $from --region -0.05:0.05,0.95:1.05,1.95:2.05 --max-rotation 0.1
run "paper case, within 0.1 m and 0.2 rad" "-" $robot $from --region -0.1:0.1,0.9:1.1,1.9:2.1 --max-rotation 0.2
run "paper case, within 0.2 m and 0.3 rad" "-" $robot $from --region -0.2:0.2,0.8:1.2,1.8:2.2 --max-rotation 0.3
run "paper case, whole region, all of SO(3) (limit ${limit} s)" "complete < 60 s" $robot $from
