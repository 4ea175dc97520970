# fig_study5_fixed_dt.gp - failure study 5: case III with a fixed time step instead of
# dt = h. psi(1/2), cubic spline, binary128, known-order RRE (Eq. 33): (a), (b) |E| against h for
# m = 0 .. 3 with dt = 1/64 and dt = 1/1024; the dashed line is Crank-Nicolson's temporal error at
# that dt (h -> 0 limit, study_summary cn-floor), where every column stops. (c) p_U and p_E of the
# m = 1 column for the two fixed steps and for the paper's dt = h: p_U keeps the a-priori order 4
# while p_E falls to 0. (d) rre's diagnosis of the dt = 1/64 triangle: the differences are
# asymptotic in h, and rre says ok.
#
# Usage: gnuplot -c fig_study5_fixed_dt.gp DT64 FLOOR64 DT1024 FLOOR1024 DTH OUT
#   DT64, DT1024  data/studies/fixed_dt/case3_dtN_mid_known.txt (rre, known orders, exact value)
#   FLOORn        data/studies/fixed_dt/cn_floor_dtN.txt (key value: floor-mid)
#   DTH           data/rre/case3_cubic_mid_known.txt (the paper's dt = h)
#   OUT           the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 6) { print "usage: gnuplot -c ".SCRIPT." DT64 FLOOR64 DT1024 FLOOR1024 DTH OUT"; exit status 2 }
D64 = ARG1
F64 = ARG2
D1024 = ARG3
F1024 = ARG4
DH = ARG5
OUT = ARG6
W = 17
H = 14
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

do for [f in D64." ".D1024." ".DH] {
    problem = require(f, "h m abs_error p_U p_E diagnosis")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
}
do for [f in F64." ".F1024] {
    problem = require(f, "key value")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
}
keyvalue(f, k) = real(system(sprintf("awk '$1 == \"%s\" { print $2 }' '%s'", k, f)))
FLOOR64 = keyvalue(F64, "floor-mid")
FLOOR1024 = keyvalue(F1024, "floor-mid")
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
    f = panel == 1 ? D64 : D1024
    floor = panel == 1 ? FLOOR64 : FLOOR1024
    set title sprintf("(%s) |E| of ψ(1/2), dt = 1/%d", panel == 1 ? "a" : "b", panel == 1 ? 64 : 1024)
    set logscale xy
    set format x "10^{%L}"
    set format y "10^{%L}"
    set xrange [3e-4:0.2]
    set yrange [1e-12:1e-3]
    set xlabel "{/Helvetica-Oblique h}"
    set ylabel "|{/Helvetica-Oblique E}|"
    set key bottom right Left reverse samplen 2 spacing 1.0 font ",8"
    plot for [m=0:3] sel(f, m, "h", "abs_error") using 1:($2 > 0 ? $2 : NaN) with linespoints lt (m + 1) \
            title sprintf("{/Helvetica-Oblique m} = %d", m), \
         floor with lines lc rgb "#666666" dt (4,2) title "CN's temporal error at this dt"
}
set title "(c) orders of the m = 1 column"
unset logscale y
set format y "%g"
set yrange [-0.5:5]
set ytics 0, 1, 5
set xrange [3e-4:0.2]
set ylabel "order"
set key at graph 0.02, graph 0.68 left top Left reverse samplen 2 spacing 1.0 font ",8"  # between the orders near 4 and 0
plot sel(D64, 1, "h", "p_U") using 1:2 with linespoints lt 5 pt 6 title "p_U, dt = 1/64", \
     sel(D64, 1, "h", "p_E") using 1:2 with linespoints lt 5 pt 7 dt (4,2) title "p_E, dt = 1/64", \
     sel(D1024, 1, "h", "p_U") using 1:2 with linespoints lt 6 pt 4 title "p_U, dt = 1/1024", \
     sel(D1024, 1, "h", "p_E") using 1:2 with linespoints lt 6 pt 5 dt (4,2) title "p_E, dt = 1/1024", \
     sel(DH, 1, "h", "p_E") using 1:2 with linespoints lt 1 pt 1 dt (4,2) title "p_E, dt = h (paper)"
set title "(d) rre's diagnosis, dt = 1/64"
set logscale x 2
set format x "%g"
set xrange [5:1.4 * 2**11]
set xtics ("8" 8, "64" 64, "512" 512, "2048" 2048)
set yrange [-0.5:8.5]
set ytics 0, 2, 8
set xlabel "{/Helvetica-Oblique N_p}"
set ylabel "{/Helvetica-Oblique m}"
set key inside top left Left reverse samplen 1 spacing 1.0 font ",8" box opaque
plot diagnoses(D64) using 1:2:3 with points pt 5 ps 0.9 lc rgb variable notitle, \
     for [i=1:6] NaN with points pt 5 ps 0.9 lc rgb word(DIAG_RGB, i) title word(DIAG_NAMES, i)
unset multiplot
