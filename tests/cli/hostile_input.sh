#!/usr/bin/env bash
# Hostile-input contract, one case per call:
#   hostile_input.sh rre|solver PROGRAM CASE    run one case against PROGRAM
#   hostile_input.sh table|work_precision PROGRAM CASE
#                                               a multi-output case against table1 or work_precision
#   hostile_input.sh atomic PROBE CASE          a signal case against format's atomic_write_probe
#   hostile_input.sh memory PROBE CASE          an out-of-memory case against memory_exhaustion_probe
#   hostile_input.sh --list rre|solver|table|work_precision|atomic|memory
#                                               print the case names (CMake registers one test each)
#                                               and levels::narrowest_exact_precision (not registered)
# Every failing case checks, for a bad command line, bad data or a bad output target:
#   - the exit code: 2 for a usage error, 1 for bad data;
#   - exactly one line on stderr, "PROG: error: ...", naming the file (and the line) where there is one;
#   - nothing on stdout, and no -o FILE (nor a leftover temporary file) after the failed run;
#   - an output target that is a link, a FIFO, a device or a read-only file is still what it was.
# The good-output cases check what the target became (docs/levels-format.md, "Output files").
# A case that needs root (mknod) or another user (setpriv) and cannot have it exits 77 (skipped).
# The expectations are written from docs/levels-format.md, not from the programs' output.
set -u

# --- the cases -------------------------------------------------------------------------------
rre_cases="empty_file header_only no_columns_line columns_line_after_rows unknown_var unknown_exact_column
non_numeric_token hex_float trailing_junk nan_value inf_value negative_inf overflow_binary128 overflow_every_type
underflow_binary128 missing_columns extra_columns h_not_decreasing h_increasing
duplicate_level too_few_levels_single too_few_levels_apparent too_few_levels_max_m missing_file
directory_as_file empty_stdin unknown_option unknown_precision unknown_orders p0_not_a_number exact_nan
missing_option_value unwritable_output
out_symlink out_dangling_symlink out_symlink_kept_on_failure out_fifo out_fifo_kept_on_failure
out_chardev out_chardev_full out_chardev_kept_on_failure out_hardlink out_readonly out_directory
out_long_name out_umask out_mode_kept out_dev_stdout
nul_in_token newline_in_file_name long_bad_token line_too_long utf8_bom unreadable_file
directory_on_stdin zero_input too_many_columns column_named_twice
endless_rows_duplicate_level digits_36_not_binary128 digits_beyond_100_noted
help_to_full_device version_to_full_device version_to_closed_stdout
levels_300_under_memory_cap mpfr_levels_under_memory_cap too_many_levels_for_memory"
atomic_cases="sigint_removes_temporary sigterm_removes_temporary sighup_removes_temporary
sighup_ignored_keeps_writing sigquit_removes_temporary sigusr1_removes_temporary sigusr2_removes_temporary
sigalrm_removes_temporary sigxfsz_removes_temporary sigpipe_removes_temporary sigrtmin_removes_temporary"
memory_cases="gmp_failure_one_line bad_alloc_one_line"
solver_cases="unknown_option missing_case levels_reversed levels_out_of_range_low levels_out_of_range_high
levels_not_a_number levels_no_colon levels_empty field_with_range unknown_case unknown_kernel
unknown_precision unwritable_output out_symlink out_readonly out_chardev_full
help_to_full_device version_to_full_device memory_estimate_refused field_file_size_limit
timing_unwritable_writes_nothing timing_same_file_as_output timing_same_file_other_spelling
timing_same_file_through_link"
# Programs with more than one output (levels::open_outputs): every path checked before the work,
# all committed together or none, the same file twice refused.
table_cases="tex_unwritable_writes_no_txt txt_unwritable_writes_no_tex tex_same_file_as_txt both_written"
work_precision_cases="tex_unwritable_writes_nothing points_same_file_as_txt"

if [ "${1:-}" = "--list" ]; then
    case "${2:-}" in
        rre) echo $rre_cases ;;
        solver) echo $solver_cases ;;
        table) echo $table_cases ;;
        work_precision) echo $work_precision_cases ;;
        atomic) echo $atomic_cases ;;
        memory) echo $memory_cases ;;
        *) echo "usage: $0 --list rre|solver|table|work_precision|atomic|memory" >&2; exit 2 ;;
    esac
    exit 0
fi
if [ $# -ne 3 ]; then
    echo "usage: $0 rre|solver|table|work_precision|atomic|memory PROGRAM CASE  (or --list ...)" >&2
    exit 2
fi
prog=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
bin=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
name=$3
[ -x "$bin" ] || { echo "FAIL: $bin is not an executable (build it first)"; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/hostile.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir data

# --- helpers -----------------------------------------------------------------------------------
provenance='# solver --case I --kernel cubic --levels 3:6 --precision float128; type float128; digits 36'
columns='# columns: Np h psi_mid psi_mean exact_mid exact_mean'
ex='1.64872127070012814684865078831465e+00 1.71828182845904523536028747135266e+00'
# Four good rows (lines 3-6 of a file that starts with $provenance and $columns). The values are
# made up; only their form matters.
row8="8 1.25e-01 1.6491 1.7197 $ex"
row16="16 6.25e-02 1.6488 1.7186 $ex"
row32="32 3.125e-02 1.64873 1.71837 $ex"
row64="64 1.5625e-02 1.648724 1.718306 $ex"

# levels FILE LINE...   writes the lines, one per argument
levels() { local f=$1; shift; printf '%s\n' "$@" > "$f"; }

failures=0
runner=()  # a command prefix for expect (setpriv, to run as another user)
fail() { echo "FAIL [$prog $name]: $*"; failures=$((failures + 1)); }

# expect CODE WHERE -- ARGS...
#   CODE   expected exit status (1 bad data, 2 usage)
#   WHERE  extended regular expression the stderr line must contain after "PROG: error: "
#          (e.g. 'data/x\.levels:5: '), or '-' when no file is involved
# Runs PROGRAM ARGS... -o out.txt, unless ARGS already contain -o.
expect() {
    local code=$1 where=$2; shift 3
    local args=("$@") has_o=0 a
    for a in "${args[@]}"; do [ "$a" = "-o" ] && has_o=1; done
    [ $has_o = 1 ] || [ "${no_o:-0}" = 1 ] || args+=(-o out.txt)
    local status=0
    ${runner[@]+"${runner[@]}"} "$bin" "${args[@]}" > stdout.txt 2> stderr.txt < "${stdin_file:-/dev/null}" || status=$?
    echo "command: $prog ${args[*]}"
    echo "exit:    $status"
    echo "stderr:  $(head -c 2000 stderr.txt)"
    [ "$status" = "$code" ] || fail "exit status $status, expected $code"
    local lines
    lines=$(wc -l < stderr.txt)
    if [ ! -s stderr.txt ]; then
        fail "nothing on stderr, expected one line"
    elif [ "$lines" != 1 ] || [ "$(tail -c 1 stderr.txt | od -An -c | tr -d ' ')" != '\n' ]; then
        fail "stderr has $lines newline(s), expected exactly one line"
    fi
    grep -q "^$prog: error: " stderr.txt || fail "stderr does not start with '$prog: error: '"
    if [ "$where" != - ]; then
        grep -Eq "^$prog: error: .*$where" stderr.txt || fail "stderr does not name '$where'"
    fi
    [ -s stdout.txt ] && fail "stdout is not empty: $(head -c 200 stdout.txt)"
    [ -e out.txt ] && fail "-o out.txt was created"
    no_temporaries
    return 0
}

# Temporary output files are ".sphrre-XXXXXX.tmp" (atomic_file.hpp); the older names too.
no_temporaries() {
    local leftovers
    leftovers=$(find . -name '.sphrre-*.tmp' -o -name 'out.txt.tmp*' -o -name '*.tmp.*' | head -3)
    [ -n "$leftovers" ] && fail "temporary files left behind: $leftovers"
    return 0
}

# succeed ARGS...: PROGRAM ARGS exits 0 with nothing on stderr.
succeed() {
    local status=0
    "$bin" "$@" > stdout.txt 2> stderr.txt < "${stdin_file:-/dev/null}" || status=$?
    echo "command: $prog $*"
    echo "exit:    $status"
    [ "$status" = 0 ] || fail "exit status $status, expected 0 ($(head -c 300 stderr.txt))"
    [ -s stderr.txt ] && fail "stderr is not empty: $(head -c 300 stderr.txt)"
    no_temporaries
    return 0
}

# succeed_capped ARGS...: succeed, under the runner set by capped.
succeed_capped() {
    local status=0
    "${runner[@]}" "$bin" "$@" > stdout.txt 2> stderr.txt < /dev/null || status=$?
    echo "command: ${runner[*]} $prog $*"
    echo "exit:    $status"
    [ "$status" = 0 ] || fail "exit status $status, expected 0 ($(head -c 300 stderr.txt))"
    [ -s stderr.txt ] && fail "stderr is not empty: $(head -c 300 stderr.txt)"
    runner=()
    no_temporaries
    return 0
}

# is_output FILE: FILE holds a levels file written by PROGRAM (provenance, then the header line).
is_output() {
    head -1 "$1" | grep -q "^# $prog " || fail "$1 does not start with the provenance '# $prog ...'"
}

need_root() {
    if [ "$(id -u)" != 0 ]; then echo "SKIP [$prog $name]: needs root (mknod)"; exit 77; fi
}

# kind PATH: what lstat says (stat -c %F, plus the device numbers of a device).
kind() { stat -c '%F %t,%T' "$1"; }

good() { levels "$1" "$provenance" "$columns" "$row8" "$row16" "$row32" "$row64"; }

# to_full_device ARGS...: PROGRAM ARGS with standard output on a full device (made here, never
# the system's): the text cannot be written, so the run must fail with one line (coreutils'
# rule), whatever it printed.
to_full_device() {
    need_root; mknod full c 1 7  # Linux's full device: every write fails with ENOSPC
    local status=0
    "$bin" "$@" > full 2> stderr.txt || status=$?
    echo "command: $prog $* > full"
    echo "exit:    $status"
    echo "stderr:  $(head -c 2000 stderr.txt)"
    [ "$status" = 1 ] || fail "exit status $status, expected 1"
    [ "$(wc -l < stderr.txt)" = 1 ] || fail "stderr has $(wc -l < stderr.txt) lines, expected one"
    grep -q "^$prog: error: standard output: write error: No space left on device" stderr.txt \
        || fail "stderr does not say that standard output could not be written"
    [ "$(kind full)" = "character special file 1,7" ] || fail "full is now: $(kind full)"
}

# capped KB: run the next expect or succeed under `ulimit -v KB` (a subshell, so the limit ends
# with the run).
# AddressSanitizer reserves terabytes of address space at start, which no such limit allows: a
# sanitizer build skips these cases.
capped() {
    if ldd "$bin" 2> /dev/null | grep -q 'libasan'; then
        echo "SKIP [$prog $name]: an AddressSanitizer build cannot run under ulimit -v"
        exit 77
    fi
    runner=(bash -c "ulimit -v $1 && exec \"\$0\" \"\$@\"")
}

# level_rows N DIGITS: a levels file body of N levels, h = 2^-g, v = 1 + h^2 + h^4/3 with DIGITS
# significant digits (python's decimal module, 100-digit context).
level_rows() {
    python3 -c 'import sys
from decimal import Decimal, getcontext
getcontext().prec = 100
n, d = int(sys.argv[1]), int(sys.argv[2])
h = Decimal(1)
print("# columns: h v")
for g in range(n):
    print(f"{h:.{d-1}e} {1 + h*h + h**4/3:.{d-1}e}")
    h = h / 2' "$1" "$2"
}

# --- rre ---------------------------------------------------------------------------------------
run_rre() {
    local f=data/x.levels
    case $name in
        empty_file) : > $f; expect 1 'data/x\.levels' -- $f ;;
        header_only) levels $f "$provenance" "$columns"; expect 1 'data/x\.levels' -- $f ;;
        no_columns_line) levels $f "$provenance" "$row8" "$row16" "$row32"
                         expect 1 'data/x\.levels:2: ' -- $f ;;
        columns_line_after_rows) levels $f "$provenance" "$row8" "$columns" "$row16"
                         expect 1 'data/x\.levels:2: ' -- $f ;;
        unknown_var) good $f; expect 1 'data/x\.levels' -- $f --var psi_max ;;
        unknown_exact_column) good $f; expect 1 'data/x\.levels' -- $f --exact-column exact_max ;;
        non_numeric_token) levels $f "$provenance" "$columns" "$row8" "16 6.25e-02 1.6488x 1.7186 $ex" "$row32"
                         expect 1 'data/x\.levels:4: ' -- $f ;;
        hex_float) levels $f "$provenance" "$columns" "$row8" "$row16" "32 3.125e-02 0x1.a6p+0 1.71837 $ex"
                         expect 1 'data/x\.levels:5: ' -- $f ;;
        trailing_junk) levels $f "$provenance" "$columns" "$row8" "16 6.25e-02, 1.6488 1.7186 $ex" "$row32"
                         expect 1 'data/x\.levels:4: ' -- $f ;;
        nan_value) levels $f "$provenance" "$columns" "$row8" "$row16" "32 3.125e-02 nan 1.71837 $ex" "$row64"
                         expect 1 'data/x\.levels:5: ' -- $f ;;
        inf_value) levels $f "$provenance" "$columns" "$row8" "16 inf 1.6488 1.7186 $ex" "$row32"
                         expect 1 'data/x\.levels:4: ' -- $f ;;
        negative_inf) levels $f "$provenance" "$columns" "$row8" "$row16" "$row32" "64 1.5625e-02 -Infinity 1.718306 $ex"
                         expect 1 'data/x\.levels:6: ' -- $f ;;
        overflow_binary128) levels $f "$provenance" "$columns" "8 1.25e-01 1e5000 1.7197 $ex" "$row16" "$row32"
                         expect 1 'data/x\.levels:3: ' -- $f ;;
        overflow_every_type) levels $f "$provenance" "$columns" "$row8" "16 6.25e-02 1e999999999999999999999 1.7186 $ex" "$row32"
                         expect 1 'data/x\.levels:4: ' -- $f ;;
        underflow_binary128) levels $f "$provenance" "$columns" "$row8" "16 6.25e-02 1e-5000 1.7186 $ex" "$row32"
                         expect 1 'data/x\.levels:4: ' -- $f ;;
        missing_columns) levels $f "$provenance" "$columns" "$row8" "$row16" "32 3.125e-02 1.64873 1.71837 1.6487" "$row64"
                         expect 1 'data/x\.levels:5: ' -- $f ;;
        extra_columns) levels $f "$provenance" "$columns" "$row8" "$row16" "$row32" "$row64 7"
                         expect 1 'data/x\.levels:6: ' -- $f ;;
        h_not_decreasing) levels $f "$provenance" "$columns" "$row8" "$row16" "32 6.25e-02 1.64873 1.71837 $ex" "$row64"
                         expect 1 'data/x\.levels:5: ' -- $f ;;
        # Rows in any order are sorted from coarse to fine, and the input line says so.
        h_increasing) levels $f "$provenance" "$columns" "$row8" "$row16" "$row32" "4 2.5e-01 1.648724 1.718306 $ex"
                         succeed --var psi_mid $f; grep -q '^# input: .*; rows sorted from coarse to fine by h' stdout.txt ||
                             fail "no note of the sorting" ;;
        duplicate_level) levels $f "$provenance" "$columns" "$row8" "$row16" "$row16" "$row32"
                         expect 1 'data/x\.levels:5: ' -- $f ;;
        too_few_levels_single) # one level: nothing can be extrapolated
                         levels $f "$provenance" "$columns" "$row8"; expect 1 'data/x\.levels' -- $f ;;
        too_few_levels_apparent) # apparent orders need three levels for the first p_U (Eq. 35)
                         levels $f "$provenance" "$columns" "$row8" "$row16"
                         expect 1 'data/x\.levels' -- $f --orders apparent ;;
        too_few_levels_max_m) # four levels allow m = 0 .. 3 with known orders
                         good $f; expect 1 'data/x\.levels' -- $f --max-m 4 ;;
        missing_file) expect 1 'data/nope\.levels' -- data/nope.levels ;;
        directory_as_file) expect 1 'data' -- data ;;
        empty_stdin) : > empty; stdin_file=empty expect 1 '<stdin>' -- - ;;
        unknown_option) good $f; expect 2 - -- $f --frobnicate ;;
        unknown_precision) good $f; expect 2 - -- $f --precision float80 ;;
        unknown_orders) good $f; expect 2 - -- $f --orders guessed ;;
        p0_not_a_number) good $f; expect 2 - -- $f --p0 two ;;
        exact_nan) good $f; expect 2 - -- $f --exact nan ;;
        missing_option_value) good $f; expect 2 - -- $f --var ;;
        unwritable_output) good $f; expect 1 'no/such/dir/out\.txt' -- $f -o no/such/dir/out.txt ;;
        # --- output targets (atomic_file.hpp) ---
        out_symlink) good $f; echo old > real.txt; ln -s real.txt link.txt
                     succeed $f -o link.txt
                     [ -L link.txt ] && [ "$(readlink link.txt)" = real.txt ] || fail "link.txt is no longer the link to real.txt"
                     is_output real.txt ;;
        out_dangling_symlink) good $f; ln -s made.txt link.txt
                     succeed $f -o link.txt
                     [ -L link.txt ] || fail "link.txt is no longer a link"
                     is_output made.txt ;;
        out_symlink_kept_on_failure) : > $f; echo old > real.txt; ln -s real.txt link.txt
                     expect 1 'data/x\.levels' -- $f -o link.txt
                     [ -L link.txt ] || fail "link.txt is no longer a link"
                     [ "$(cat real.txt)" = old ] || fail "real.txt changed" ;;
        out_fifo) good $f; mkfifo pipe
                  cat pipe > got.txt &
                  local reader=$!
                  succeed $f -o pipe
                  if [ -p pipe ]; then wait $reader; else kill $reader; fail "pipe is no longer a FIFO: $(kind pipe)"; fi
                  is_output got.txt ;;
        out_fifo_kept_on_failure) # the run fails before it opens the output (else it would wait for a reader)
                  : > $f; mkfifo pipe
                  expect 1 'data/x\.levels' -- $f -o pipe
                  [ -p pipe ] || fail "pipe is no longer a FIFO: $(kind pipe)" ;;
        out_chardev) need_root; good $f; mknod null c 1 3  # Linux's null device, made here
                  succeed $f -o null
                  [ "$(kind null)" = "character special file 1,3" ] || fail "null is now: $(kind null)" ;;
        out_chardev_full) need_root; good $f; mknod full c 1 7  # Linux's full device: every write fails
                  expect 1 'full: write failed: No space left on device' -- $f -o full
                  [ "$(kind full)" = "character special file 1,7" ] || fail "full is now: $(kind full)" ;;
        out_chardev_kept_on_failure) need_root; : > $f; mknod null c 1 3
                  expect 1 'data/x\.levels' -- $f -o null
                  [ "$(kind null)" = "character special file 1,3" ] || fail "null is now: $(kind null)" ;;
        out_hardlink) # atomic output renames a new file over the path: the other name keeps the old content
                  good $f; echo old > a.txt; ln a.txt b.txt
                  succeed $f -o a.txt
                  is_output a.txt
                  [ "$(cat b.txt)" = old ] || fail "the other name of the hard link changed" ;;
        out_readonly) good $f; echo old > ro.txt; chmod 0444 ro.txt
                  expect 1 'ro\.txt: (the file is read-only \(mode 0444\)|cannot write: Permission denied)' -- $f -o ro.txt
                  [ "$(cat ro.txt)" = old ] || fail "ro.txt was overwritten"
                  [ "$(stat -c %a ro.txt)" = 444 ] || fail "the mode of ro.txt changed to $(stat -c %a ro.txt)" ;;
        out_directory) good $f; mkdir outdir
                  expect 1 'outdir: is a directory' -- $f -o outdir
                  [ -d outdir ] || fail "outdir is no longer a directory" ;;
        out_long_name) # NAME_MAX is 255: a 250-character name leaves no room for a suffix
                  good $f; local long
                  long=$(printf 'n%.0s' $(seq 250))
                  succeed $f -o "$long"
                  is_output "$long" ;;
        out_umask) good $f
                  (umask 027 && "$bin" $f -o u027.txt) || fail "the run with umask 027 failed"
                  (umask 002 && "$bin" $f -o u002.txt) || fail "the run with umask 002 failed"
                  [ "$(stat -c %a u027.txt)" = 640 ] || fail "umask 027 gave mode $(stat -c %a u027.txt), expected 640"
                  [ "$(stat -c %a u002.txt)" = 664 ] || fail "umask 002 gave mode $(stat -c %a u002.txt), expected 664"
                  no_temporaries ;;
        out_mode_kept) good $f; echo old > kept.txt; chmod 0600 kept.txt
                  succeed $f -o kept.txt
                  is_output kept.txt
                  [ "$(stat -c %a kept.txt)" = 600 ] || fail "the mode of kept.txt changed to $(stat -c %a kept.txt)" ;;
        out_dev_stdout) # the descriptor itself: what the shell wrote before stays, a pipe works
                  good $f
                  { echo before; "$bin" $f -o /dev/stdout; } > log.txt 2> stderr.txt || fail "the run failed: $(cat stderr.txt)"
                  [ "$(head -1 log.txt)" = before ] || fail "what came before on standard output was overwritten"
                  sed -n 2p log.txt | grep -q "^# rre " || fail "the output does not follow it: $(sed -n 2p log.txt)"
                  "$bin" $f -o /dev/stdout | cat > piped.txt || fail "the run into a pipe failed"
                  is_output piped.txt
                  no_temporaries ;;
        # --- messages ---
        nul_in_token) printf '%s\n%s\n%s\n16 6.25e-02 1.648\0x 1.7186 %s\n%s\n' "$provenance" "$columns" "$row8" "$ex" "$row32" > $f
                  expect 1 'data/x\.levels:4: the line contains a NUL byte \(at byte 18\)' -- $f ;;
        newline_in_file_name) local nl=$'x\ny.levels'
                  good "data/$nl"
                  succeed "data/$nl" -o out_nl.txt
                  is_output out_nl.txt
                  # Comment lines, then the header: the newline in the name did not split a line.
                  grep -v '^#' out_nl.txt | head -1 | grep -q '^Np h m value' \
                    || fail "the first line after the comments is not the header: $(grep -v '^#' out_nl.txt | head -1)"
                  grep -qF 'data/x\ny.levels' out_nl.txt || fail "the provenance does not show the name escaped"
                  : > "data/$nl"
                  expect 1 'data/x\\ny\.levels: empty input' -- "data/$nl" ;;
        long_bad_token) local token
                  token="1.6$(printf '%*s' 499997 '' | tr ' ' x)"
                  levels $f "$provenance" "$columns" "$row8" "16 6.25e-02 $token 1.7186 $ex" "$row32"
                  expect 1 "data/x\.levels:4: column 'psi_mid': '1\.6x{37}'\.\.\. \(500000 bytes\): not a number" -- $f
                  [ "$(wc -c < stderr.txt)" -lt 300 ] || fail "the message is $(wc -c < stderr.txt) bytes long" ;;
        line_too_long) { printf '%s\n%s\n%s\n16 ' "$provenance" "$columns" "$row8"; yes 7 | head -c 20971520 | tr -d '\n'; echo; } > $f
                  expect 1 "data/x\.levels:4: the line is longer than the reader's limit of 1048576 bytes \(1 MiB\)" -- $f ;;
        utf8_bom) good $f; { printf '\357\273\277'; cat $f; } > data/bom.levels
                  succeed data/bom.levels -o out_bom.txt
                  succeed $f -o out_plain.txt
                  # The same output but for the file name in the provenance.
                  cmp -s <(sed 1d out_bom.txt) <(sed 1d out_plain.txt) || fail "the BOM changed the output" ;;
        unreadable_file) good $f
                  if [ "$(id -u)" = 0 ]; then
                      # Root reads any file: run as nobody, who may reach the file but not read it.
                      command -v setpriv > /dev/null || { echo "SKIP [$prog $name]: needs setpriv"; exit 77; }
                      chmod 0755 "$work" data; chmod 0600 $f
                      runner=(setpriv --reuid=65534 --regid=65534 --clear-groups)
                  else
                      chmod 0000 $f
                  fi
                  expect 1 'data/x\.levels: cannot open file: permission denied' -- $f ;;
        directory_on_stdin) stdin_file=data expect 1 '<stdin>: standard input is a directory' -- - ;;
        zero_input) # an endless input of NUL bytes (a zero device, or a pipe from tr); a reader
                  # that buffered it would grow without bound, hence the time limit
                  if [ "$(id -u)" = 0 ]; then mknod zero c 1 5
                  else mkfifo zero; (yes '' | tr '\n' '\0' > zero) 2> /dev/null & fi
                  runner=(timeout 10)
                  expect 1 'zero:1: the line contains a NUL byte \(at byte 1\)' -- zero ;;
        too_many_columns) { echo "$provenance"; seq -f 'c%g' 1 100000 | tr '\n' ' '; echo; seq 1 100000 | tr '\n' ' '; echo; } > $f
                  expect 1 "data/x\.levels:2: 100000 columns, more than the reader's limit of 10000" -- $f ;;
        column_named_twice) { echo "$provenance"; echo "Np h psi_mid $(seq -f 'c%g' 1 5000 | tr '\n' ' ') psi_mid"; } > $f
                  expect 1 "data/x\.levels:2: column 'psi_mid' named twice" -- $f ;;
        # --- rre reads with the row checks and chooses the narrowest exact type ---
        endless_rows_duplicate_level) # h = 5e-01 on lines 2 and 3 of an endless input: refused at line 3 at once
                  mkfifo endless
                  ({ echo "$columns"; yes "1 5e-01 1.5 1.5 1.5 1.5"; } > endless) 2> /dev/null &
                  runner=(timeout 10)
                  expect 1 'endless:3: duplicate level' -- endless ;;
        digits_36_not_binary128) # 1 + 1e-35 has 36 digits and is no binary128 value (its half ulp is 9.6e-35)
                  levels $f "$provenance" "# columns: h v" "5.0e-01 1.00000000000000000000000000000000001" "2.5e-01 1.5" "1.25e-01 1.25"
                  succeed $f --var v -o out36.txt
                  grep -q '; type 50; ' out36.txt || fail "the provenance does not name the 50-digit type: $(head -1 out36.txt)"
                  local value
                  value=$(grep -v '^#' out36.txt | sed -n 2p | awk '{print $4}')
                  # Printed with the type's 53 digits, rounded to the input's 36: the input's digits.
                  python3 -c 'import sys, decimal; c = decimal.Context(prec=36); sys.exit(c.plus(decimal.Decimal(sys.argv[1])) != decimal.Decimal(sys.argv[2]))' \
                      "$value" 1.00000000000000000000000000000000001 || fail "m = 0 prints $value, not the input's digits" ;;
        digits_beyond_100_noted) # 120 digits: the widest type rounds them, and the output says so
                  levels $f "$provenance" "# columns: h v" "5.0e-01 2.$(printf '3%.0s' $(seq 119))" "2.5e-01 1.5" "1.25e-01 1.25"
                  succeed $f --var v -o out120.txt
                  grep -q "^# .*the widest type (100 digits) rounds column 'v', line 3" out120.txt || fail "no comment says which value is rounded" ;;
        # --- standard output checked at the end (coreutils' close_stdout) ---
        help_to_full_device) to_full_device --help ;;
        version_to_full_device) to_full_device --version ;;
        version_to_closed_stdout) # nothing can be written to a closed descriptor: an error, not exit 0
                  local status=0
                  "$bin" --version >&- 2> stderr.txt || status=$?
                  [ "$status" = 1 ] || fail "exit status $status, expected 1"
                  grep -q '^rre: error: standard output: write error: Bad file descriptor' stderr.txt \
                      || fail "stderr: $(cat stderr.txt)" ;;
        # --- memory: O(levels^2) cells (the triangle), refused before allocating when it cannot fit ---
        levels_300_under_memory_cap) # the coefficients of every cell on every input (300^3 / 2
                  # binary128 numbers, 216 MB) did not fit under this cap; the cells themselves do
                  level_rows 300 25 > $f
                  capped 150000; succeed_capped $f --var v -o out300.txt
                  # Known orders: level g (0-based) has m = 0 .. g, so 300 * 301 / 2 rows.
                  [ "$(grep -vc '^#' out300.txt)" = $((1 + 300 * 301 / 2)) ] || fail "out300.txt has $(grep -vc '^#' out300.txt) lines, expected the header and 45150 rows" ;;
        mpfr_levels_under_memory_cap) # 45 digits: the 50-digit MPFR type, whose limbs are on the heap
                  level_rows 200 45 > $f
                  capped 300000; succeed_capped $f --var v -o out200.txt
                  grep -q '; type 50; ' out200.txt || fail "the provenance does not name the 50-digit type"
                  [ "$(grep -vc '^#' out200.txt)" = $((1 + 200 * 201 / 2)) ] || fail "out200.txt has $(grep -vc '^#' out200.txt) lines, expected the header and 20100 rows" ;;
        too_many_levels_for_memory) # 3000 levels: 4.5 million cells, several GB, under a 1 GB cap
                  level_rows 3000 20 > $f
                  capped 1000000; expect 1 'data/x\.levels: 3000 levels: the extrapolation needs about .* of memory, more than the address-space limit \(ulimit -v\) allows' -- $f --var v ;;
        *) echo "unknown rre case '$name'"; exit 2 ;;
    esac
}

# --- solver ------------------------------------------------------------------------------------
run_solver() {
    case $name in
        unknown_option) expect 2 - -- --case I --kernel cubic --levels 3:4 --frobnicate ;;
        missing_case) expect 2 - -- --kernel cubic --levels 3:4 ;;
        levels_reversed) expect 2 - -- --case I --kernel cubic --levels 6:3 ;;
        levels_out_of_range_low) # N_p = 2^0 = 1 has no particle at x = 1/2
                         expect 2 - -- --case I --kernel cubic --levels 0:3 ;;
        levels_out_of_range_high) expect 2 - -- --case I --kernel cubic --levels 3:99 ;;
        levels_not_a_number) expect 2 - -- --case I --kernel cubic --levels three:5 ;;
        levels_no_colon) expect 2 - -- --case I --kernel cubic --levels 5 ;;
        levels_empty) expect 2 - -- --case I --kernel cubic --levels : ;;
        field_with_range) expect 2 - -- --case I --kernel cubic --levels 3:5 --field ;;
        unknown_case) expect 2 - -- --case IV --kernel cubic --levels 3:4 ;;
        unknown_kernel) expect 2 - -- --case I --kernel cubik --levels 3:4 ;;  # a typo of "cubic"
        unknown_precision) expect 2 - -- --case I --kernel cubic --levels 3:4 --precision float80 ;;
        unwritable_output) expect 1 'no/such/dir/out\.txt' -- --case I --kernel cubic --levels 3:4 -o no/such/dir/out.txt ;;
        out_symlink) echo old > real.txt; ln -s real.txt link.txt
                  succeed --case I --kernel cubic --levels 3:4 -o link.txt
                  [ -L link.txt ] || fail "link.txt is no longer a link"
                  is_output real.txt ;;
        out_readonly) echo old > ro.txt; chmod 0444 ro.txt
                  expect 1 'ro\.txt: (the file is read-only \(mode 0444\)|cannot write: Permission denied)' -- --case I --kernel cubic --levels 3:4 -o ro.txt
                  [ "$(cat ro.txt)" = old ] || fail "ro.txt was overwritten" ;;
        out_chardev_full) need_root; mknod full c 1 7
                  expect 1 'full: write failed: No space left on device' -- --case I --kernel cubic --levels 3:4 -o full
                  [ "$(kind full)" = "character special file 1,7" ] || fail "full is now: $(kind full)" ;;
        help_to_full_device) to_full_device --help ;;
        version_to_full_device) to_full_device --version ;;
        memory_estimate_refused) # level 16 at K = 128 in 100 digits takes some 6 GB (1.6 GB at level 14,
                  # doubling per level): refused before any work, not an abort inside GMP
                  capped 2000000
                  expect 2 '--levels 16:16 .*needs about .* of memory, more than the address-space limit \(ulimit -v\) allows' -- \
                      --case I --kernel cubic --levels 16:16 --smoothing-ratio 128 --precision 100 ;;
        field_file_size_limit) # SIGXFSZ under ulimit -f 100 (100 kB) while the 500 kB field is written:
                  # the signal kills the run (its default action), the temporary file goes with it
                  local status=0
                  (ulimit -f 100 && exec "$bin" --case I --kernel cubic --levels 12:12 --field -o out.txt) 2> stderr.txt || status=$?
                  echo "exit:    $status"
                  [ "$status" = $((128 + $(kill -l XFSZ))) ] || fail "exit $status, expected death by SIGXFSZ"
                  [ -e out.txt ] && fail "out.txt was written"
                  no_temporaries ;;
        timing_unwritable_writes_nothing) # the bad --timing path is found before the solve, and -o stays unwritten
                  expect 1 'nodir/t\.txt' -- --case I --kernel cubic --levels 3:5 -o out.txt --timing nodir/t.txt ;;
        timing_same_file_as_output)
                  expect 2 '--timing out\.txt: the same file as -o out\.txt' -- --case I --kernel cubic --levels 3:5 -o out.txt --timing out.txt ;;
        timing_same_file_other_spelling) mkdir sub
                  expect 2 '--timing sub/\.\./out\.txt: the same file as -o \./out\.txt' -- \
                      --case I --kernel cubic --levels 3:5 -o ./out.txt --timing sub/../out.txt ;;
        timing_same_file_through_link) echo old > real.txt; ln -s real.txt link.txt
                  expect 2 '--timing link\.txt: the same file as -o real\.txt' -- --case I --kernel cubic --levels 3:5 -o real.txt --timing link.txt
                  [ "$(cat real.txt)" = old ] || fail "real.txt changed" ;;
        *) echo "unknown solver case '$name'"; exit 2 ;;
    esac
}

# --- programs with several outputs ------------------------------------------------------------
# table1 reads the committed rre output of case I (data/rre), so that every run below would have
# succeeded but for the output paths; out.txt is the output the failed run must not create.
run_table() {
    prog=table1
    no_o=1
    local rre_output=$source_dir/data/rre/case1_cubic_mid_known.txt
    [ -r "$rre_output" ] || { echo "SKIP: $rre_output is not readable"; exit 77; }
    case $name in
        tex_unwritable_writes_no_txt)  # the bad --tex is found before the work: no --txt appears
            expect 1 'nodir/t\.tex' -- --rre "$rre_output" --txt out.txt --tex nodir/t.tex ;;
        txt_unwritable_writes_no_tex)
            expect 1 'nodir/t\.txt' -- --rre "$rre_output" --txt nodir/t.txt --tex out.txt ;;
        tex_same_file_as_txt) echo old > out2.txt
            expect 2 '--tex \./out2\.txt: the same file as --txt out2\.txt' -- \
                --rre "$rre_output" --txt out2.txt --tex ./out2.txt
            [ "$(cat out2.txt)" = old ] || fail "out2.txt changed" ;;
        both_written)
            succeed --rre "$rre_output" --txt t.txt --tex t.tex
            grep -Eq '^h +m0 ' t.txt || fail "t.txt has no header line (h m0 ...)"
            grep -q 'tabular' t.tex || fail "t.tex has no tabular" ;;
        *) echo "unknown table case '$name'"; exit 2 ;;
    esac
}

# work_precision with the committed case I levels file and a timing file of the form the solver
# writes (--timing; the numbers are made up): the outputs are refused before any RRE run.
run_work_precision() {
    prog=work_precision
    no_o=1
    local levels_file=$source_dir/data/solver/case1_cubic.txt
    [ -r "$levels_file" ] || { echo "SKIP: $levels_file is not readable"; exit 77; }
    case $name in
        tex_unwritable_writes_nothing)
            expect 1 'nodir/w\.tex' -- --run "$levels_file=timing.txt" --points out.txt --txt out.txt.2 --tex nodir/w.tex
            [ -e out.txt.2 ] && fail "--txt out.txt.2 was created" ;;
        points_same_file_as_txt)
            expect 2 '--txt out3\.txt: the same file as --points out3\.txt' -- \
                --run "$levels_file=timing.txt" --points out3.txt --txt out3.txt
            [ -e out3.txt ] && fail "out3.txt was created" ;;
        *) echo "unknown work_precision case '$name'"; exit 2 ;;
    esac
}

# --- memory exhaustion in the harness (tests/cli/memory_exhaustion_probe.cpp) -----------------------
# The probe opens a temporary output and then asks for gigabytes, under a 500 MB cap: through MPFR
# (GMP's allocation hook) or operator new (std::bad_alloc).
run_memory() {
    local how
    case $name in
        gmp_failure_one_line) how=gmp ;;
        bad_alloc_one_line) how=new ;;
        *) echo "unknown memory case '$name'"; exit 2 ;;
    esac
    prog=memory_exhaustion_probe
    capped 500000
    expect 1 'data/input\.levels: out of memory' -- $how data/input.levels
}

# --- atomic output under signals (format/tests/atomic_write_probe.cpp) ---------------------------
# The probe creates its temporary file, writes part of the output, prints the temporary's path
# and waits for its standard input (a FIFO held open here) to end.
run_atomic() {
    set -m  # job control: a background job keeps SIGINT's default action (bash would ignore it)
    local sig
    case $name in
        sigint_removes_temporary) sig=INT ;;
        sigterm_removes_temporary) sig=TERM ;;
        sighup_removes_temporary | sighup_ignored_keeps_writing) sig=HUP ;;
        sigquit_removes_temporary) sig=QUIT ;;
        sigusr1_removes_temporary) sig=USR1 ;;
        sigusr2_removes_temporary) sig=USR2 ;;
        sigalrm_removes_temporary) sig=ALRM ;;
        sigxfsz_removes_temporary) sig=XFSZ ;;
        sigpipe_removes_temporary) sig=PIPE ;;
        sigrtmin_removes_temporary) sig=RTMIN ;;
        *) echo "unknown atomic case '$name'"; exit 2 ;;
    esac
    echo old > target.txt
    mkfifo control
    if [ $name = sighup_ignored_keeps_writing ]; then
        (trap '' HUP; exec "$bin" target.txt) < control > probe.out 2> probe.err &
    else
        "$bin" target.txt < control > probe.out 2> probe.err &
    fi
    local pid=$! status=0 temp i
    exec 3> control
    for i in $(seq 200); do [ -s probe.out ] && break; sleep 0.05; done
    temp=$(head -1 probe.out)
    [ -n "$temp" ] && [ -f "$temp" ] || fail "no temporary file while writing ('$temp')"
    case $(basename "$temp") in
        .sphrre-??????.tmp) ;;
        *) fail "the temporary file '$temp' is not named .sphrre-XXXXXX.tmp" ;;
    esac
    kill -s $sig $pid
    if [ $name = sighup_ignored_keeps_writing ]; then
        sleep 0.2
        kill -0 $pid 2> /dev/null || fail "an ignored SIGHUP killed the writer"
        exec 3>&-
        wait $pid || status=$?
        [ $status = 0 ] || fail "exit $status, expected 0 ($(cat probe.err))"
        [ "$(cat target.txt)" = "$(printf 'first part\nsecond part')" ] || fail "target.txt holds: $(cat target.txt)"
    else
        wait $pid || status=$?
        exec 3>&-
        local expected=$((128 + $(kill -l $sig)))
        [ $status = $expected ] || fail "exit $status, expected $expected (killed by SIG$sig)"
        [ "$(cat target.txt)" = old ] || fail "target.txt changed: $(cat target.txt)"
    fi
    [ -e "$temp" ] && fail "the temporary file $temp was left behind"
    no_temporaries
    echo "signal: SIG$sig, exit $status"
    set +m
}

case $prog in
    rre) run_rre ;;
    solver) run_solver ;;
    table) run_table ;;
    work_precision) run_work_precision ;;
    atomic) run_atomic ;;
    memory) run_memory ;;
    *) echo "unknown program '$prog' (rre, solver, table, work_precision, atomic or memory)"; exit 2 ;;
esac
if [ $failures -gt 0 ]; then exit 1; fi
echo "PASS [$prog $name]"
