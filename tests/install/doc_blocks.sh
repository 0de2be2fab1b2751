#!/bin/sh
# tests/install/doc_blocks.sh OUTDIR: every ```c block of README.md and
# docs/*.md is a complete program. Each is written to OUTDIR, compiled against
# the installed package that pkg-config finds (PKG_CONFIG_PATH) exactly as the
# README says, `cc app.c $(pkg-config --cflags --libs parafoil_am)` (or
# parafoil_am_panel for a block that includes <parafoil_am/panel.h>), with
# -std=c99 -Wall -Wextra -Werror; then run from the repository root with no
# arguments (exit status 0), and again under valgrind (no error, no leak).
# Set PFAM_DOC_VALGRIND=0 to skip valgrind.
set -eu
cd "$(dirname "$0")/../.."
out="${1:?usage: tests/install/doc_blocks.sh OUTDIR}"
mkdir -p "$out"
rm -f "$out"/*.c
vg="valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect"

for md in README.md docs/*.md; do
  # a block opens with ```c (indented or not) and closes with ``` at the same
  # indentation, which is stripped from its lines
  awk -v out="$out" -v stem="$(echo "$md" | tr '/.' '__')" '
    !on && /^ *```c *$/ {
      n++; on = 1; indent = index($0, "`") - 1
      file = sprintf("%s/%s-%d.c", out, stem, n); printf "" > file; next
    }
    on && /^ *``` *$/ { on = 0; close(file); next }
    on { print substr($0, indent + 1) > file }
    END { if (on) { print FILENAME ": a ```c block is not closed" > "/dev/stderr"; exit 1 } }
  ' "$md"
done

count=0
for src in "$out"/*.c; do
  [ -e "$src" ] || continue
  count=$((count + 1))
  bin="${src%.c}"
  pkg=parafoil_am
  grep -q '^#include <parafoil_am/panel.h>' "$src" && pkg=parafoil_am_panel
  # shellcheck disable=SC2046
  cc -std=c99 -Wall -Wextra -Werror "$src" -o "$bin" $(pkg-config --cflags --libs "$pkg") ||
    { echo "doc_blocks.sh: $src does not compile"; exit 1; }
  printf '%s (%s):\n' "$(basename "$src")" "$pkg"
  "$bin" </dev/null || { echo "doc_blocks.sh: $bin exits with status $?"; exit 1; }
  if [ "${PFAM_DOC_VALGRIND:-1}" != 0 ]; then
    $vg "$bin" </dev/null >/dev/null || { echo "doc_blocks.sh: valgrind finds errors in $bin"; exit 1; }
  fi
done
[ "$count" -gt 0 ] || { echo "doc_blocks.sh: no \`\`\`c block found"; exit 1; }
echo "doc_blocks.sh: $count C blocks compile, run and pass valgrind"
