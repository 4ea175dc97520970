# errorplot.gp - the |E| against h chart of Figs. 3, 5, 7, 9, 11 and 13 (loaded by their scripts).
#
# The caller has loaded figlib.gp and defined:
#   DATA    rre output with known orders and the exact value (columns h, m, abs_error)
#   TITLE   the case, variable and kernel, drawn above the chart
#   MMAX    the last extrapolation drawn (series m = 0 .. MMAX that exist in DATA)
#   PAPER   optional: the paper's own |E| of the same cells (columns Np, m, paper: the ledger's
#           Table 1 grid, paper/tables/fig_ledger_table1.txt), drawn as open circles, "" for none
# Zero errors (an extrapolation that hits the exact value to the last bit) have no logarithm and
# are left out.

problem = require(DATA, "h m abs_error")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
last = maxm(DATA, "abs_error")
if (last < 0) { print ARG0.": error: '".DATA."' has no abs_error value (was rre run with the exact value?)"; exit status 1 }
if (last > MMAX) { last = MMAX }
set output OUT      # only now: a failed check leaves no output file behind

set title TITLE
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xrange [1e-5:0.2]
set xlabel "{/Helvetica-Oblique h}"
set ylabel "|{/Helvetica-Oblique E}|  =  |Ψ − ψ_{{/Helvetica-Oblique m}}|"
set ytics 1e-35, 1e5, 1
set mytics 5
set key outside right center vertical Left reverse samplen 2.5 spacing 1.1 title "RRE, Eq. (33)"
if (!exists("PAPER")) { PAPER = "" }
if (strlen(PAPER) > 0) {
    problem = require(PAPER, "Np m paper")
    if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
    plot for [m=0:last] sel(DATA, m, "h", "abs_error") using 1:($2 > 0 ? $2 : NaN) \
             with linespoints lt (m + 1) title sprintf("{/Helvetica-Oblique m} = %d", m), \
         for [m=0:last] sel(PAPER, m, "Np", "paper") using (1 / $1):($2 > 0 ? $2 : NaN) \
             with points lt (m + 1) pt 6 ps 1.1 title (m == 0 ? "the paper's Table 1 (open)" : "")
} else {
    plot for [m=0:last] sel(DATA, m, "h", "abs_error") using 1:($2 > 0 ? $2 : NaN) \
        with linespoints lt (m + 1) title sprintf("{/Helvetica-Oblique m} = %d", m)
}
