# Sourced by install.sh, test.sh, bench/run.sh and .ci/run: the build settings every
# build of cablerank shares, so that their artifacts are reused.
#
# Rounding baseline (see docs/decisions.md): inari needs AVX2+FMA (target-cpu=haswell,
# set in .cargo/config.toml). Where the CPU also has AVX-512F, inari rounds each operation
# with embedded rounding instead of switching the MXCSR register, which is 10-40x faster
# here; we then build for the fixed baseline haswell+avx512f (never `native`). Set
# CABLERANK_PORTABLE=1 to force the plain haswell baseline, or RUSTFLAGS yourself.
if [ -z "${RUSTFLAGS:-}" ]; then
  if [ "${CABLERANK_PORTABLE:-0}" != "1" ] && grep -qw avx512f /proc/cpuinfo 2>/dev/null; then
    export RUSTFLAGS="-C target-cpu=haswell -C target-feature=+avx512f"
  else
    export RUSTFLAGS="-C target-cpu=haswell"
  fi
fi
# Where the shared test vectors are (CI lays shared/ beside the clone).
# A clone made elsewhere (e.g. in a temporary folder) looks beside the repository it was
# cloned from.
if [ -z "${CABLERANK_SHARED:-}" ]; then
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  export CABLERANK_SHARED="$here/../shared"
  if [ ! -d "$CABLERANK_SHARED" ]; then
    origin="$(git -C "$here" remote get-url origin 2>/dev/null || true)"
    if [ -n "$origin" ] && [ -d "$origin/../shared" ]; then
      export CABLERANK_SHARED="$(cd "$origin/../shared" && pwd)"
    fi
  fi
fi
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
