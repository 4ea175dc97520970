# fig_ledger_table1.gp - the paper's Table 1 as a grid of reproduction-ledger verdicts: one cell per
# printed |E| (row: the level h, column: the extrapolation m), coloured by its verdict; where the
# paper departs from the exact-arithmetic value, the factor paper/exact is written in the cell.
#
# Usage: gnuplot -c fig_ledger_table1.gp DATA OUT
#   DATA  the ledger's grid, paper/tables/fig_ledger_table1.txt (ledger --grid): columns
#         g Np m code verdict paper exact paper_exact; code 0 reproduced, 1 paper-roundoff,
#         2 our-roundoff, 3 both-roundoff, 4 misprint, 5 differs
#   OUT   the figure, .pdf (report) or .png (preview), e.g. paper/figures/fig_ledger_table1.pdf
SCRIPT = ARG0
if (ARGC != 2) { print "usage: gnuplot -c ".SCRIPT." DATA OUT"; exit status 2 }
DATA = ARG1
OUT = ARG2
W = 17
H = 11
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(DATA, "g Np m code paper_exact")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
c_g = colnum(DATA, "g")
c_np = colnum(DATA, "Np")
c_m = colnum(DATA, "m")
c_code = colnum(DATA, "code")
c_factor = colnum(DATA, "paper_exact")
set output OUT
stats DATA using c_g nooutput
G_LAST = STATS_max

# One colour per verdict (codes 0..5), Okabe-Ito.
set linetype 101 lc rgb "#009E73"
set linetype 102 lc rgb "#E69F00"
set linetype 103 lc rgb "#56B4E9"
set linetype 104 lc rgb "#CC79A7"
set linetype 105 lc rgb "#7F7F7F"
set linetype 106 lc rgb "#D55E00"
set style fill solid 0.85 border lc rgb "#FFFFFF"
set title "The paper's Table 1 (|E| of ψ(1/2), case I) cell by cell: the ledger's verdict, and paper/exact where the paper departs"
set xlabel "extrapolations {/Helvetica-Oblique m}"
set ylabel "level {/Helvetica-Oblique N_p} (h = 1/N_p)"
set xrange [-0.5:10.5]
set yrange [G_LAST + 0.5:0.5]
set xtics 1
set mxtics 1
set ytics 1
set grid noxtics noytics
set bmargin 5
set key at screen 0.5, screen 0.01 center bottom horizontal samplen 1 width 2 font ",8"
level_label(g) = sprintf("%d", 8 * 2**(g - 1))
factor(c) = (column(c_code) == 0) ? "" : strcol(c)
plot DATA using c_m:c_g:(0.48):(0.48):(column(c_code) + 101):ytic(level_label(column(c_g))) \
          with boxxyerror lc variable notitle, \
     DATA using c_m:c_g:(factor(c_factor)) with labels font ",8" notitle, \
     for [k=0:5] NaN with boxes lt (101 + k) title word("reproduced paper-roundoff our-roundoff both-roundoff misprint differs", k + 1)
