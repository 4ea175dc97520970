#!/usr/bin/env bash
# rre as a person meets it, through a pseudo-terminal (script(1) from util-linux/bsdutils): one
# line per variable on a terminal, the table into a pipe; no silent wait on a terminal's standard
# input; --version in GNU's form; a suggestion for a mistyped option; the system's reason for a
# missing file. Usage: terminal.sh PATH/TO/rre [OTHER_PROGRAM...]   (the others: --version only;
# exit 77, skipped, without script(1))
set -u
rre=$1
shift
others=("$@")
command -v script >/dev/null || { echo "SKIP: no script(1)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# T = 1 + h^2/2 + h^4 on h = 1/4 .. 1/64, exact decimals (python3 fractions).
cat >"$dir/t.levels" <<'LEVELS'
# T = 1 + h^2/2 + h^4
Np h T
4 0.25 1.03515625
8 0.125 1.008056640625
16 0.0625 1.0019683837890625
32 0.03125 1.00048923492431640625
64 0.015625 1.000122129917144775390625
LEVELS

# on_terminal COMMAND: its output as a terminal shows it (CR LF turned into LF).
on_terminal() { timeout 20 script -qec "$1" /dev/null </dev/null | tr -d '\r'; }

for mode in best gci lsq; do
    out=$(on_terminal "'$rre' --$mode '$dir/t.levels' --var T")
    [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] || fail "--$mode on a terminal: not one line: $out"
    printf '%s\n' "$out" | grep -qE '^T = [0-9.]+ ± [0-9.e-]+ \(' || fail "--$mode on a terminal: not 'T = V ± U (...)': $out"
    piped=$(on_terminal "'$rre' --$mode '$dir/t.levels' --var T | cat")
    printf '%s\n' "$piped" | head -1 | grep -q "^# rre --$mode" || fail "--$mode into a pipe: no table: $piped"
    table=$(on_terminal "'$rre' --$mode '$dir/t.levels' --var T --table")
    printf '%s\n' "$table" | head -1 | grep -q "^# rre --$mode" || fail "--$mode --table on a terminal: no table"
done

# No argument, standard input a terminal: a hint and exit 2 at once, not a wait.
timeout 10 script -qec "'$rre'" /dev/null </dev/null >"$dir/noarg" 2>&1
status=$?
out=$(tr -d '\r' <"$dir/noarg")
[ "$status" -eq 2 ] || fail "no argument on a terminal: exit $status, expected 2 (124 is a hang): $out"
printf '%s\n' "$out" | grep -q "^rre: error: no input: name a levels file" || fail "no argument on a terminal: $out"
# From a pipe, standard input is read as before.
"$rre" --best --var T <"$dir/t.levels" | head -1 | grep -q "^# rre --best" || fail "rre --best < FILE"

# GNU's --version: "PROGRAM (PACKAGE) VERSION".
"$rre" --version | grep -qxE 'rre \(sph_rre\) [0-9]+\.[0-9]+\.[0-9]+' || fail "--version: $("$rre" --version)"
for program in "${others[@]}"; do
    name=$(basename "$program")
    "$program" --version | grep -qxE "$name \(sph_rre\) [0-9]+\.[0-9]+\.[0-9]+" ||
        fail "$name --version: $("$program" --version)"
done
# A near miss gets the option it resembles.
"$rre" "$dir/t.levels" --order known 2>&1 | grep -qF "did you mean --orders?" || fail "--order: no suggestion"
"$rre" "$dir/t.levels" --vra T 2>&1 | grep -qF "did you mean --var?" || fail "--vra: no suggestion"
# A missing file: the system's reason (strerror(ENOENT)).
"$rre" "$dir/nothing.levels" 2>&1 | grep -qF "nothing.levels: cannot open file: No such file or directory" ||
    fail "a missing file: $("$rre" "$dir/nothing.levels" 2>&1)"

[ "$failures" -eq 0 ] && echo "terminal.sh: all cases pass"
exit $((failures > 0))
