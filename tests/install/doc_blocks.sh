#!/bin/sh
# tests/install/doc_blocks.sh OUTDIR: the code blocks of README.md and
# docs/*.md that are programs, each written to OUTDIR and run. Every such
# block is a complete program that exits with status 0.
#
# ```c       compiled against the installed package that pkg-config finds
#            (PKG_CONFIG_PATH) as docs/c.md says,
#            `cc app.c $(pkg-config --cflags --libs parafoil_am)` (parafoil_am_panel
#            for a block that includes <parafoil_am/panel.h>; -lm added for one
#            that includes <math.h>, as for any C program), with -std=c99 -Wall
#            -Wextra -Werror; then run from the repository root with no
#            arguments, and again under valgrind (no error, no leak). A block
#            whose first line begins "/* examples/c/NAME.c:" shows that file
#            and must be the same bytes.
# ```cpp     the same with `c++ -std=c++17`, examples/cpp (pfam.hpp) on the
#            include path.
# ```python  run with PFAM_DOC_PYTHON, a Python that imports parafoil_am (the
#            venv docs/python.md makes), in a folder of OUTDIR, with the
#            installed package's programs first on PATH. Skipped, saying so,
#            when PFAM_DOC_PYTHON is not set.
# ```matlab  run with Octave (PFAM_DOC_OCTAVE, default octave-cli) when
#            PFAM_DOC_MEX names the folder of the MEX functions (build/matlab
#            of a -DPFAM_BUILD_MEX=ON build): the block's line
#            "addpath build/matlab" is turned into "addpath('PFAM_DOC_MEX')",
#            and the rest runs as written, in a folder of OUTDIR. Skipped,
#            saying so, when PFAM_DOC_MEX is not set.
#
# Not run here: ```sh blocks (the quick start is CI's first step, the
# install commands its install step; the others show command lines of the
# programs, whose behaviour tests/programs/ pins, or need files of your own),
# the ```cmake consumer (tests/install/CMakeLists.txt is the same, built by
# CI through find_package), and ```xml, ```text and indented blocks, which
# show outputs.
#
# PFAM_DOC_KINDS picks what runs, any of "c python matlab" (c is C and C++),
# so that each kind can run in the CI step that has its tools; a kind it
# names must have its tool. Unset, C and C++ run, and Python and MATLAB
# where their variables are set. The check of the examples/c blocks runs
# always. Set PFAM_DOC_VALGRIND=0 to
# skip valgrind.
set -eu
cd "$(dirname "$0")/../.."
root="$PWD"
out="${1:?usage: tests/install/doc_blocks.sh OUTDIR}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out"/*.c "$out"/*_c "$out"/*.cpp "$out"/*_cpp "$out"/*.py "$out"/*.m "$out"/*.d
vg="valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect"
fail() {
  echo "doc_blocks.sh: $*"
  exit 1
}
kinds=" ${PFAM_DOC_KINDS:-c python matlab} "
wants() { case "$kinds" in *" $1 "*) return 0 ;; *) return 1 ;; esac; }
for k in $kinds; do
  case "$k" in c | python | matlab) ;; *) fail "PFAM_DOC_KINDS: $k is not c, python or matlab" ;; esac
done

for md in README.md docs/*.md; do
  # a block opens with ```LANG (indented or not) and closes with ``` at any
  # indentation; the opening's indentation is stripped from its lines. The
  # files are named STEM_N.EXT (valid identifiers: Octave runs them as
  # scripts).
  awk -v out="$out" -v stem="$(echo "$md" | tr '/.-' '___')" '
    !on && /^ *```[a-z]+ *$/ {
      lang = $0; sub(/^ *```/, "", lang); sub(/ *$/, "", lang)
      ext = lang == "c" ? "c" : lang == "cpp" ? "cpp" : lang == "python" ? "py" : lang == "matlab" ? "m" : ""
      on = 1; indent = index($0, "`") - 1; file = ""
      if (ext != "") {
        n[ext]++
        file = sprintf("%s/%s_%d.%s", out, stem, n[ext], ext); printf "" > file
      }
      next
    }
    on && /^ *``` *$/ { on = 0; if (file != "") close(file); next }
    on && file != "" { print substr($0, indent + 1) > file }
    END { if (on) { print FILENAME ": a ``` block is not closed" > "/dev/stderr"; exit 1 } }
  ' "$md"
done

# the blocks that show an examples/c file are that file
shown=0
for src in "$out"/*.c; do
  [ -e "$src" ] || continue
  name=$(sed -n '1s|^/\* \(examples/c/[A-Za-z0-9_]*\.c\):.*|\1|p' "$src")
  [ -n "$name" ] || continue
  [ -f "$name" ] || fail "$(basename "$src") shows $name, which does not exist"
  cmp -s "$src" "$name" || {
    diff -u "$name" "$src" || true
    fail "$(basename "$src") is not the same as $name: copy the file into the block"
  }
  shown=$((shown + 1))
done

# C and C++: compile against the installed package, run, run under valgrind
summary="$shown blocks are examples/c files"
if wants c; then
  count=0
  for src in "$out"/*.c "$out"/*.cpp; do
    [ -e "$src" ] || continue
    count=$((count + 1))
    bin="${src%.*}_${src##*.}" # README_md_1_c, README_md_1_cpp
    pkg=parafoil_am
    grep -q '^#include <parafoil_am/panel.h>' "$src" && pkg=parafoil_am_panel
    lm=""
    grep -q '^#include <math.h>' "$src" && lm=-lm
    case "$src" in
      *.c) compile="cc -std=c99" ;;
      *) compile="c++ -std=c++17 -I$root/examples/cpp" ;;
    esac
    # shellcheck disable=SC2046,SC2086
    $compile -Wall -Wextra -Werror "$src" -o "$bin" $(pkg-config --cflags --libs "$pkg") $lm ||
      fail "$src does not compile"
    printf '%s (%s):\n' "$(basename "$src")" "$pkg"
    "$bin" </dev/null || fail "$bin exits with status $?"
    if [ "${PFAM_DOC_VALGRIND:-1}" != 0 ]; then
      $vg "$bin" </dev/null >/dev/null || fail "valgrind finds errors in $bin"
    fi
  done
  [ "$count" -gt 0 ] || fail "no \`\`\`c block found"
  ran="compile, run and pass valgrind"
  [ "${PFAM_DOC_VALGRIND:-1}" != 0 ] || ran="compile and run"
  summary="$summary; $count C and C++ blocks $ran"
fi

# Python, with the installed programs on PATH
if ! wants python; then
  :
elif [ -n "${PFAM_DOC_PYTHON:-}" ]; then
  prefix="$(pkg-config --variable=prefix parafoil_am)" ||
    fail "pkg-config finds no parafoil_am (PKG_CONFIG_PATH), whose programs the Python blocks run"
  n=0
  for src in "$out"/*.py; do
    [ -e "$src" ] || continue
    n=$((n + 1))
    work="$src.d" # beside the block; the C blocks' programs take the plain names
    rm -rf "$work" && mkdir -p "$work"
    printf '%s (%s):\n' "$(basename "$src")" "$PFAM_DOC_PYTHON"
    (cd "$work" && PATH="$prefix/bin:$PATH" "$PFAM_DOC_PYTHON" "$src" </dev/null) ||
      fail "$src exits with status $?"
  done
  [ "$n" -gt 0 ] || fail "no \`\`\`python block found"
  summary="$summary; $n Python blocks run"
elif [ -n "${PFAM_DOC_KINDS:-}" ]; then
  fail "PFAM_DOC_KINDS asks for the Python blocks: set PFAM_DOC_PYTHON"
else
  summary="$summary; Python blocks skipped (PFAM_DOC_PYTHON not set)"
fi

# MATLAB, in Octave, with the MEX functions of PFAM_DOC_MEX
if ! wants matlab; then
  :
elif [ -n "${PFAM_DOC_MEX:-}" ]; then
  mex="$(cd "$PFAM_DOC_MEX" && pwd)"
  [ -e "$mex/pfam_matrix.mex" ] || [ -e "$mex/pfam_matrix.mexa64" ] ||
    fail "PFAM_DOC_MEX=$PFAM_DOC_MEX holds no MEX functions (configure with -DPFAM_BUILD_MEX=ON)"
  n=0
  for src in "$out"/*.m; do
    [ -e "$src" ] || continue
    n=$((n + 1))
    work="$src.d"
    rm -rf "$work" && mkdir -p "$work"
    grep -q '^addpath build/matlab *$' "$src" ||
      fail "$(basename "$src") does not begin its path with \"addpath build/matlab\""
    sed "s|^addpath build/matlab *\$|addpath('$mex')|" "$src" >"$work/$(basename "$src")"
    printf '%s (%s):\n' "$(basename "$src")" "${PFAM_DOC_OCTAVE:-octave-cli}"
    # Octave 7 says "ignoring const execution_exception& while preparing to
    # exit" on stderr after a MEX function: its noise, not the block's
    st=0
    (cd "$work" && "${PFAM_DOC_OCTAVE:-octave-cli}" --norc --quiet "$(basename "$src")" \
      </dev/null 2>"$work/stderr") || st=$?
    grep -v 'execution_exception' "$work/stderr" >&2 || true
    [ "$st" -eq 0 ] || fail "$src exits with status $st"
  done
  [ "$n" -gt 0 ] || fail "no \`\`\`matlab block found"
  summary="$summary; $n MATLAB blocks run in Octave"
elif [ -n "${PFAM_DOC_KINDS:-}" ]; then
  fail "PFAM_DOC_KINDS asks for the MATLAB blocks: set PFAM_DOC_MEX"
else
  summary="$summary; MATLAB blocks skipped (PFAM_DOC_MEX not set)"
fi
echo "doc_blocks.sh: $summary"
