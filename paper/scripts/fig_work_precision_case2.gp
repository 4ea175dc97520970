# fig_work_precision_case2.gp - work against precision, case II (Psi'' = -pi^2 sin(pi x), steady),
# cubic spline: |E| of psi(1/2) against CPU seconds, plain refinement and the RRE frontier (known
# orders, Eq. 33) in every precision the pipeline runs (fig_work_precision_chart.gp draws it).
#
# Usage: gnuplot -c fig_work_precision_case2.gp DATA OUT
#   DATA  the work_precision program's points, data/timing/work_precision.txt (machine-dependent)
#   OUT   the figure, .pdf (report) or .png (preview), e.g. paper/figures/fig_work_precision_case2.pdf
SCRIPT = ARG0
if (ARGC != 2) { print "usage: gnuplot -c ".SCRIPT." DATA OUT"; exit status 2 }
DATA = ARG1
OUT = ARG2
CASE = "II"
W = 17
H = 8.5
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"
load here(ARG0, strlen(ARG0))."fig_work_precision_chart.gp"
