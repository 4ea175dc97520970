# fig_study2_wrong_orders.gp - failure study 2: wrong a-priori orders in known-order RRE.
# Case I, psi(1/2), the paper's binary128 levels, one level N_p: (a) |E| against the number of
# extrapolations m with the true orders p_m = 2, 4, 6, ... (Eq. 33), with apparent orders (Eq.
# 35-36) and with the wrong p_m = 1, 2, 3, ... and 2, 3, 4, ...; cells rre diagnoses
# `non-asymptotic` are ringed. (b) The apparent order p_U of each column against the p_m the next
# step assumes: where they differ the step gains nothing.
#
# Usage: gnuplot -c fig_study2_wrong_orders.gp LEVEL OUT
#   LEVEL  data/studies/orders/level_case1.txt (study_summary level: label Np m abs_error p_E p_U
#          diagnosis, labels known apparent p1d1 p2d1)
#   OUT    the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 2) { print "usage: gnuplot -c ".SCRIPT." LEVEL OUT"; exit status 2 }
LEVEL = ARG1
OUT = ARG2
W = 17
H = 8
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(LEVEL, "label m abs_error p_U diagnosis")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
problem = require(LEVEL, "Np")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
# the first data row's Np (the line after the header)
NP = system(sprintf("awk '!/^#/ && NF && seen++ { print $%d; exit }' '%s'", colnum(LEVEL, "Np"), LEVEL))
set output OUT

# Rows of one label (and, optionally, one diagnosis): columns x and y by name. A selection without
# rows yields one point far outside the plotted range, so that gnuplot does not warn about it.
AWK_LABEL = AWK_HEADER . \
            '/^#/ || NF == 0 { next } $c["label"] == l && (d == "" || $c["diagnosis"] == d) { print $c[x], $c[y]; n++ } ' . \
            'END { if (!n) print -100, 1 }'
pick(l, d, x, y) = sprintf("< awk -v l=%s -v d='%s' -v x=%s -v y=%s '%s' '%s'", l, d, x, y, AWK_LABEL, LEVEL)

LABELS = "known apparent p1d1 p2d1"
style(i) = word("1 4 5 6", i) + 0
name(i) = i == 1 ? "p_m = 2, 4, 6, ... (true)" : i == 2 ? "apparent orders p_U" : \
          i == 3 ? "p_m = 1, 2, 3, ..." : "p_m = 2, 3, 4, ..."

set multiplot layout 1, 2 margins 0.08, 0.98, 0.13, 0.88 spacing 0.09 \
    title sprintf("Case I, ψ(1/2), binary128, N_p = %s: known-order RRE with wrong orders", NP)
set title "(a) |E| after m extrapolations"
set logscale y
set format y "10^{%L}"
set xrange [-0.5:9.5]
set yrange [1e-34:1e-6]
set ytics 1e-34, 1e4, 1e-6
set mytics 1
set xtics 0, 1, 9
set xlabel "{/Helvetica-Oblique m}"
set ylabel "|{/Helvetica-Oblique E}|"
set key top right Left reverse samplen 2 spacing 1.0 font ",8"
plot for [i=1:4] pick(word(LABELS, i), "", "m", "abs_error") using 1:($2 > 0 ? $2 : NaN) \
        with linespoints lt style(i) title name(i), \
     for [i=1:4] pick(word(LABELS, i), "non-asymptotic", "m", "abs_error") using 1:2 \
        with points lt style(i) pt 6 ps 1.6 notitle, \
     NaN with points lc rgb "#000000" pt 6 ps 1.6 title "diagnosis non-asymptotic"

set title "(b) p_U of column m against the p_m it is extrapolated with"
unset logscale y
set format y "%g"
set yrange [0:12]
set ytics 0, 2, 12
set mytics 2
set xrange [-0.5:8.5]
set xtics 0, 1, 8
set ylabel "order"
set key top left Left reverse samplen 2 spacing 1.0 font ",8"
plot for [i=3:4] pick(word(LABELS, i), "", "m", "p_U") using 1:2 with points lt style(i) pt 7 ps 0.8 \
        title sprintf("p_U, %s", name(i)), \
     for [i=3:4] pick(word(LABELS, i), "non-asymptotic", "m", "p_U") using 1:2 \
        with points lt style(i) pt 6 ps 1.6 notitle, \
     [0:8] x + 1 with lines lt style(3) dt (4,2) title "assumed p_m = 1 + m", \
     [0:8] x + 2 with lines lt style(4) dt (4,2) title "assumed p_m = 2 + m"
unset multiplot
