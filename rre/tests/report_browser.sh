#!/usr/bin/env bash
# rre --report in a real browser: headless Chromium loads the HTML report of a levels file, and
# the test checks what it renders, not the HTML text alone:
#   - the DOM after loading (--dump-dom) holds the convergence plot (an <svg> with one curve per m
#     and the band), the triangle grid with its coloured cells, and the three results, whose
#     numbers are the ones `rre --best/--gci/--lsq --summary` print for the same file;
#   - the screenshot is a PNG of the page that is not blank (many colours, much non-white).
# Usage: report_browser.sh RRE LEVELS_FILE WORKDIR [SCREENSHOT_COPY]
#   (exit 77, skipped, without chromium, gnuplot or python3-PIL)
set -u
rre=$1 levels=$2 work=$3 copy=${4:-}
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || { echo "SKIP: no chromium"; exit 77; }
command -v gnuplot >/dev/null || { echo "SKIP: no gnuplot"; exit 77; }
/usr/bin/python3 -c 'import PIL' 2>/dev/null || { echo "SKIP: no python3-PIL"; exit 77; }
mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

vars=(--var psi_mid --exact-column exact_mid)
"$rre" "$levels" "${vars[@]}" --report "$work/report.html" || { echo "FAIL: rre --report"; exit 1; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
browser() {
    timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars \
        --user-data-dir="$profile" "$@" "file://$(cd "$work" && pwd)/report.html" 2>"$work/chromium.err"
}
browser --dump-dom >"$work/dom.html" || fail "chromium --dump-dom failed: $(tail -1 "$work/chromium.err")"
browser --screenshot="$work/report.png" --window-size=1200,1900 >/dev/null ||
    fail "chromium --screenshot failed: $(tail -1 "$work/chromium.err")"

# The numbers of the page: what rre's one-line results give for the same file (the part before
# the parenthesis: value ± U).
for mode in best gci lsq; do
    line=$("$rre" "$levels" --$mode --var psi_mid --summary)
    number=${line#psi_mid = }
    number=${number%% (*}
    grep -qF -- "$number" "$work/dom.html" || fail "the page lacks the --$mode result '$number'"
done
/usr/bin/python3 - "$work/dom.html" "$work/report.png" <<'PY' || failures=$((failures + 1))
import re, sys
from html.parser import HTMLParser
from PIL import Image

dom = open(sys.argv[1], encoding="utf-8").read()
problems = []

class Counter(HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.svg, self.paths, self.triangle_cells, self.coloured = [], 0, 0, 0, 0
    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.stack.append((tag, attrs.get("class", "")))
        if tag == "svg":
            self.svg += 1
        if tag == "path" and any(t == "svg" for t, _ in self.stack):
            self.paths += 1
        if tag == "td" and any(t == "table" and c == "triangle" for t, c in self.stack):
            self.triangle_cells += 1
            if "background:#a6dba0" in attrs.get("style", "").replace(" ", ""):
                self.coloured += 1
    def handle_endtag(self, tag):
        while self.stack and self.stack.pop()[0] != tag:
            pass

counter = Counter()
counter.feed(dom)
if counter.svg != 1:
    problems.append(f"{counter.svg} <svg> elements, expected the one convergence plot")
if counter.paths < 10:
    problems.append(f"the plot has {counter.paths} paths: no curves")
curves = sorted(set(int(m) for m in re.findall(r"<title>m = (\d+)</title>", dom)))
if len(curves) < 3:
    problems.append(f"the plot's key names curves {curves}: expected one per m")
if "U of the best estimate" not in dom:
    problems.append("the plot has no band of the best estimate")
if counter.triangle_cells < 14 or counter.coloured < 5:
    problems.append(f"the triangle grid has {counter.triangle_cells} cells, {counter.coloured} coloured ok")
for heading in ("Provenance", "Results", "Convergence", "The triangle, by diagnosis", "Warnings"):
    if f">{heading}</h" not in dom:
        problems.append(f"no heading {heading!r}")

image = Image.open(sys.argv[2]).convert("RGB")
small = image.resize((300, 475))
pixels = list(small.getdata())
colours = len(set(pixels))
ink = sum(1 for p in pixels if p != (255, 255, 255)) / len(pixels)
if image.size != (1200, 1900):
    problems.append(f"the screenshot is {image.size}, expected 1200 x 1900")
if colours < 50 or ink < 0.05:
    problems.append(f"the screenshot looks blank: {colours} colours, {ink:.1%} non-white")
# The green of the ok cells is on the page (a rendered, coloured triangle).
if not any(abs(r - 0xa6) < 8 and abs(g - 0xdb) < 8 and abs(b - 0xa0) < 8 for r, g, b in image.getdata()):
    problems.append("the screenshot shows no ok-green cell")
for problem in problems:
    print("FAIL:", problem)
print(f"report_browser: screenshot {image.size[0]}x{image.size[1]}, {colours} colours, {ink:.1%} non-white; "
      f"plot with {len(curves)} curves; triangle of {counter.triangle_cells} cells")
sys.exit(1 if problems else 0)
PY
if [ -n "$copy" ] && [ "$failures" -eq 0 ]; then cp "$work/report.png" "$copy"; fi
[ "$failures" -eq 0 ] && echo "report_browser: the report renders with its plot, grid and numbers"
exit $((failures > 0))
