#!/usr/bin/env bash
# Install cablerank on this machine: the system packages a new machine lacks, then the
# Python package (API + the `cablerank` command), built from source with maturin.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/env.sh

need=()
# inari's gmp feature links the distribution's GMP and MPFR (gmp-mpfr-sys, use-system-libs).
[ -e /usr/include/gmp.h ] || [ -e /usr/include/x86_64-linux-gnu/gmp.h ] || need+=(libgmp-dev)
[ -e /usr/include/mpfr.h ] || need+=(libmpfr-dev)
command -v cc >/dev/null 2>&1 || need+=(build-essential)
ls /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf >/dev/null 2>&1 || need+=(fonts-dejavu-core)  # text of --plot FILE.png
# Wanted, not needed: headless Chromium renders `cablerank report` pages in the tests
# (python/tests/test_report.py; skipped without it, except in CI).
want=()
command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1 || want+=(chromium)
if [ ${#need[@]} -gt 0 ] || [ ${#want[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "install.sh: installing ${need[*]} ${want[*]} (apt)"
    apt-get update -qq >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" "${want[@]}" >/dev/null
  elif [ ${#need[@]} -gt 0 ]; then
    echo "install.sh: please install: ${need[*]}" >&2; exit 1
  else
    echo "install.sh: note: ${want[*]} is not installed (the report's rendering test will be skipped)"
  fi
fi
command -v cargo >/dev/null 2>&1 || { echo "install.sh: a Rust toolchain (cargo) is needed: https://rustup.rs" >&2; exit 1; }
PY="${PYTHON:-python3}"
echo "install.sh: building and installing the cablerank Python package and command (RUSTFLAGS=$RUSTFLAGS)"
"$PY" -m pip install --quiet --disable-pip-version-check ./python
command -v pyenv >/dev/null 2>&1 && pyenv rehash || true
command -v cablerank >/dev/null 2>&1 || echo "install.sh: note: the 'cablerank' script is in $("$PY" -c 'import sysconfig; print(sysconfig.get_path("scripts"))'), add it to PATH"
echo "install.sh: done"
