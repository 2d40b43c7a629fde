# Sourced by bench/map.sh and bench/workspace.sh: moves to the repository root, takes the build
# settings of scripts/env.sh, builds the release CLI and sets $repo, $target and $bin (the binary).
# Honours CARGO_TARGET_DIR (default <repo>/target).
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
source scripts/env.sh
target="${CARGO_TARGET_DIR:-$repo/target}"
cargo build --release -q -p cablerank-cli
bin="$target/release/cablerank"
