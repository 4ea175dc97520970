# fig_study1_table1_cells.gp - failure study 1: which of the paper's Table 1 cells below
# 1e-26 are discretization error and which are round-off noise. Each cell (level, m) is a point at
# x = its round-off-free |E| (the 100-digit run) and y = the |E| printed by the paper (triangles)
# or computed by our binary128 run (circles). On the diagonal (within the shaded band: the
# `discretization` verdict) the number is the discretization error; far above it (beyond the
# dashed factor-10 lines: `noise`) the number is round-off.
#
# Usage: gnuplot -c fig_study1_table1_cells.gp CELLS OUT
#   CELLS  data/studies/precision/table1_cells.txt (study_summary table1: id Np m paper float128
#          digits100 paper_ratio float128_ratio paper_verdict float128_verdict)
#   OUT    the figure, .pdf (report) or .png (preview)
SCRIPT = ARG0
if (ARGC != 2) { print "usage: gnuplot -c ".SCRIPT." CELLS OUT"; exit status 2 }
CELLS = ARG1
OUT = ARG2
W = 17
H = 8.5
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(CELLS, "paper float128 digits100")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
# The band of the verdicts, from the file's own comment line (close, far), so that the figure
# follows the thresholds the Makefile passes.
CLOSE = real(system(sprintf("sed -n 's/^# verdict: discretization when |ratio - 1| <= \\([^,]*\\),.*/\\1/p' '%s'", CELLS)))
FAR = real(system(sprintf("sed -n 's/.*noise when ratio > \\([^ ]*\\) or.*/\\1/p' '%s'", CELLS)))
if (CLOSE <= 0 || FAR <= 1) { print SCRIPT.": error: '".CELLS."' has no verdict thresholds line"; exit status 1 }
# The columns' positions, looked up once (colnum runs a command; inside `using` it would run per point).
c_exact = colnum(CELLS, "digits100")
c_ours = colnum(CELLS, "float128")
c_paper = colnum(CELLS, "paper")
set output OUT

set multiplot layout 1, 2 margins 0.08, 0.98, 0.12, 0.85 spacing 0.08 \
    title "Table 1 cells below 10^{-26}: printed |E| against the round-off-free |E|"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set mxtics 1
set mytics 1
set samples 400
set xlabel "|{/Helvetica-Oblique E}|, 100-digit run (discretization error only)"
set ylabel "|{/Helvetica-Oblique E}|, paper or our binary128 run"
do for [panel=1:2] {
    if (panel == 1) {
        set title "(a) all cells"
        set xrange [1e-95:1e-25]
        set xtics 1e-95, 1e10, 1e-25
        set key off
    } else {
        set title "(b) near the diagonal"
        set xrange [1e-34:1e-25]
        set xtics 1e-34, 10, 1e-25
        set key bottom right Left reverse samplen 1.5 spacing 1.1 font ",8" box opaque
    }
    set yrange [1e-34:1e-25]
    set ytics 1e-34, 10, 1e-25
    plot '+' using 1:($1 * (1 - CLOSE)):($1 * (1 + CLOSE)) with filledcurves lc rgb "#DDDDDD" \
            title "discretization error", \
         x * FAR with lines lc rgb "#888888" dt (4,2) title sprintf("factor %g: beyond, noise", FAR), \
         x / FAR with lines lc rgb "#888888" dt (4,2) notitle, \
         CELLS using c_exact:c_ours \
            with points lt 3 pt 6 ps 0.7 title "our binary128 run", \
         CELLS using c_exact:c_paper \
            with points lt 5 pt 9 ps 0.8 title "the paper's Table 1"
}
unset multiplot
