#!/usr/bin/env bash
# Bounded fuzz run of every parser of cablerank (issue 11): each target of fuzz/ runs for
# FUZZ_SECONDS (default 30) from its seeds (fuzz/corpus/TARGET, kept in the repository) and
# the inputs of past crashes (fuzz/regressions/TARGET). A crash fails the script; libFuzzer
# writes the input to fuzz/artifacts/TARGET/: copy it to fuzz/regressions/TARGET/ (the
# ordinary `cargo test` replays it from then on, crates/cablerank/tests/fuzz_regressions.rs).
#
# cargo-fuzz needs nightly features; with the stable toolchain RUSTC_BOOTSTRAP=1 enables
# them, and --sanitizer none avoids AddressSanitizer (a nightly-only -Z flag): libFuzzer's
# coverage instrumentation (-C passes=sancov-module) is a stable flag, and Rust code is
# memory-safe, so the fuzzer looks for panics, stack overflows, aborts and hangs
# (-timeout), with -rss_limit_mb for memory. Installs cargo-fuzz when missing.
#
# The random seed is fixed (FUZZ_SEED, default 1) so that a CI run explores the same inputs
# each time; set FUZZ_SEED=0 for a fresh seed.
#
# Usage: scripts/fuzz.sh [TARGET...]     FUZZ_SECONDS=60 scripts/fuzz.sh expression
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
seconds="${FUZZ_SECONDS:-30}"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(robot_toml wirex caspr expression options)
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "fuzz.sh: installing cargo-fuzz (cargo install cargo-fuzz --locked)"
  cargo install cargo-fuzz --locked
fi
export RUSTC_BOOTSTRAP=1
# Its own target directory: the instrumented build must not evict the ordinary one.
export CARGO_TARGET_DIR="${FUZZ_TARGET_DIR:-$PWD/fuzz/target}"
cd fuzz
for t in "${targets[@]}"; do cargo fuzz build --sanitizer none --release "$t"; done
status=0
for t in "${targets[@]}"; do
  echo "fuzz.sh: $t for ${seconds} s"
  mkdir -p "corpus/$t" "regressions/$t" "artifacts/$t"
  # A scratch copy of the corpus: new inputs found in a CI run are not committed.
  work="$(mktemp -d)"
  cp -r "corpus/$t/." "$work/"
  if ! cargo fuzz run --sanitizer none --release "$t" "$work" "regressions/$t" -- \
      -max_total_time="$seconds" -seed="${FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -artifact_prefix="artifacts/$t/" -print_final_stats=1; then
    echo "fuzz.sh: $t FAILED: the crashing input is in fuzz/artifacts/$t/" >&2
    status=1
  fi
  rm -rf "$work"
done
exit $status
