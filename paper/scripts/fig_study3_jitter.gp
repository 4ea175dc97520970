# fig_study3_jitter.gp - failure study 3: jittered, non-uniform particles. Case I, psi(1/2),
# cubic spline, binary128, interior particles moved by A dx u (u uniform in [-1/2, 1/2), fixed
# seed): (a) |E| without extrapolation against h for A = 0 (the paper's uniform set), 0.01, 0.1 and
# 0.3; (b) the apparent order p_U of the same column (missing where the two differences have
# opposite signs); (c) rre's diagnosis of every cell of the known-order triangle for A = 0.1
# (and for A = 0, the paper's run, beside it).
#
# Usage: gnuplot -c fig_study3_jitter.gp COLUMN0 TRIANGLE_A0 TRIANGLE_A OUT
#   COLUMN0      data/studies/jitter/column0.txt (study_summary column --m 0: label m Np abs_error p_E p_U diagnosis)
#   TRIANGLE_A0  data/rre/case1_cubic_mid_known.txt (rre, known orders, A = 0)
#   TRIANGLE_A   data/studies/jitter/case1_jitter0.1_mid_known.txt (rre, known orders, A = 0.1)
#   OUT          the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 4) { print "usage: gnuplot -c ".SCRIPT." COLUMN0 TRIANGLE_A0 TRIANGLE_A OUT"; exit status 2 }
COLUMN0 = ARG1
TRI0 = ARG2
TRI = ARG3
OUT = ARG4
W = 17
H = 14
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(COLUMN0, "label Np abs_error p_U")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
do for [f in TRI0." ".TRI] {
    problem = require(f, "Np m diagnosis")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
}
set output OUT

# Rows of one label, columns x and y by name; NA becomes NaN, which breaks the line there (a
# selection without rows gives one point far out of range, so that gnuplot does not warn).
AWK_LABEL = AWK_HEADER . \
            '/^#/ || NF == 0 { next } $c["label"] == l { print $c[x], ($c[y] == "NA" ? "NaN" : $c[y]); n++ } ' . \
            'END { if (!n) print -100, 1 }'
pick(f, l, x, y) = sprintf("< awk -v l=%s -v x=%s -v y=%s '%s' '%s'", l, x, y, AWK_LABEL, f)
# The diagnosis of every cell as a colour (rre's names, docs/levels-format.md).
AWK_DIAG = AWK_HEADER . \
           '/^#/ || NF == 0 { next } { d = $c["diagnosis"]; ' . \
           'k = d == "ok" ? 40563 : d == "roundoff" ? 10066329 : d == "oscillating" ? 13983232 : ' . \
           'd == "divergent" ? 13400487 : d == "non-asymptotic" ? 15114000 : 14540253; print $c["Np"], $c["m"], k }'
diagnoses(f) = sprintf("< awk '%s' '%s'", AWK_DIAG, f)
# the legend of the map: one entry per category, in the colours above
DIAG_NAMES = "ok roundoff oscillating divergent non-asymptotic NA"
DIAG_RGB = "#009E73 #999999 #D55E00 #CC79A7 #E69F00 #DDDDDD"

LABELS = "A0 A0.01 A0.1 A0.3"
style(i) = word("1 3 5 6", i) + 0
name(i) = "A = ".word("0 0.01 0.1 0.3", i).(i == 1 ? " (uniform)" : "")

set multiplot
# (a) |E|, m = 0
set size 0.5, 0.5
set origin 0, 0.5
set title "(a) |E| of ψ(1/2), no extrapolation"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xrange [3e-5:0.2]
set yrange [1e-10:0.1]
set xlabel "{/Helvetica-Oblique h}"
set ylabel "|{/Helvetica-Oblique E}|"
set key at graph 0.02, graph 0.55 left top Left reverse samplen 2 spacing 1.0 font ",8"  # between the A = 0 line and the others
plot for [i=1:4] pick(COLUMN0, word(LABELS, i), "Np", "abs_error") using (1.0/$1):2 \
    with linespoints lt style(i) title name(i)
# (b) p_U, m = 0
set origin 0.5, 0.5
set title "(b) apparent order p_U, no extrapolation"
unset logscale y
set format y "%g"
set yrange [-4:6]
set ytics -4, 1, 6
set ylabel "{/Helvetica-Oblique p_U}"
set key inside bottom right Left reverse samplen 2 spacing 1.0 font ",8"
plot 2 with lines lc rgb "#AAAAAA" dt (2,2) title "p_m = 2", \
     for [i=1:4] pick(COLUMN0, word(LABELS, i), "Np", "p_U") using (1.0/$1):2 with linespoints lt style(i) title name(i)
# (c), (d) diagnosis maps
set ytics autofreq
do for [panel=1:2] {
    set size 0.5, 0.5
    set origin (panel - 1) * 0.5, 0
    f = panel == 1 ? TRI : TRI0
    set title panel == 1 ? "(c) rre's diagnosis, A = 0.1" : "(d) rre's diagnosis, A = 0 (the paper's run)"
    set logscale x 2
    unset logscale y
    set format x "%g"
    set xrange [5:1.4 * 2**14]
    set xtics ("8" 8, "64" 64, "512" 512, "4096" 4096)
    set yrange [-0.5:13.5]
    set ytics 0, 2, 13
    set xlabel "{/Helvetica-Oblique N_p}"
    set ylabel "{/Helvetica-Oblique m}"
    set key outside right top vertical Left reverse samplen 1 spacing 1.0 font ",8"
    plot diagnoses(f) using 1:2:3 with points pt 5 ps 0.9 lc rgb variable notitle, \
         for [i=1:6] NaN with points pt 5 ps 0.9 lc rgb word(DIAG_RGB, i) title word(DIAG_NAMES, i)
}
unset multiplot
