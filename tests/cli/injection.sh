#!/usr/bin/env bash
# Output formats that cannot be broken or injected, one case per call (CTest label hostile):
#   injection.sh RRE CASE      run one case against build/bin/rre
#   injection.sh --list        the case names
# Each case feeds rre a name, comment or file name made to break one output format, and checks
# the output with that format's own reader where there is one (python3's json, a count of the
# Markdown table's cells, a scan of the LaTeX for live lines), not with rre's writer.
set -u
cases="json_latin1_comment json_latin1_column json_column_named_na csv_comma_in_name markdown_pipe_in_name
markdown_comment_closer markdown_newline_in_file_name latex_newline_input_in_file_name"
if [ "${1:-}" = "--list" ]; then echo $cases; exit 0; fi
[ $# -eq 2 ] || { echo "usage: $0 RRE CASE | --list" >&2; exit 2; }
rre=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
name=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/injection.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
fail() { echo "FAIL [$name]: $*"; failures=$((failures + 1)); }
python=/usr/bin/python3
[ -x "$python" ] || { echo "SKIP [$name]: no python3"; exit 77; }

# levels FILE HEADER [COMMENT]: four levels of v = 1 + h^2 (exact decimals) under HEADER's names,
# each column holding the same values.
levels() {
    local file=$1 header=$2 comment=${3:-"# injection test"} width
    width=$(printf '%s\n' "$header" | "$python" -c 'import shlex,sys; print(len(shlex.split(sys.stdin.read())) - 1)')
    {
        printf '%s\n%s\n' "$comment" "$header"
        for row in "0.5 1.25" "0.25 1.0625" "0.125 1.015625" "0.0625 1.00390625"; do
            set -- $row
            printf '%s' "$1"
            for ((k = 0; k < width; ++k)); do printf ' %s' "$2"; done
            printf '\n'
        done
    } >"$file"
}

# json_valid FILE: python3's json module reads it as UTF-8 (what json.load(open(FILE)) does).
json_valid() {
    "$python" -c 'import json,sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$1" 2>"$work/json.err" ||
        fail "$1 is not valid UTF-8 JSON: $(tail -1 "$work/json.err")"
}

# markdown_widths FILE: every table row of the Markdown has 3 cells (4 unescaped '|').
markdown_widths() {
    "$python" - "$1" <<'PY' || fail "a Markdown table row has other than 3 cells"
import re, sys
bad = [line for line in open(sys.argv[1], encoding="utf-8") if line.startswith("|")
       and len(re.findall(r"(?<!\\)\|", line)) != 4]
sys.exit(1 if bad else 0)
PY
}

case $name in
    json_latin1_comment)
        levels t.levels "h v" $'# gen\xe9r\xe9 par un solveur \xb5'
        "$rre" --best --var v --format json t.levels -o out.json || fail "rre failed"
        json_valid out.json
        "$python" -c 'import json,sys; c=json.load(open(sys.argv[1]))[0]["#comments"]; sys.exit(0 if any("\u00e9" in x for x in c) else 1)' out.json ||
            fail "the Latin-1 byte 0xe9 is not kept as U+00E9" ;;
    json_latin1_column)
        levels t.levels $'h v\xe9'
        "$rre" --var $'v\xe9' --max-m 1 --format json t.levels -o out.json || fail "rre failed"
        json_valid out.json ;;
    json_column_named_na)
        levels t.levels "h NA b"
        "$rre" --best --var NA,b --format json t.levels -o out.json || fail "rre failed"
        json_valid out.json
        "$python" -c 'import json,sys; r=json.load(open(sys.argv[1])); sys.exit(0 if [x["var"] for x in r]==["NA","b"] else 1)' out.json ||
            fail "the variable named NA is not written as its name: $(cat out.json)" ;;
    csv_comma_in_name)
        levels t.levels 'h "a,b" c'
        "$rre" --best --var 'a\,b,c' --format csv t.levels -o out.csv || fail "--var 'a\\,b,c' failed"
        "$python" -c 'import csv,sys; rows=[r for r in csv.reader(open(sys.argv[1])) if r and not r[0].startswith("#")]; sys.exit(0 if [r[0] for r in rows[1:]]==["a,b","c"] else 1)' out.csv ||
            fail "the column a,b is not selected as one name: $(cat out.csv)"
        # The provenance re-runs as written.
        cmd=$(head -1 out.csv | sed -e 's/^# //' -e 's/; type .*//')
        eval "\"$rre\" ${cmd#rre } -o again.csv" || fail "the provenance does not re-run: $cmd"
        cmp -s out.csv again.csv || fail "the provenance re-run gives another output" ;;
    markdown_pipe_in_name)
        levels t.levels 'h v|x'
        "$rre" --gci --var 'v|x' --format markdown t.levels -o out.md || fail "rre failed"
        markdown_widths out.md ;;
    markdown_comment_closer)
        levels t.levels 'h v' '# gen --> <b>injected</b>'
        "$rre" --gci --var v --format markdown t.levels -o out.md || fail "rre failed"
        # Every "-->" ends a line that began the comment: nothing after it on that line.
        grep -n -- '-->' out.md | grep -v -- '-->$' && fail "a comment is closed early"
        [ "$(grep -c -- '-->' out.md)" -eq "$(grep -c -- '<!--' out.md)" ] || fail "a comment closer too many"
        # The tag is inside the comment, which stays one line.
        grep -F '<b>' out.md | grep -qv '^<!-- .* -->$' && fail "a live <b> tag: $(grep -F '<b>' out.md)" ;;
    markdown_newline_in_file_name)
        file=$'x\ny.txt'
        levels "$file" 'h v'
        "$rre" --gci --var v --format markdown "$file" -o out.md || fail "rre failed"
        head -1 out.md | grep -q '^<!-- rre --gci .*x\\ny.txt.* -->$' || fail "the provenance is not one line: $(head -2 out.md)"
        sed -n 2p out.md | grep -q '^<!-- input: ' || fail "line 2 is not the input line: $(sed -n 2p out.md)" ;;
    latex_newline_input_in_file_name)
        file=$'x\n\\input{evil}.txt'
        levels "$file" 'h v'
        "$rre" --gci --var v --format latex "$file" -o out.tex || fail "rre failed"
        # No line outside a comment may hold \input; every comment line starts with %.
        grep -v '^%' out.tex | grep -qF '\input' && fail "live \\input: $(grep -n -F '\input' out.tex)"
        head -1 out.tex | grep -q '^% rre --gci' || fail "the provenance is not a comment line" ;;
    *) echo "unknown case $name" >&2; exit 2 ;;
esac
[ "$failures" -eq 0 ] && echo "PASS [$name]"
exit $((failures > 0))
