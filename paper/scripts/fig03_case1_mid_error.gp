# fig03_case1_mid_error.gp - Fig. 3 of da Silva et al. (2022): the discretization error |E| of psi(1/2)
# against h, one series per extrapolation m, case I (Psi'' = e^x, steady), cubic spline.
#
# The paper's own Table 1 values of the same cells are drawn over ours as open circles.
#
# Usage: gnuplot -c fig03_case1_mid_error.gp DATA PAPER OUT
#   DATA  rre output with known orders (Eq. 33) and the exact value, data/rre/case1_cubic_mid_known.txt
#         (rre --var psi_mid --orders known --exact-column exact_mid)
#   PAPER the ledger's Table 1 grid, paper/tables/fig_ledger_table1.txt (ledger --grid)
#   OUT   the figure, .pdf (report) or .png (preview), e.g. paper/figures/fig03_case1_mid_error.pdf
SCRIPT = ARG0
if (ARGC != 3) { print "usage: gnuplot -c ".SCRIPT." DATA PAPER OUT"; exit status 2 }
DATA = ARG1
PAPER = ARG2
OUT = ARG3
TITLE = "Case I, ψ(1/2), cubic spline"
MMAX = 7      # the paper's Fig. 3 stops at m = 7, where every series has reached round-off
W = 14
H = 8.5
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"
load here(ARG0, strlen(ARG0))."errorplot.gp"
