# fig15_case3_best_orders.gp - Fig. 15 of da Silva et al. (2022), reconciled with Table 4:
# effective orders p_E of psi(1/2) and psi_mean per extrapolation m against the a priori p_m,
# case III (Psi_t = Psi_xx, Crank-Nicolson, t = 1), cubic spline. At each m the level that
# decides the one criterion (best_orders.cpp): filled where ours is within the criterion's band
# u + d of p_m (obtained), a cross where it is not; open symbols: the exact-arithmetic p_E at the
# same level (the scheme's own order there, no round-off). Numbers: that level N_p. Panel (b)
# magnifies p_E - p_m with each cell's band u + d (our bound plus the exact sequence's drift):
# 12.12, 14.10 and 16.35 at N_p = 2048 lie inside theirs, the drift of exact arithmetic itself.
#
# Usage: gnuplot -c fig15_case3_best_orders.gp DATA OUT
#   DATA  best_orders output, paper/tables/fig15_best_orders.txt
#   OUT   the figure, .pdf (report) or .png (preview), e.g. paper/figures/fig15_case3_best_orders.pdf
SCRIPT = ARG0
if (ARGC != 2) { print "usage: gnuplot -c ".SCRIPT." DATA OUT"; exit status 2 }
DATA = ARG1
OUT = ARG2
W = 17
H = 9
here(s, i) = (i < 1) ? "" : (s[i:i] eq "/" ? s[1:i] : here(s, i - 1))
load here(ARG0, strlen(ARG0))."figlib.gp"

problem = require(DATA, "m p_m Np_mid p_E_mid p_E_exact_mid band_mid obtained_mid Np_mean p_E_mean p_E_exact_mean band_mean obtained_mean")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }
c_m = colnum(DATA, "m")
c_pm = colnum(DATA, "p_m")
c_np_mid = colnum(DATA, "Np_mid")
c_pe_mid = colnum(DATA, "p_E_mid")
c_px_mid = colnum(DATA, "p_E_exact_mid")
c_ok_mid = colnum(DATA, "obtained_mid")
c_band_mid = colnum(DATA, "band_mid")
c_band_mean = colnum(DATA, "band_mean")
c_np_mean = colnum(DATA, "Np_mean")
c_pe_mean = colnum(DATA, "p_E_mean")
c_px_mean = colnum(DATA, "p_E_exact_mean")
c_ok_mean = colnum(DATA, "obtained_mean")
set output OUT
stats DATA using c_m nooutput
M_LAST = STATS_max

set multiplot layout 1, 2 title "Case III, ψ(1/2) and ψ_{mean}, cubic spline: p_E at the level deciding each m"
set xlabel "extrapolations {/Helvetica-Oblique m}"
set xrange [-0.5:M_LAST + 0.8]
set xtics 1
set mxtics 1
set mytics 1
yes(c, y) = strcol(c) eq "yes" ? column(y) : NaN
no(c, y) = strcol(c) eq "yes" ? NaN : column(y)
set title "(a) orders"
set ylabel "order of accuracy"
set yrange [-1:2 * M_LAST + 5]
set ytics 2
set key top left Left reverse samplen 2 spacing 1.1 font ",8"
set label 1 "numbers: the level {/Helvetica-Oblique N_p}" at graph 0.03, graph 0.66 left font ",8"
plot DATA using c_m:c_pm with linespoints lt 1 dt (6,3) pt 0 lw 1 title "{/Helvetica-Oblique p_m} (a priori, Eq. 34)", \
     DATA using c_m:(yes(c_ok_mid, c_pe_mid)) with points lt 6 pt 7 ps 0.8 title "ψ(1/2), obtained (within u + d)", \
     DATA using c_m:(no(c_ok_mid, c_pe_mid)) with points lt 6 pt 2 ps 0.9 title "ψ(1/2), not obtained", \
     DATA using c_m:c_px_mid with points lt 6 pt 6 ps 1.3 title "ψ(1/2), exact arithmetic", \
     DATA using c_m:(yes(c_ok_mean, c_pe_mean)) with points lt 5 pt 5 ps 0.7 title "ψ_{mean}, obtained", \
     DATA using c_m:(no(c_ok_mean, c_pe_mean)) with points lt 5 pt 1 ps 0.9 title "ψ_{mean}, not obtained", \
     DATA using c_m:c_px_mean with points lt 5 pt 4 ps 1.4 title "ψ_{mean}, exact arithmetic", \
     DATA using (column(c_m) - 0.15):(column(c_pe_mid) + 1.0):(sprintf("%d", column(c_np_mid))) \
          with labels font ",8" tc lt 6 notitle, \
     DATA using (column(c_m) + 0.15):(column(c_pe_mean) - 1.0):(sprintf("%d", column(c_np_mean))) \
          with labels font ",8" tc lt 5 notitle
unset label 1
set title "(b) departure from p_m, with each cell's band u + d"
set ylabel "{/Helvetica-Oblique p}_E - {/Helvetica-Oblique p_m}"
set yrange [-0.45:0.45]
set ytics 0.1
set format y "%.1f"
unset key
set label 2 "bars: the band u + d of ψ(1/2) (left) and ψ_{mean} (right)" at graph 0.03, graph 0.94 left font ",8"
band(c) = strcol(c) eq "NA" ? NaN : column(c)
plot DATA using (column(c_m) - 0.12):(0):(band(c_band_mid)) with yerrorbars lt 6 pt 0 lw 2 notitle, \
     DATA using (column(c_m) + 0.12):(0):(band(c_band_mean)) with yerrorbars lt 5 pt 0 lw 2 notitle, \
     DATA using c_m:(yes(c_ok_mid, c_pe_mid) - column(c_pm)) with points lt 6 pt 7 ps 0.8, \
     DATA using c_m:(no(c_ok_mid, c_pe_mid) - column(c_pm)) with points lt 6 pt 2 ps 0.9, \
     DATA using c_m:(column(c_px_mid) - column(c_pm)) with points lt 6 pt 6 ps 1.3, \
     DATA using c_m:(yes(c_ok_mean, c_pe_mean) - column(c_pm)) with points lt 5 pt 5 ps 0.7, \
     DATA using c_m:(no(c_ok_mean, c_pe_mean) - column(c_pm)) with points lt 5 pt 1 ps 0.9, \
     DATA using c_m:(column(c_px_mean) - column(c_pm)) with points lt 5 pt 4 ps 1.4
unset multiplot
