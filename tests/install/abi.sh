#!/bin/sh
# tests/install/abi.sh BUILD [--update]: the ABI of the shared libraries that
# BUILD holds (configured with -DBUILD_SHARED_LIBS=ON and debug information,
# e.g. -DCMAKE_BUILD_TYPE=RelWithDebInfo) against the committed baselines,
# src/core/libparafoil_am.abi and src/panel/libparafoil_am_panel.abi, with
# libabigail (Debian: abigail-tools). Only the public headers' types count.
# Any change but an addition fails: a function removed or changed, a type's
# layout changed (but members added at the end of the versioned structs,
# tests/install/abi.suppr); added functions are listed and pass. --update
# writes the baselines from BUILD instead (for a new major version).
set -eu
cd "$(dirname "$0")/../.."
build="${1:?usage: tests/install/abi.sh BUILD [--update]}"
update="${2:-}"
command -v abidw >/dev/null 2>&1 || { echo "abi.sh: abidw not found (Debian: apt-get install abigail-tools)"; exit 1; }
status=0
for lib in core/libparafoil_am panel/libparafoil_am_panel; do
  so="$build/src/$lib.so"
  base="src/$lib.abi"
  [ -e "$so" ] || { echo "abi.sh: $so not found: configure $build with -DBUILD_SHARED_LIBS=ON"; exit 1; }
  so="$(readlink -f "$so")"
  if [ "$update" = "--update" ]; then
    abidw --headers-dir include/parafoil_am --drop-private-types --no-corpus-path \
      --no-comp-dir-path --out-file "$base" "$so"
    echo "abi.sh: wrote $base from $(basename "$so")"
    continue
  fi
  out="$build/abidiff-$(basename "$lib").txt"
  set +e
  abidiff --headers-dir2 include/parafoil_am --drop-private-types --no-added-syms \
    --suppressions tests/install/abi.suppr "$base" "$so" > "$out" 2>&1
  rc=$?
  set -e
  # abidiff's status: bit 1 error, 2 usage, 4 ABI change, 8 incompatible change
  if [ "$rc" -ne 0 ]; then
    echo "abi.sh: $(basename "$so") changes the ABI of $base (abidiff status $rc):"
    cat "$out"
    status=1
  else
    added=$(abidiff --headers-dir2 include/parafoil_am --drop-private-types \
      --suppressions tests/install/abi.suppr "$base" "$so" 2>&1 | grep -c "^  \[A\]" || true)
    echo "abi.sh: $(basename "$so") keeps the ABI of $base ($added functions added)"
  fi
done
exit $status
