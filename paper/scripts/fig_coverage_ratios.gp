# fig_coverage_ratios.gp - the coverage benchmark of rre's error bars (rre/coverage/README.md):
# |E|/U of rre --best, rre --lsq and rre --gci on every sequence with a known limit, one column per
# sequence in the order of the table. Points below the line at 1 are bounded; an abstention of
# --best is marked just above the bottom of the axis (no estimate, no ratio). A ratio of 0 (an
# exact value, |E| = 0) has no place on a log axis: it is marked on the bottom edge with a symbol
# of its own.
#
# Usage: gnuplot -c fig_coverage_ratios.gp TABLE OUT
#   TABLE  rre/coverage/coverage.txt (rre_coverage: sequence kind method value U abs_error ratio outcome)
#   OUT    the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 2) { print "usage: gnuplot -c ".SCRIPT." TABLE OUT"; exit status 2 }
TABLE = ARG1
OUT = ARG2
W = 17
H = 8
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(TABLE, "sequence kind method ratio outcome")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
set output OUT

# Rows of one method (and, for abstentions, one outcome), numbered by the sequence's position:
# "index ratio" pairs, the index counting sequences, not rows (a sequence has one or two rows).
AWK_METHOD = AWK_HEADER . \
    '/^#/ || NF == 0 { next } $c["sequence"] != last { n++; last = $c["sequence"] } ' . \
    '$c["method"] == method && (outcome == "" || $c["outcome"] == outcome) { print n, (outcome == "" ? $c["ratio"] : floor * 3) }'
# The axis stops at YMIN: a ratio below it (one --lsq outlier) is drawn on the bottom edge as a
# down-pointing triangle with its value, so that it does not set the scale for all the others.
YMIN = 1e-12
rows(method, outcome) = sprintf("< awk -v floor=%g -v method=%s -v outcome='%s' '%s' '%s'", YMIN, method, outcome, AWK_METHOD, TABLE)
clip(y) = (y < YMIN) ? NaN : y
below(y) = (y > 0 && y < YMIN) ? YMIN * 1.6 : NaN
exact(y) = (y == 0) ? YMIN * 1.6 : NaN
COUNT = int(system(sprintf("awk '%s /^#/ || NF == 0 { next } $c[\"sequence\"] != last { n++; last = $c[\"sequence\"] } END { print n }' '%s'", AWK_HEADER, TABLE)))

set logscale y
set format y "10^{%T}"
set yrange [YMIN:10]
set xrange [0:COUNT + 1]
set xlabel "sequence (rows of rre/coverage/coverage.txt)"
set ylabel "|E| / U"
set key center right box opaque
set arrow from 0, 1 to COUNT + 1, 1 nohead lc rgb "#B2182B" lw 1
set label "|E| = U" at 1, 2 tc rgb "#B2182B"
plot rows("best", "") using 1:(clip($2)) with points lt 6 pt 7 ps 0.7 title "rre --best", \
     rows("lsq", "") using 1:(clip($2)) with points lt 2 pt 4 ps 0.7 title "rre --lsq", \
     rows("gci", "") using 1:(clip($2)) with points lt 3 pt 8 ps 0.7 title "rre --gci", \
     for [method in "best lsq gci"] rows(method, "") using 1:(below($2)) with points lt 2 pt 11 ps 1.1 \
         title (method eq "gci" ? "below the axis (value beside it)" : ""), \
     for [method in "best lsq gci"] rows(method, "") using 1:(below($2) * 4):($2 > 0 && $2 < YMIN ? sprintf("%.0e", $2) : "") \
         with labels font ",8" notitle, \
     for [method in "best lsq gci"] rows(method, "") using 1:(exact($2)) with points lt 1 pt 13 ps 1.0 \
         title (method eq "gci" ? "|E| = 0 (on the edge)" : ""), \
     rows("best", "abstained") using 1:2 with points lt 9 pt 2 ps 0.8 title "--best abstains"
