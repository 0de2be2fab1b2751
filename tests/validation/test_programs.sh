#!/bin/sh
# The validation and benchmark programs at their doors, as ctest runs them:
#   test_programs.sh PFAM_SWEEP PFAM_PANEL_VALIDATE PFAM_BENCH WORK_DIR PFAM_PANEL_BENCH
# Each case is a mistake that used to give a wrong answer or lost output
# with exit status 0: now a refusal with its status and one line, or the
# right answer. The runs are short (a 16-face sweep; the failing paths of
# pfam-panel-validate end before its solves).
set -u
sweep=$1 validate=$2 bench=$3 work=$4 panel_bench=$5
fails=0
fail() {
  echo "FAIL: $*"
  fails=$((fails + 1))
}
# run CMD...: exit status in st, stdout in out, stderr in err
run() {
  "$@" >"$work/out" 2>"$work/err"
  st=$?
  out=$(cat "$work/out")
  err=$(cat "$work/err")
}
# expect STATUS STDERR CMD...: the status, and stderr exactly (one line)
expect() {
  want=$1 line=$2
  shift 2
  run "$@"
  [ "$st" -eq "$want" ] || fail "$*: exit status $st, want $want ($err)"
  [ "$err" = "$line" ] || fail "$*: stderr '$err', want '$line'"
}
rm -rf "$work"
mkdir -p "$work" || exit 1

# pfam-sweep --check on its own output: AR, t/c and Theta with more than 6
# digits are written so that they read back as the same doubles (they were
# written to 6 and matched to 1e-9: "no row")
canopy="--n-around 16 --ar 3.1234567 --tc 0.1234567 --theta 30.1234567"
# shellcheck disable=SC2086
run "$sweep" $canopy --out "$work/sweep.csv" --quiet
[ "$st" -eq 0 ] || fail "pfam-sweep --out: exit status $st ($err)"
row=$(sed -n 2p "$work/sweep.csv" | cut -d, -f1-3)
[ "$row" = "3.1234567,0.1234567,30.1234567" ] || fail "pfam-sweep wrote '$row'"
# shellcheck disable=SC2086
run "$sweep" $canopy --check "$work/sweep.csv" --quiet
[ "$st" -eq 0 ] || fail "pfam-sweep --check of its own output: exit status $st ($err)"
run "$sweep" --n-around 16 --ar 3.1234568 --tc 0.1234567 --theta 30.1234567 \
  --check "$work/sweep.csv" --quiet
[ "$st" -eq 1 ] || fail "pfam-sweep --check of another canopy: exit status $st"
[ "$err" = "pfam-sweep: AR 3.1234568, t/c 0.1234567, Theta 30.1234567, section ellipse: no row in $work/sweep.csv" ] ||
  fail "pfam-sweep --check of another canopy: '$err'"
expect 2 "pfam-sweep: --ar given twice; see --help" "$sweep" --ar 2 --ar 3
# a section or a canopy the library refuses: its line (pfam_diag_format),
# the canopy named first
expect 2 "pfam-sweep: --section: PFAM_EINVAL: section: bogus is not ellipse, naca4:MPXX or clarky (NULL pointer or unknown enum value); see --help" \
  "$sweep" --section bogus
expect 1 "pfam-sweep: AR 1, t/c 0.9, Theta 90: PFAM_EDOM: span: the arc's radius (b - t)/(2 sin Theta) = 0.04999999999999999 is not above t/2 = 0.45: the sections would meet on the x axis through the confluence point (finite input outside the model's domain)" \
  "$sweep" --n-around 16 --ar 1 --tc 0.9 --theta 90 --quiet
expect 1 "pfam-sweep: cannot write $work/none/x.csv: No such file or directory" \
  "$sweep" --n-around 16 --ar 3 --tc 0.15 --theta 30 --out "$work/none/x.csv"

# pfam-panel-validate: its output checked, and found unwritable before the
# runs (it exited 0 with the tables in /dev/full, or the --fig6 files in a
# folder that is not there)
if [ -w /dev/full ]; then
  "$validate" --quick >/dev/full 2>"$work/err"
  st=$?
  [ "$st" -eq 1 ] || fail "pfam-panel-validate >/dev/full: exit status $st"
  grep -q "^pfam-panel-validate: error writing standard output" "$work/err" ||
    fail "pfam-panel-validate >/dev/full: $(cat "$work/err")"
fi
expect 1 "pfam-panel-validate: cannot write $work/none/f.csv: No such file or directory (no file written)" \
  "$validate" --quick --fig6 "$work/none/f.csv" "$work/f.svg"
expect 1 "pfam-panel-validate: cannot write $work/./f.csv: the same file as $work/f.csv (no file written)" \
  "$validate" --quick --fig6 "$work/f.csv" "$work/./f.csv"
expect 2 "pfam-panel-validate: --quick given twice; see --help" "$validate" --quick --quick
expect 2 "pfam-panel-validate: --fig6 wants two paths, CSV and SVG; see --help" \
  "$validate" --fig6 "$work/f.csv"
[ ! -e "$work/f.csv" ] && [ ! -e "$work/f.svg" ] || fail "pfam-panel-validate left a file"

# pfam-bench: numbers read whole (atol took 1e6 for 1), its output checked
run "$bench" 1e3 1
[ "$st" -eq 0 ] || fail "pfam-bench 1e3 1: exit status $st ($err)"
case "$out" in
*"median ns per call, 1 batches of 1000 calls"*) ;;
*) fail "pfam-bench 1e3 1: $out" ;;
esac
expect 2 "pfam-bench: calls-per-batch wants a whole number from 1 to 1e9, got '2.5'; see --help" \
  "$bench" 2.5
expect 2 "pfam-bench: calls-per-batch wants a whole number from 1 to 1e9, got '1000x'; see --help" \
  "$bench" 1000x
expect 2 "pfam-bench: batches wants a whole number from 1 to 1001, got '0'; see --help" \
  "$bench" 100 0
expect 2 "pfam-bench: unexpected argument '3'; see --help" "$bench" 1 2 3
expect 2 "pfam-bench: unknown option '--calls'; see --help" "$bench" --calls 100
# --help, which docs/programs.md says every program takes (it was read as
# a number: "calls-per-batch wants a whole number ..., got '--help'")
run "$bench" --help
[ "$st" -eq 0 ] || fail "pfam-bench --help: exit status $st ($err)"
[ -z "$err" ] || fail "pfam-bench --help: stderr '$err'"
case "$out" in
"usage: pfam-bench [calls-per-batch [batches]]"*) ;;
*) fail "pfam-bench --help: $out" ;;
esac
if [ -w /dev/full ]; then
  "$bench" 100 1 >/dev/full 2>"$work/err"
  st=$?
  [ "$st" -eq 1 ] || fail "pfam-bench >/dev/full: exit status $st"
  grep -q "^pfam-bench: error writing standard output" "$work/err" ||
    fail "pfam-bench >/dev/full: $(cat "$work/err")"
fi

# pfam-panel-bench: its options read as the other programs read theirs
# (atol and atof took --dense-max abc for 0 and --threads 2x for 2, and the
# last of a repeat), its files checked before the runs and placed whole
# (--csv into a missing folder exited 1 without a word, after the runs),
# its standard output checked (exit 0 into /dev/full)
expect 2 "pfam-panel-bench: --dense-max wants a whole number from 0 to 1e9, got 'abc'; see --help" \
  "$panel_bench" --dense-max abc
expect 2 "pfam-panel-bench: --threads wants a whole number from 0 to 1024, got '2x'; see --help" \
  "$panel_bench" --threads 2x
expect 2 "pfam-panel-bench: --far-tolerance wants a number, got 'abc'; see --help" \
  "$panel_bench" --far-tolerance abc
expect 2 "pfam-panel-bench: --panels wants whole numbers from 16 to 2e6 separated by commas, got '200.5'; see --help" \
  "$panel_bench" --panels 200.5
expect 2 "pfam-panel-bench: --panels given twice; see --help" "$panel_bench" --panels 200 --panels 300
expect 2 "pfam-panel-bench: unknown option '--bogus'; see --help" "$panel_bench" --bogus
expect 2 "pfam-panel-bench: --body wants ellipsoid or canopy, got 'sphere'; see --help" \
  "$panel_bench" --body sphere
expect 1 "pfam-panel-bench: PFAM_EDOM: options.far_tolerance: the far-field tolerance 1 is not in [1e-7, 1e-2] (finite input outside the model's domain)" \
  "$panel_bench" --panels 200 --far-tolerance 1
expect 1 "pfam-panel-bench: cannot write $work/none/c.csv: No such file or directory" \
  "$panel_bench" --panels 200 --csv "$work/none/c.csv"
[ -z "$out" ] || fail "pfam-panel-bench ran before finding its file unwritable: $out"
run "$panel_bench" --help
if [ "$st" -ne 0 ] || [ -n "$err" ]; then fail "pfam-panel-bench --help: exit status $st ($err)"; fi
case "$out" in
"usage: pfam-panel-bench [--body ellipsoid|canopy]"*) ;;
*) fail "pfam-panel-bench --help: $out" ;;
esac
run "$panel_bench" --panels 200 --dense-max 0 --csv "$work/c.csv" --svg "$work/c.svg"
[ "$st" -eq 0 ] || fail "pfam-panel-bench --csv --svg: exit status $st ($err)"
if [ "$(sed -n 1p "$work/c.csv")" != "body,panels,method,seconds,bytes,iterations,error_exact,fast_vs_dense" ] ||
  [ "$(sed -n 2p "$work/c.csv" | cut -d, -f1-3)" != "ellipsoid,200,fast" ] ||
  [ "$(wc -l <"$work/c.csv")" -ne 2 ]; then
  fail "pfam-panel-bench --csv: $(cat "$work/c.csv")"
fi
[ "$(tail -n 1 "$work/c.svg")" = "</svg>" ] || fail "pfam-panel-bench --svg: no whole plot"
if [ -w /dev/full ]; then
  "$panel_bench" --panels 200 >/dev/full 2>"$work/err"
  st=$?
  [ "$st" -eq 1 ] || fail "pfam-panel-bench >/dev/full: exit status $st"
  grep -q "^pfam-panel-bench: error writing standard output" "$work/err" ||
    fail "pfam-panel-bench >/dev/full: $(cat "$work/err")"
fi

[ "$fails" -eq 0 ] || exit 1
echo "validation and benchmark programs: every case passed"
