# fig_study1_precision.gp - failure study 1: precision. For cases I, II and III, psi(1/2),
# known-order RRE (Eq. 33): (left) the smallest |E| over m at each level, one line per precision,
# where the floor of each precision shows; (right) per extrapolation m, the effective order p_E
# of the cell rre diagnoses `ok` closest to p_m, against p_m (each precision shifted slightly along
# x): a point on the diagonal is an order obtained; a precision's points stop where round-off
# leaves no ok cell.
#
# Usage: gnuplot -c fig_study1_precision.gp FLOORS_I ORDERS_I FLOORS_II ORDERS_II FLOORS_III ORDERS_III OUT
#   FLOORS_N  data/studies/precision/floors_caseN.txt (study_summary floors: Np, then |E| per precision)
#   ORDERS_N  data/studies/precision/orders_caseN.txt (study_summary orders: m p_m, then p_E per precision)
#   OUT       the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 7) { print "usage: gnuplot -c ".SCRIPT." FLOORS_I ORDERS_I FLOORS_II ORDERS_II FLOORS_III ORDERS_III OUT"; exit status 2 }
array F[3]
array O[3]
F[1] = ARG1; O[1] = ARG2; F[2] = ARG3; O[2] = ARG4; F[3] = ARG5; O[3] = ARG6
OUT = ARG7
W = 17
H = 19
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

do for [c=1:3] {
    problem = require(F[c], "Np float128")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
    problem = require(O[c], "m p_m float128")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
}
set output OUT

# One style per precision, the same in every panel.
PRECISIONS = "double long-double float128 50 100"
NAMES = "double|long double|binary128|50 digits|100 digits"
style(i) = word("2 3 1 5 6", i) + 0
name(i) = i == 1 ? "double" : i == 2 ? "long double" : i == 3 ? "binary128" : i == 4 ? "50 digits" : "100 digits"
CASE = "I II III"

set multiplot layout 3, 2 margins 0.09, 0.97, 0.06, 0.95 spacing 0.09, 0.07
do for [c=1:3] {
    # left: floors
    set title sprintf("Case %s, ψ(1/2): smallest |E| over m", word(CASE, c))
    set logscale xy
    set format x "10^{%L}"
    set format y "10^{%L}"
    set xrange [1e-5:0.2]
    set yrange [1e-100:1e-2]
    set ytics 1e-100, 1e10, 1
    set mytics 1
    set xlabel "{/Helvetica-Oblique h}"
    set ylabel "min_{/Helvetica-Oblique m} |{/Helvetica-Oblique E}|"
    set key bottom left Left reverse samplen 2 spacing 0.9 font ",8"
    # Only the precisions the file has (case III has no 50-digit run).
    cmd = ""
    do for [i=1:5] {
        if (has(F[c], word(PRECISIONS, i))) {
            cmd = cmd.(strlen(cmd) > 0 ? ", " : "").sprintf("'%s' using (1.0/$1):%d with linespoints lt %d title '%s'", \
                  F[c], colnum(F[c], word(PRECISIONS, i)), style(i), name(i))
        }
    }
    eval "plot ".cmd
    # right: orders obtained
    set title sprintf("Case %s, ψ(1/2): {/Helvetica-Oblique p_E} of the ok cell nearest {/Helvetica-Oblique p_m}", word(CASE, c))
    unset logscale
    set format x "%g"
    set format y "%g"
    set xrange [0:28]
    set yrange [0:28]
    set xtics 0, 4, 28
    set ytics 0, 4, 28
    set mxtics 2
    set mytics 2
    set xlabel "{/Helvetica-Oblique p_m} = 2 + 2{/Helvetica-Oblique m}"
    set ylabel "{/Helvetica-Oblique p_E}"
    set key top left Left reverse samplen 2 spacing 0.9 font ",8"
    # Points only, each precision shifted a little along x so that coinciding orders stay visible.
    cmd = "x with lines lc rgb '#AAAAAA' dt (2,2) notitle"
    do for [i=1:5] {
        if (has(O[c], word(PRECISIONS, i))) {
            cmd = cmd.sprintf(", '%s' using ($2 + %g):%d with points lt %d title '%s'", \
                  O[c], 0.35 * (i - 3), colnum(O[c], word(PRECISIONS, i)), style(i), name(i))
        }
    }
    eval "plot ".cmd
    set xtics autofreq
    set ytics autofreq
}
unset multiplot
