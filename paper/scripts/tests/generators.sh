#!/usr/bin/env bash
# The report generators end to end on the committed data: every output is written, twice
# byte-identical; every text table loads in one pandas call with one row per data line; bad input
# gives one stderr line naming the problem, a non-zero exit and no output file.
#
#   generators.sh BIN_DIR SOURCE_DIR
# Exit 0 pass, 1 fail, 77 skipped (no pandas for Debian's /usr/bin/python3).
set -uo pipefail
BIN=$1 SRC=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$SRC" || fail "no source dir $SRC"

roman() { case $1 in 1) echo I;; 2) echo II;; 3) echo III;; esac; }
ALL=() LEV=() T5=()
for c in 1 2 3; do
  R=$(roman "$c")
  for v in mid mean; do for o in known apparent; do
    ALL+=(--rre "$R:$v:$o=data/rre/case${c}_cubic_${v}_$o.txt" --exact-rre "$R:$v:$o=data/reference/rre/case${c}_${v}_$o.txt")
  done; done
  LEV+=(--levels "$R=data/solver/case${c}_cubic.txt" --exact-levels "$R=data/reference/case$c.txt")
  T5+=(--rre "$R:mid:known=data/rre/case${c}_cubic_mid_known.txt" --exact-rre "$R:mid:known=data/reference/rre/case${c}_mid_known.txt")
done

run_all() {  # $1: output directory
  local T=$1
  mkdir -p "$T"
  "$BIN/table1" --rre data/rre/case1_cubic_mid_known.txt --txt "$T/table1.txt" --tex "$T/table1.tex" || return 1
  "$BIN/table3" --rre II:mean:apparent=data/rre/case2_cubic_mean_apparent.txt --rre II:mean:known=data/rre/case2_cubic_mean_known.txt \
    --exact-rre II:mean:apparent=data/reference/rre/case2_mean_apparent.txt --exact-rre II:mean:known=data/reference/rre/case2_mean_known.txt \
    --levels II=data/solver/case2_cubic.txt --exact-levels II=data/reference/case2.txt --txt "$T/table3.txt" --tex "$T/table3.tex" || return 1
  "$BIN/table4" "${ALL[@]}" "${LEV[@]}" --txt "$T/table4.txt" --tex "$T/table4.tex" || return 1
  "$BIN/table5" "${T5[@]}" "${LEV[@]}" --require 1e-31 --txt "$T/table5.txt" --tex "$T/table5.tex" || return 1
  "$BIN/best_orders" --rre III:mid:known=data/rre/case3_cubic_mid_known.txt --rre III:mean:known=data/rre/case3_cubic_mean_known.txt \
    --exact-rre III:mid:known=data/reference/rre/case3_mid_known.txt --exact-rre III:mean:known=data/reference/rre/case3_mean_known.txt \
    --levels III=data/solver/case3_cubic.txt --exact-levels III=data/reference/case3.txt -o "$T/fig15_best_orders.txt" || return 1
  "$BIN/ledger" --paper paper/paper_values.txt "${ALL[@]}" "${LEV[@]}" --txt "$T/ledger.txt" --tex "$T/ledger.tex" \
    --sets-tex "$T/ledger_sets.tex" --summary "$T/ledger_summary.tex" --grid "$T/fig_ledger_table1.txt" \
    --sensitivity "$T/ledger_sensitivity.txt" --sensitivity-tex "$T/ledger_sensitivity.tex" \
    --paper-orders "$T/paper_orders.txt" --paper-orders-tex "$T/paper_orders.tex" || return 1
  local NUM=()
  for n in $(grep -v '^[[:space:]]*#' paper/numbers_spec.txt | grep -o 'data:[^ ]*\|tables:[^ ]*' | sort -u); do
    case $n in data:*) NUM+=(--input "$n=data/${n#data:}");; tables:*) NUM+=(--input "$n=$T/${n#tables:}");; esac
  done
  "$BIN/numbers" --spec paper/numbers_spec.txt --paper paper/paper_values.txt "${NUM[@]}" -o "$T/numbers.tex" || return 1
}

# Twice into the same directory (the provenance lines name the inputs as given, paths included).
run_all "$work/out" || fail "a generator failed on the committed data"
cp -r "$work/out" "$work/a"
run_all "$work/out" || fail "a generator failed on the second run"
for f in "$work"/a/*; do
  cmp -s "$f" "$work/out/$(basename "$f")" || fail "$(basename "$f") differs between two runs"
done
for f in table1.tex table3.tex table4.tex table5.tex ledger.tex ledger_sets.tex ledger_summary.tex ledger_sensitivity.tex \
         paper_orders.tex numbers.tex; do
  [ -s "$work/a/$f" ] || fail "$f is empty"
done

# Bad input: a missing option, a broken rre file. One line on stderr, the right exit code, no output.
"$BIN/table4" "${LEV[@]}" --txt "$work/x.txt" --tex "$work/x.tex" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || fail "table4 without --rre exited $rc, not 2"
[ "$(wc -l < "$work/err")" -eq 1 ] || fail "table4 without --rre: not one stderr line: $(cat "$work/err")"
grep -q "needs --.*rre .*=FILE" "$work/err" || fail "table4 does not say which option it needs: $(cat "$work/err")"
[ ! -e "$work/x.txt" ] || fail "table4 wrote output on a usage error"
# The first data row (the line after the header) gets a non-numeric Np.
row=$(awk '!/^#/ { n++ } n == 2 { print NR; exit }' data/rre/case1_cubic_mid_known.txt)
sed "${row}s/^\([0-9]*\) /\1x /" data/rre/case1_cubic_mid_known.txt > "$work/broken.txt"
"$BIN/table1" --rre "$work/broken.txt" --txt "$work/y.txt" --tex "$work/y.tex" 2> "$work/err"
rc=$?
[ $rc -eq 1 ] || fail "table1 on a broken file exited $rc, not 1"
grep -q "broken.txt:$row:" "$work/err" || fail "table1's message does not name the file and line: $(cat "$work/err")"
[ ! -e "$work/y.txt" ] && [ ! -e "$work/y.tex" ] || fail "table1 wrote output on bad data"

# Every text table loads in one pandas call, one row per data line.
if ! /usr/bin/python3 -c 'import pandas' 2>/dev/null; then
  echo "SKIP: pandas not installed for /usr/bin/python3 (apt-get install python3-pandas)"; exit 77
fi
/usr/bin/python3 - "$work"/a/*.txt <<'PY' || fail "a table does not load in pandas"
import sys, pandas
for path in sys.argv[1:]:
    lines = [l for l in open(path) if l.strip() and not l.startswith("#")]
    frame = pandas.read_csv(path, sep=r"\s+", comment="#")
    if len(frame) != len(lines) - 1 or list(frame.columns) != lines[0].split():
        sys.exit(f"{path}: pandas reads {len(frame)} rows x {list(frame.columns)}, the file has {len(lines) - 1}")
PY
echo "generators: all outputs written, deterministic, pandas-readable; bad input handled"
