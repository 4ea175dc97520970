#!/usr/bin/env bash
# rre --report without a browser (report_browser.sh renders it in Chromium): the HTML and the
# Markdown reports are written atomically, hold the plot (gnuplot's SVG, inlined), the triangle,
# the three results and the warnings; a report of a file whose best estimate abstains says so
# among the warnings; bad names are refused. Usage: report.sh RRE LEVELS_FILE  (77 without gnuplot)
set -u
rre=$1 levels=$2
command -v gnuplot >/dev/null || { echo "SKIP: no gnuplot"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$rre" "$levels" --var psi_mid,psi_mean --report "$dir/r.html" || fail "--report r.html"
[ "$(grep -c '<svg' "$dir/r.html")" -eq 2 ] || fail "not one plot per variable"
grep -q '<!DOCTYPE html>' "$dir/r.html" || fail "no HTML document"
grep -q '<table class="triangle">' "$dir/r.html" || fail "no triangle grid"
grep -q '<h2>Warnings</h2>' "$dir/r.html" || fail "no warnings section"
# Self-contained: nothing is fetched (no src=, no href= but to the page itself, no script), and
# the two plots' ids do not clash.
grep -qE 'src=|href=.[^#]|<script' "$dir/r.html" && fail "the report refers to another file or runs a script"
[ -z "$(grep -oE "id='[^']*'" "$dir/r.html" | sort | uniq -d)" ] || fail "two elements share an id"
"$rre" "$levels" --var psi_mid --report "$dir/r.md" || fail "--report r.md"
head -1 "$dir/r.md" | grep -q '^<!-- rre --report ' || fail "the Markdown report has no provenance comment"
grep -q '^| value ± U |' "$dir/r.md" || fail "the Markdown report has no results table"
# The plot is one HTML block: no blank line between <figure> and </figure> (CommonMark ends the
# block there).
awk '/<figure/{inside=1} inside && /^$/{blank=1} /<\/figure>/{inside=0} END{exit blank}' "$dir/r.md" ||
    fail "a blank line inside the Markdown report's figure"
# v = 1 + sqrt(h) on h = 1/2 ... 1/128, told the default orders 2, 4, ...: p_U stays near 1/2, a
# gross departure in every cell, so the estimate abstains.
{ printf '# abstains\nh v\n'
  for k in 1 2 3 4 5 6 7; do awk -v k="$k" 'BEGIN { h = 2 ^ -k; printf "%.17g %.17g\n", h, 1 + sqrt(h) }'; done
} >"$dir/half.levels"
"$rre" "$dir/half.levels" --var v --report "$dir/half.html" || fail "--report on an abstaining sequence"
grep -q 'the best estimate abstains' "$dir/half.html" || fail "the abstention is not among the warnings"
# Refused: another extension, with -o, with --best.
"$rre" "$levels" --var psi_mid --report "$dir/r.txt" 2>/dev/null && fail "--report r.txt accepted"
"$rre" "$levels" --var psi_mid --report "$dir/r.html" -o x 2>/dev/null && fail "--report with -o accepted"
"$rre" "$levels" --var psi_mid --report "$dir/r.html" --best 2>/dev/null && fail "--report with --best accepted"
[ "$failures" -eq 0 ] && echo "report.sh: all cases pass"
exit $((failures > 0))
