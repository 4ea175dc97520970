# fig_study6_step.gp - failure study 6: Crank-Nicolson with a non-smooth initial value.
# Case III with psi(x, 0) = 1 on |x - 1/2| < 1/4 (a step), psi(1/2), cubic spline, binary128,
# known-order RRE (Eq. 33): (a), (b) |E| against h for m = 0 .. 2 at dt = h (the paper's step) and
# dt = h/4; filled symbols E > 0, open symbols E < 0 (E = Psi - psi). CN is A-stable but not
# L-stable: its factor tends to -1 for the step's fast modes, which survive to t = 1 at dt = h and
# make the error change sign from level to level. (c), (d) rre's diagnosis of both triangles.
#
# Usage: gnuplot -c fig_study6_step.gp STEP_R1 STEP_R4 OUT
#   STEP_Rr  data/studies/step/case3_step_Rr_mid_known.txt (rre, known orders, exact value; r steps per h)
#   OUT      the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 3) { print "usage: gnuplot -c ".SCRIPT." STEP_R1 STEP_R4 OUT"; exit status 2 }
R1 = ARG1
R4 = ARG2
OUT = ARG3
W = 17
H = 14
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

do for [f in R1." ".R4] {
    problem = require(f, "h m error abs_error diagnosis")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
}
set output OUT

AWK_DIAG = AWK_HEADER . \
           '/^#/ || NF == 0 { next } { d = $c["diagnosis"]; ' . \
           'k = d == "ok" ? 40563 : d == "roundoff" ? 10066329 : d == "oscillating" ? 13983232 : ' . \
           'd == "divergent" ? 13400487 : d == "non-asymptotic" ? 15114000 : 14540253; print $c["Np"], $c["m"], k }'
diagnoses(f) = sprintf("< awk '%s' '%s'", AWK_DIAG, f)
DIAG_NAMES = "ok roundoff oscillating divergent non-asymptotic NA"
DIAG_RGB = "#009E73 #999999 #D55E00 #CC79A7 #E69F00 #DDDDDD"

set multiplot layout 2, 2 margins 0.08, 0.97, 0.07, 0.95 spacing 0.1, 0.1
do for [panel=1:2] {
    f = panel == 1 ? R1 : R4
    set title panel == 1 ? "(a) |E| of ψ(1/2), step, dt = h" : "(b) |E| of ψ(1/2), step, dt = h/4"
    set logscale xy
    set format x "10^{%L}"
    set format y "10^{%L}"
    set xrange [3e-4:0.2]
    set yrange [1e-20:1]
    set ytics 1e-20, 1e4, 1
    set xlabel "{/Helvetica-Oblique h}"
    set ylabel "|{/Helvetica-Oblique E}|"
    set key bottom right Left reverse samplen 2 spacing 1.0 font ",8"
    plot for [m=0:2] sel(f, m, "h", "abs_error") using 1:($2 > 0 ? $2 : NaN) with lines lt (m + 1) \
            title sprintf("{/Helvetica-Oblique m} = %d", m), \
         for [m=0:2] sel(f, m, "h", "error") using 1:($2 > 0 ? $2 : NaN) with points lt (m + 1) pt 7 ps 0.6 notitle, \
         for [m=0:2] sel(f, m, "h", "error") using 1:($2 < 0 ? -$2 : NaN) with points lt (m + 1) pt 6 ps 0.8 notitle, \
         NaN with points lc rgb "#000000" pt 7 ps 0.6 title "E > 0", \
         NaN with points lc rgb "#000000" pt 6 ps 0.8 title "E < 0"
}
set ytics autofreq
do for [panel=1:2] {
    f = panel == 1 ? R1 : R4
    set title panel == 1 ? "(c) rre's diagnosis, dt = h" : "(d) rre's diagnosis, dt = h/4"
    set logscale x 2
    unset logscale y
    set format x "%g"
    set format y "%g"
    set xrange [5:1.4 * 2**11]
    set xtics ("8" 8, "64" 64, "512" 512, "2048" 2048)
    set yrange [-0.5:8.5]
    set ytics 0, 2, 8
    set xlabel "{/Helvetica-Oblique N_p}"
    set ylabel "{/Helvetica-Oblique m}"
    set key top left Left reverse samplen 1 spacing 1.0 font ",8" box opaque
    plot diagnoses(f) using 1:2:3 with points pt 5 ps 0.9 lc rgb variable notitle, \
         for [i=1:6] NaN with points pt 5 ps 0.9 lc rgb word(DIAG_RGB, i) title word(DIAG_NAMES, i)
}
unset multiplot
