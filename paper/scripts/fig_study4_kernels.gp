# fig_study4_kernels.gp - failure study 4: wider kernels at h = dx and k = h/dx > 1. Case I,
# psi(1/2), binary128: (a) |E| without extrapolation against h for the cubic spline at h = dx (the
# paper's), the quintic spline, Wendland C2 and the truncated Gaussian at h = dx, and the cubic and
# quartic splines at h = 2 dx; (b) the apparent order p_U of the same column; (c) where the
# quintic spline's error comes from: the error field psi - Psi divided by dx at three levels. The
# particles within 3h of a wall lack neighbours; the error they make spreads over the domain as a
# first-order term, and the curves collapse.
#
# Usage: gnuplot -c fig_study4_kernels.gp COLUMN0 FIELD_1 FIELD_2 FIELD_3 OUT
#   COLUMN0  data/studies/kernels/column0.txt (study_summary column --m 0: label m Np abs_error p_E p_U diagnosis)
#   FIELD_k  data/studies/kernels/field_quintic_G.txt (solver --field: x psi exact), coarse to fine
#   OUT      the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 5) { print "usage: gnuplot -c ".SCRIPT." COLUMN0 FIELD_1 FIELD_2 FIELD_3 OUT"; exit status 2 }
COLUMN0 = ARG1
FIELDS = ARG2." ".ARG3." ".ARG4
OUT = ARG5
W = 17
H = 13
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(COLUMN0, "label Np abs_error p_U")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
do for [f in FIELDS] {
    problem = require(f, "x psi exact")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
}
set output OUT

AWK_LABEL = AWK_HEADER . \
            '/^#/ || NF == 0 { next } $c["label"] == l { print $c[x], ($c[y] == "NA" ? "NaN" : $c[y]); n++ } ' . \
            'END { if (!n) print -100, 1 }'
pick(f, l, x, y) = sprintf("< awk -v l=%s -v x=%s -v y=%s '%s' '%s'", l, x, y, AWK_LABEL, f)
# A field file: x and (psi - exact)/dx, dx the spacing of the file's particles (uniform here).
AWK_FIELD = AWK_HEADER . \
            '/^#/ || NF == 0 { next } { n++; x[n] = $c["x"]; e[n] = $c["psi"] - $c["exact"] } ' . \
            'END { dx = x[2] - x[1]; for (i = 1; i <= n; i++) print x[i], e[i] / dx }'
field(f) = sprintf("< awk '%s' '%s'", AWK_FIELD, f)
points(f) = int(system(sprintf("grep -vc '^#' '%s'", f))) - 1

LABELS = "cubic_K1 quintic_K1 wendland-c2_K1 gaussian_K1 cubic_K2 quartic_K2"
NAMES = "cubic, h = dx (paper)|quintic, h = dx|Wendland C2, h = dx|Gaussian, h = dx|cubic, h = 2dx|quartic, h = 2dx"
style(i) = word("1 2 3 4 5 6", i) + 0
name(i) = i == 1 ? "cubic, h = dx (paper)" : i == 2 ? "quintic, h = dx" : i == 3 ? "Wendland C2, h = dx" : \
          i == 4 ? "Gaussian, h = dx" : i == 5 ? "cubic, h = 2dx" : "quartic, h = 2dx"

set multiplot
set size 0.5, 0.55
set origin 0, 0.45
set title "(a) |E| of ψ(1/2), no extrapolation"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xrange [3e-5:0.2]
set yrange [1e-10:0.1]
set xlabel "{/Helvetica-Oblique dx}"
set ylabel "|{/Helvetica-Oblique E}|"
set key bottom right Left reverse samplen 2 spacing 1.0 font ",8"
plot for [i=1:6] pick(COLUMN0, word(LABELS, i), "Np", "abs_error") using (1.0/$1):2 \
    with linespoints lt style(i) title name(i)

set origin 0.5, 0.45
set title "(b) apparent order p_U, no extrapolation"
unset logscale y
set format y "%g"
set yrange [0:3]
set ytics 0, 0.5, 3
set ylabel "{/Helvetica-Oblique p_U}"
set key bottom right Left reverse samplen 2 spacing 1.0 font ",8"
plot 2 with lines lc rgb "#AAAAAA" dt (2,2) title "p_m = 2", \
     for [i=1:6] pick(COLUMN0, word(LABELS, i), "Np", "p_U") using (1.0/$1):2 with linespoints lt style(i) title name(i)

set size 1, 0.45
set origin 0, 0
set title "(c) quintic spline at h = dx: error field (ψ − Ψ)/dx"
unset logscale
set format x "%g"
set xrange [0:1]
set xtics 0, 0.125, 1
set autoscale y
set ytics autofreq
set xlabel "{/Helvetica-Oblique x}"
set ylabel "(ψ − Ψ) / {/Helvetica-Oblique dx}"
set key bottom left Left reverse samplen 2 spacing 1.0 font ",8"
plot for [i=1:3] field(word(FIELDS, i)) using 1:2 with linespoints lt (i + 1) ps 0.4 \
    title sprintf("N_p = %d", points(word(FIELDS, i)))
unset multiplot
