#!/usr/bin/env bash
# Criterion 3 on carriers (issue 12, carrier12): the paper's circle and disk of radius 0.4
# around (1, 0, 2), CC [3..8], the paper's bounds, by the CLI (release build), with the CPU
# user time of each run. Targets: decided (robust, or not robust with a witness), < 60 s on
# 2 cores (carrier12b: the circle and the disk are not robust, decided by the witness scan in
# 0.06 s / 0.14 s user; with half the bounds the whole circle is robust, about 14 s user).
#   bench/uncertain_carrier.sh [MAX_BOXES]   (default: the command's own budget)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=target/release/cablerank
[ -x "$bin" ] || cargo build --release -p cablerank-cli
budget=()
[ $# -ge 1 ] && budget=(--max-boxes "$1")
common=(--cc 3,4,5,6,7,8 --dA 0.005 --dB 0.001 --drho 0.005 "${budget[@]}")
for shape in "--circle 1,0,2,0.4" "--circle 1,0,2,0.4 --t 0:0.3" "--disk 1,0,2,0.4"; do
    # shellcheck disable=SC2086
    /usr/bin/time -f "    %U s user, %e s wall" "$bin" uncertain examples/merlet2015-8cable.toml $shape "${common[@]}" \
        | sed -n '2p;/direct/p' | cut -c1-400
    echo "  ($shape)"
done
# the whole circle with half the bounds: robust (the cover's own cost)
/usr/bin/time -f "    %U s user, %e s wall" "$bin" uncertain examples/merlet2015-8cable.toml --circle 1,0,2,0.4 \
    --cc 3,4,5,6,7,8 --dA 0.0025 --dB 0.0005 --drho 0.0025 "${budget[@]}" | sed -n '2p;/direct/p' | cut -c1-400
echo "  (--circle 1,0,2,0.4, half the bounds)"
