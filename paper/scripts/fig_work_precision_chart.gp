# fig_work_precision_chart.gp - the work-precision chart of one case (loaded by
# fig_work_precision_caseN.gp after figlib.gp, never run alone).
#
# The caller has loaded figlib.gp and defined:
#   DATA   the work_precision program's points, data/timing/work_precision.txt (columns case var
#          precision Np m cpu_solve_s cpu_rre_s cpu_s abs_error frontier; machine-dependent cpu_*)
#   CASE   the case to draw, as the file writes it: "I", "II" or "III"
# Draws |E| against CPU seconds, log-log, psi(1/2) in panel (a) and psi_mean in panel (b), one colour
# per precision: plain refinement (m = 0, one point per level) dashed with open symbols, the RRE
# frontier (the points no cheaper point matches in error, any m) solid with filled symbols; grey
# lines: the targets of the cost table (work_precision_costs.txt). The key is outside the plots, on
# the right, so that it never covers data. The y axis spans the useful band: from the largest error
# down to the binary128 round-off floor region (1e-34; errors an extrapolation hits to the last bit
# lie below and are left out, as are |E| = 0).

problem = require(DATA, "case var precision Np m cpu_s abs_error frontier")
if (strlen(problem) > 0) { print SCRIPT.": error: ".problem; exit status 1 }

YFLOOR = 1e-34
array TARGETS[4] = [1e-8, 1e-16, 1e-24, 1e-30]   # the cost table's targets
AWK_HEAD = AWK_HEADER
# cpu_s abs_error of one series: plain (m == 0, in level order) or the frontier (sorted by cost).
AWK_PLAIN = AWK_HEAD . '$c["case"] == cs && $c["var"] == v && $c["precision"] == p && $c["m"] == 0 && $c["abs_error"] > 0 { print $c["cpu_s"], $c["abs_error"] }'
AWK_FRONTIER = AWK_HEAD . '$c["case"] == cs && $c["var"] == v && $c["precision"] == p && $c["frontier"] == "yes" && $c["abs_error"] > 0 { print $c["cpu_s"], $c["abs_error"] }'
plain(v, p) = sprintf("< awk -v cs=%s -v v=%s -v p=%s '%s' '%s'", CASE, v, p, AWK_PLAIN, DATA)
frontier(v, p) = sprintf("< awk -v cs=%s -v v=%s -v p=%s '%s' '%s' | sort -g", CASE, v, p, AWK_FRONTIER, DATA)
AWK_COUNT = AWK_HEAD . '$c["case"] == cs && $c["precision"] == p && $c["abs_error"] > 0 { n++ } END { print n + 0 }'
count(p) = int(system(sprintf("awk -v cs=%s -v p=%s '%s' '%s'", CASE, p, AWK_COUNT, DATA)))
AWK_RANGE = AWK_HEAD . '$c["case"] == cs && $c["abs_error"] > f { v = $c[y] + 0; if (n++ == 0 || v < lo) lo = v; if (v > hi) hi = v } END { if (n) print lo, hi; else print 0, 0 }'
range_of(y) = system(sprintf("awk -v cs=%s -v y=%s -v f=%g '%s' '%s'", CASE, y, YFLOOR, AWK_RANGE, DATA))

xr = range_of("cpu_s")
yr = range_of("abs_error")
if (real(word(xr, 2)) <= 0) { print SCRIPT.": error: '".DATA."' has no point of case ".CASE." (run the work_precision program)"; exit status 1 }
xmin = 10**floor(log10(real(word(xr, 1))))
xmax = 10**ceil(log10(real(word(xr, 2))))
ymin = 10**floor(log10(real(word(yr, 1))))
if (ymin < YFLOOR) { ymin = YFLOOR }
ymax = 10**ceil(log10(real(word(yr, 2))))

PRECISIONS = "double long-double float128 50 100"
array NAMES[5] = ["double", "long double", "binary128", "50 digits", "100 digits"]
array COLOURS[5] = ["#E69F00", "#56B4E9", "#000000", "#009E73", "#CC79A7"]
array SYMBOL[5] = [5, 9, 7, 13, 11]   # filled square, triangle, circle, diamond, inverted triangle
array HOLLOW[5] = [4, 8, 6, 12, 10]   # the same, open

set output OUT      # only now: a failed check leaves no output file behind

ACTIVE = ""
do for [i = 1:5] { if (count(word(PRECISIONS, i)) > 0) { ACTIVE = ACTIVE . " " . i } }

set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xrange [xmin:xmax]
set yrange [ymin:ymax]
set xtics 10 nomirror
set mxtics 10
decades = log10(ymax / ymin)
step = decades > 24 ? 4 : decades > 12 ? 2 : 1
set ytics 10**(step * floor(log10(ymin) / step)), 10**step nomirror
set mytics step
set xlabel "CPU seconds (solves of the levels used + RRE)"
set grid xtics ytics lc rgb "#DDDDDD" lw 0.5 dt solid
set multiplot layout 1, 2 margins 0.09, 0.80, 0.14, 0.90 spacing 0.07
do for [panel = 1:2] {
    VAR = panel == 1 ? "mid" : "mean"
    set title panel == 1 ? "(a) ψ(1/2)" : "(b) ψ_{mean}"
    set ylabel panel == 1 ? "|{/Helvetica-Oblique E}|" : ""
    if (panel == 1) { set key at screen 0.995, screen 0.90 right top vertical Left reverse samplen 3 spacing 1.15 font ",8" title "precision" } else { unset key }
    plot for [k in ACTIVE] frontier(VAR, word(PRECISIONS, int(k))) using 1:2 with linespoints \
             lc rgb COLOURS[int(k)] dt solid pt SYMBOL[int(k)] ps 0.6 lw 1.4 title NAMES[int(k)], \
         for [k in ACTIVE] plain(VAR, word(PRECISIONS, int(k))) using 1:2 with linespoints \
             lc rgb COLOURS[int(k)] dt (6, 4) pt HOLLOW[int(k)] ps 0.6 lw 1.1 notitle, \
         for [i = 1:4] TARGETS[i] with lines lc rgb "#999999" dt (2, 3) lw 1 notitle, \
         NaN with linespoints lc rgb "#555555" dt solid pt 7 ps 0.6 lw 1.4 title "RRE frontier", \
         NaN with linespoints lc rgb "#555555" dt (6, 4) pt 6 ps 0.6 lw 1.1 title "plain (m = 0)", \
         NaN with lines lc rgb "#999999" dt (2, 3) lw 1 title "targets"
}
unset multiplot
