#!/usr/bin/env bash
# The error contract of build/rre end to end: for each hostile input, exactly one line
# on stderr of the form "rre: error: ...", exit 1 for bad data and 2 for a bad command line, and
# no output file (nor a temporary one) left behind. Also checks that good runs write -o files
# atomically and read standard input.
# Usage: cli_contract.sh PATH/TO/rre
set -u
rre=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE MESSAGE-FRAGMENT ARGS... : runs rre ARGS -o $dir/out
expect() {
    local code=$1 fragment=$2
    shift 2
    rm -f "$dir/out"
    "$rre" "$@" -o "$dir/out" >"$dir/stdout" 2>"$dir/stderr"
    local got=$?
    local lines
    lines=$(wc -l <"$dir/stderr")
    [ "$got" -eq "$code" ] || fail "$*: exit $got, expected $code ($(cat "$dir/stderr"))"
    [ "$lines" -eq 1 ] || fail "$*: $lines stderr lines, expected 1"
    grep -q '^rre: error: ' "$dir/stderr" || fail "$*: stderr does not start with 'rre: error: '"
    grep -qF -- "$fragment" "$dir/stderr" || fail "$*: stderr lacks '$fragment': $(cat "$dir/stderr")"
    [ ! -e "$dir/out" ] || fail "$*: an output file was written"
    local leftover
    for leftover in "$dir"/out.tmp.* "$dir"/.sphrre-*.tmp; do
        [ -e "$leftover" ] && fail "$*: a temporary file was left behind: $leftover"
    done
    [ ! -s "$dir/stdout" ] || fail "$*: wrote to stdout"
}

good="$dir/good.levels"
cat >"$good" <<'LEVELS'
# test data: v = 1 + h^2/2 - h^4/3; type float128; digits 36
# columns: Np h v exact
2 5.00000000000000000000000000000000000e-01 1.10416666666666666666666666666666667e+00 1
4 2.50000000000000000000000000000000000e-01 1.02994791666666666666666666666666667e+00 1
8 1.25000000000000000000000000000000000e-01 1.00773111979166666666666666666666667e+00 1
16 6.25000000000000000000000000000000000e-02 1.00194803873697916666666666666666667e+00 1
LEVELS
variant() {  # variant NAME SED-EXPRESSION: a copy of the good file, edited
    sed -e "$2" "$good" >"$dir/$1.levels"
    echo "$dir/$1.levels"
}

: >"$dir/empty.levels"
expect 1 "empty.levels: empty input" "$dir/empty.levels"
printf '# gen\n# columns: Np h v\n' >"$dir/header.levels"
expect 1 "header.levels: header but no data rows" "$dir/header.levels"
printf '# gen\n2 0.5 1\n' >"$dir/nocolumns.levels"
expect 1 "nocolumns.levels:2: a row of numbers where the header should be" "$dir/nocolumns.levels"
printf '# gen\n' >"$dir/commentonly.levels"
expect 1 "commentonly.levels: no header line naming the columns" "$dir/commentonly.levels"
expect 1 "good.levels: no column 'psi_mid', the default variable: name the column to extrapolate with --var (columns are: Np h v exact)" "$good"
expect 1 "good.levels: no column 'w'" "$good" --var w
expect 1 "abc.levels:4: column 'v': 'abc': not a number" "$(variant abc '4s/ 1.0299[0-9e+.-]* / abc /')" --var v
expect 1 "nan.levels:5: column 'v': 'nan': nan or inf is not allowed" "$(variant nan '5s/ 1.0077[0-9e+.-]* / nan /')" --var v
expect 1 "inf.levels:5: column 'v': 'inf': nan or inf is not allowed" "$(variant inf '5s/ 1.0077[0-9e+.-]* / inf /')" --var v
# (1e5000 fits the 50-digit type that these 36-digit decimals, not binary128 values, call for.)
expect 1 "big.levels:5: column 'v': '1e9999999999999999999': number overflows" "$(variant big '5s/ 1.0077[0-9e+.-]* / 1e9999999999999999999 /')" --var v
expect 1 "short.levels:4: expected 4 columns, got 3" "$(variant short '4s/ 1$//')" --var v
# A level out of order is sorted in (rre/tests/test_input_forms.cpp); a negative h is refused.
expect 1 "neg.levels:5: h = -1.0e-01 is not positive" "$(variant neg '5s/1.25000000000000000000000000000000000e-01/-1.0e-01/')" --var v
expect 1 "dup.levels:5: duplicate level" "$(variant dup '5s/1.25000000000000000000000000000000000e-01/2.5e-01/')" --var v
expect 1 "needs 5 levels, the file has 4" "$good" --var v --max-m 4
expect 1 "needs 5 levels, the file has 4" "$good" --var v --orders apparent --max-m 2
expect 1 "$dir/missing.levels: cannot open file" "$dir/missing.levels" --var v
expect 2 "unrecognised option '--bogus'" "$good" --bogus
expect 2 "--orders guess: expected known or apparent" "$good" --orders guess
expect 2 "--precision float128 does not hold column 'v', line 3: '1.10416666666666666666666666666666667e+00' (36 significant digits) exactly" "$good" --var v --precision float128
expect 2 "--precision double: expected float128, 50 or 100" "$good" --var v --precision double
expect 2 "--precision quad: expected float128, 50 or 100" "$good" --precision quad

printf '# g\n# columns: h v\n2.0e-01 1.1\n1.0e-01 1.05\n' >"$dir/two.levels"
expect 1 "two.levels: --gci needs 3 levels, the file has 2" "$dir/two.levels" --gci --var v
expect 1 "two.levels: --lsq needs 4 levels, the file has 2" "$dir/two.levels" --lsq --var v
expect 2 "--gci does not use --orders" "$good" --gci --var v --orders known
expect 2 "--best, --gci and --lsq exclude each other" "$good" --best --gci
expect 2 "--format html: expected text, csv or json, markdown or latex" "$good" --gci --var v --format html
expect 2 "--format latex applies to --gci reports only" "$good" --best --var v --format latex
expect 2 "with 2 --var, give as many exact solutions" "$good" --best --var v --var exact --exact-column exact
expect 2 "--lsq does not use --orders" "$good" --lsq --var v --orders known

# A failed run leaves an existing output file as it was.
echo "previous" >"$dir/keep"
"$rre" "$dir/empty.levels" -o "$dir/keep" 2>/dev/null
[ "$(cat "$dir/keep")" = "previous" ] || fail "a failed run changed an existing output file"

# Good runs: -o FILE, standard input, '-', identical output each time, no nan/inf anywhere.
"$rre" "$good" --var v --exact-column exact -o "$dir/a" || fail "good run failed"
"$rre" --var v --exact-column exact <"$good" >"$dir/b" || fail "stdin run failed"
"$rre" - --var v --exact-column exact <"$good" >"$dir/c" || fail "'-' run failed"
sed 1d "$dir/a" >"$dir/a1"; sed 1d "$dir/b" >"$dir/b1"; sed 1d "$dir/c" >"$dir/c1"
cmp -s "$dir/a1" "$dir/b1" || fail "stdin output differs from file output"
cmp -s "$dir/b" "$dir/c" || fail "'-' output differs from stdin output"
"$rre" "$good" --var v --exact-column exact -o "$dir/a2" && cmp -s "$dir/a" "$dir/a2" || fail "output not deterministic"
# rows: what follows the comment lines and the header line
rows() { grep -v '^#' "$1" | tail -n +2; }
grep -qiwE 'nan|inf' <(rows "$dir/a") && fail "nan or inf in the output"
[ "$(rows "$dir/a" | wc -l)" -eq 10 ] || fail "expected 10 rows"
"$rre" --help >/dev/null || fail "--help failed"
"$rre" --version | grep -q '^rre (sph_rre) ' || fail "--version does not name the project"
head -1 "$dir/a" | grep -q '; sph_rre [0-9.]*$' || fail "the provenance line does not end with the version"
# A varying refinement ratio is data, not an error.
"$rre" "$(variant ratio '6s/6.25000000000000000000000000000000000e-02/5.0e-02/')" --var v -o "$dir/ratio.out" ||
    fail "a varying ratio was refused"

# --best: one row per variable; --lsq too; --gci: one row per triplet, the three formats.
"$rre" "$good" --best --var v -o "$dir/best" || fail "--best failed"
[ "$(rows "$dir/best" | wc -l)" -eq 1 ] || fail "--best: expected one row"
grep -q '^var Np h m value uncertainty F_s p_m p_U error_estimate noise diagnosis$' "$dir/best" || fail "--best: header line"
"$rre" "$good" --lsq --var v -o "$dir/lsq" || fail "--lsq failed"
[ "$(rows "$dir/lsq" | wc -l)" -eq 1 ] || fail "--lsq: expected one row"
"$rre" "$good" --best --var v --format json -o "$dir/best.json" || fail "--best --format json failed"
/usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$dir/best.json" 2>/dev/null ||
    [ ! -x /usr/bin/python3 ] || fail "--best --format json is not JSON"
"$rre" "$good" --gci --var v -o "$dir/gci.txt" || fail "--gci failed"
[ "$(rows "$dir/gci.txt" | wc -l)" -eq 2 ] || fail "--gci: expected two triplets for four levels"
grep -q ' monotone ' "$dir/gci.txt" || fail "--gci: expected monotone convergence"
"$rre" "$good" --gci --var v --format markdown -o "$dir/gci.md" || fail "--gci markdown failed"
grep -q '^| quantity | value | meaning |$' "$dir/gci.md" || fail "--gci markdown table header"
"$rre" "$good" --gci --var v --format latex -o "$dir/gci.tex" || fail "--gci latex failed"
grep -q '^\\begin{tabular}{lll}$' "$dir/gci.tex" || fail "--gci latex tabular"
grep -qiwE 'nan|inf' "$dir/best" "$dir/lsq" "$dir/gci.txt" "$dir/gci.md" "$dir/gci.tex" &&
    fail "nan or inf in --best/--lsq/--gci output"

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "cli contract: all checks passed"
