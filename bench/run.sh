#!/usr/bin/env bash
# Run the criterion benchmarks of the core (crates/cablerank-bench/benches/bench.rs) and print a
# markdown table: operation, median time, boxes processed (criterion 1), notes.
#
#   bench/run.sh                 # everything (~1.5 min once built)
#   bench/run.sh rank_0_1_2      # a criterion filter
#
# Honours CARGO_TARGET_DIR (default: <repo>/target) and RUSTFLAGS (default: scripts/env.sh,
# i.e. haswell, plus avx512f when the CPU has it; CABLERANK_PORTABLE=1 for plain haswell).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
# the shared build settings (CPU baseline haswell, + avx512f where available)
source scripts/env.sh
target="${CARGO_TARGET_DIR:-$repo/target}"
crit="$target/criterion"

# JSON is read with python3 (always there: the Python package needs it).
jq() { # jq -r FILTER FILE, for the few filters used here
    python3 - "$2" "$3" <<'PY'
import json, sys
flt, path = sys.argv[1], sys.argv[2]
v = json.load(open(path))
expr = flt.strip()
parts = [p.strip() for p in expr.split('|')]
def get(v, p):
    p = p.lstrip('.')
    for k in [k for k in p.replace('[', '.[').split('.') if k]:
        v = v[int(k[1:-1])] if k.startswith('[') else v[k]
    return v
v = get(v, parts[0])
for p in parts[1:]:
    if p == 'map(tostring)': v = [str(x) for x in v]
    elif p.startswith('join('): v = p[6:-2].join(v)
if isinstance(v, bool): v = str(v).lower()
print(v)
PY
}

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if ! cargo bench -p cablerank-bench --bench bench -- "$@" >"$log" 2>&1; then
    cat "$log" >&2
    echo "bench/run.sh: cargo bench failed" >&2
    exit 1
fi
grep -E '^(cablerank/|\s+time:)' "$log" | sed 's/^/    /' || true

summary="$crit/cablerank-summary.json"

fmt_ns() { # nanoseconds -> human
    awk -v x="$1" 'BEGIN { if (x < 1e3) printf "%.0f ns", x; else if (x < 1e6) printf "%.2f µs", x/1e3; else if (x < 1e9) printf "%.2f ms", x/1e6; else printf "%.3f s", x/1e9 }'
}
median() { # bench id -> median in ns, or empty
    local f="$crit/cablerank/$1/new/estimates.json"
    [[ -f "$f" ]] && jq -r '.median.point_estimate' "$f" || true
}
field() { [[ -f "$summary" ]] && jq -r "$1" "$summary" || echo "?"; }
sci() { awk -v x="$1" 'BEGIN { printf "%.1e", x }'; }

echo
echo "| operation | median time | boxes processed | notes |"
echo "|---|---|---|---|"
row() { # id, label, boxes, notes
    local m; m="$(median "$1")"
    [[ -z "$m" ]] && return 0
    echo "| $2 | $(fmt_ns "$m") | $3 | $4 |"
}
m28="$(median enumerate_28_ccs_0_1_2)"
per_cc=""
[[ -n "$m28" ]] && per_cc="$(fmt_ns "$(awk -v x="$m28" 'BEGIN{print x/28}')") per CC"
row enumerate_28_ccs_0_1_2 "certified enumeration, 28 CCs, example robot at (0,1,2)" "–" "$per_cc; target < 20 µs for all 28"
row rank_0_1_2 "criterion 1, all valid CCs at (0,1,2), tol 1e-9" "$(field '.rank_0_1_2.boxes')" "$(field '.rank_0_1_2.valid_ccs') valid CCs, all certified: $(field '.rank_0_1_2.all_certified'); target < 10 ms"
row rank_index_only_0_1_2 "criterion 1, index only (--index-only), all valid CCs at (0,1,2)" "$(field '.rank_index_only_0_1_2.boxes')" "$(field '.rank_index_only_0_1_2.valid_ccs') valid CCs, all certified: $(field '.rank_index_only_0_1_2.all_certified'); same index enclosures"
row rank_1_0_2 "criterion 1, all valid CCs at (1,0,2), tol 1e-9" "$(field '.rank_1_0_2.boxes')" "$(field '.rank_1_0_2.valid_ccs') valid CCs, all certified: $(field '.rank_1_0_2.all_certified')"
row float_rays_one_cc_0_1_2 "float baseline: ray sampling, CC $(field '.float_baseline.cc | map(tostring) | join(",")') at (0,1,2)" "–" "$(field '.float_baseline.directions') rays, step $(field '.float_baseline.step') m, bisection $(field '.float_baseline.bisection'); index $(field '.float_baseline.index_float') vs certified $(field '.float_baseline.index_certified[0]'): error $(sci "$(field '.float_baseline.index_error')") m; worst condition error $(sci "$(field '.float_baseline.worst_condition_error')") m"
row rank_random12 "criterion 1, all valid CCs, 12-cable random robot (924 CCs)" "$(field '.rank_random12.boxes')" "$(field '.rank_random12.valid_ccs') valid CCs, all certified: $(field '.rank_random12.all_certified')"
row surface_index_disk_cc_345678 "criterion 1 over the disk of radius 0.4, centre (1,0,2), z = 2, CC $(field '.surface_index_disk.cc | map(tostring) | join(",")'), tol 1e-9" "$(field '.surface_index_disk.boxes')" "certified: $(field '.surface_index_disk.certified'); index [$(field '.surface_index_disk.index[0]'), $(field '.surface_index_disk.index[1]')] m; includes the validity check on the whole disk; target < 1 s"
mfma="$(median interval_mul_add_x1000)"
[[ -n "$mfma" ]] && echo "| interval multiply-add (\`a*b + c*d\`, dependent chain) | $(fmt_ns "$(awk -v x="$mfma" 'BEGIN{print x/1000}')") per step | – | 1000 steps: $(fmt_ns "$mfma") |"
echo
echo "RUSTFLAGS: ${RUSTFLAGS:-}"
echo "machine: $(lscpu 2>/dev/null | sed -n 's/^Model name:\s*//p' | head -1), $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
