#!/usr/bin/env bash
# The Debian packages of a goal are installed by one apt-get run, never two at once, none twice,
# none forgotten. Stand-ins on PATH: dpkg-query (a package is installed once the stand-in apt-get
# has installed it), apt-get (logs each call with its start and end, fails at once when another
# apt-get holds the lock, as apt does, and takes half a second), id (root), and cmake (tests/make/standins.sh).
# `make -n paper` and `make -n check` run at the same time, then `make -n paper check`: make runs
# the recipes of its included makefiles (the install stamps) even under -n, so the installs
# happen, and nothing else does.
#
#   deps_install.sh SOURCE_DIR [VARIABLE=VALUE...]   (the assignments go to every make run:
#   DEPS_LOCK= takes the lock away, and the test fails)
set -euo pipefail
source_dir=$1
shift
overrides=("$@")
source "$(dirname "${BASH_SOURCE[0]}")/standins.sh"  # sets work
bin=$work/bin
standins_install "$bin"  # then a dpkg-query, an apt-get and an id of this test's own
export STANDIN_STATE=$work/state STANDIN_LOG=$work/calls.log STANDIN_APT_LOG=$work/apt.log
mkdir -p "$STANDIN_STATE"
touch "$STANDIN_STATE/installed" "$STANDIN_APT_LOG"

cat > "$bin/dpkg-query" <<'EOF'
#!/usr/bin/env bash
# dpkg-query -W -f=FORMAT PACKAGE: the status line of an installed package, else exit 1.
package=${!#}
if grep -qx -- "$package" "$STANDIN_STATE/installed"; then echo 'install ok installed'; exit 0; fi
echo "dpkg-query: no packages found matching $package" >&2
exit 1
EOF
cat > "$bin/apt-get" <<'EOF'
#!/usr/bin/env bash
# apt-get update | apt-get install -y [-o OPTION] PACKAGE...: holds the lock for half a second.
exec 9> "$STANDIN_STATE/lock"
if ! flock -n 9; then
    echo "E: Could not get lock $STANDIN_STATE/lock. It is held by another apt-get" >&2
    echo "refused $$ ${RUN_TAG:-?} $*" >> "$STANDIN_APT_LOG"
    exit 100
fi
echo "start $$ ${RUN_TAG:-?} $*" >> "$STANDIN_APT_LOG"
sleep 0.5
if [[ $1 == install ]]; then
    shift
    for arg in "$@"; do
        case $arg in -y) ;; -o) ;; *::*) ;; *) echo "$arg" >> "$STANDIN_STATE/installed" ;; esac
    done
fi
echo "end $$" >> "$STANDIN_APT_LOG"
EOF
cat > "$bin/id" <<'EOF'
#!/usr/bin/env bash
echo 0
EOF
chmod +x "$bin"/*

build=$work/build
STANDIN_PROGRAMS=$(standin_programs "$source_dir" "$build")
export STANDIN_PROGRAMS PATH=$bin:$PATH
run_make() {  # TAG GOAL...
    local tag=$1; shift
    RUN_TAG=$tag make -n -C "$source_dir" --no-print-directory BUILD="$build" CMAKE="$bin/cmake" ${overrides[@]+"${overrides[@]}"} "$@" \
        > "$work/make-$tag.log" 2>&1
}
fail() {
    echo "deps_install: $*" >&2
    for f in "$work"/make-*.log; do echo "---- $f (last lines)" >&2; tail -n 5 "$f" >&2; done
    echo "---- apt-get log" >&2; cat "$STANDIN_APT_LOG" >&2
    exit 1
}

run_make paper paper & paper_pid=$!
run_make check check & check_pid=$!
wait "$paper_pid" || fail "make -n paper failed"
wait "$check_pid" || fail "make -n check failed"
run_make both paper check || fail "make -n paper check failed"

# No two apt-get runs at once: none refused its lock, and the log alternates start, end.
! grep -q '^refused' "$STANDIN_APT_LOG" || fail "an apt-get run found the lock held by another"
awk '$1 == "start" { if (running) bad = 1; running = $2 } $1 == "end" { running = "" } END { exit bad }' \
    "$STANDIN_APT_LOG" || fail "two apt-get runs overlapped"
# One make run, at most one install; no package installed twice.
installs=$(grep -c '^start .* install ' "$STANDIN_APT_LOG" || true)
for tag in paper check both; do
    n=$(grep -c "^start [0-9]* $tag install " "$STANDIN_APT_LOG" || true)
    ((n <= 1)) || fail "make ($tag) ran apt-get install $n times"
done
repeated=$(sort "$STANDIN_STATE/installed" | uniq -d)
[[ -z $repeated ]] || fail "installed twice: $repeated"
# What the goals need, as this test knows it: the compiler and CMake, Boost, GSL, MPFR and Catch2
# for the build and the tests, clang for the fuzzer; gnuplot, latexmk, TeX, pdftoppm and mpmath for
# the report; pandas for the loader test.
needed="g++ make cmake libboost-dev libboost-program-options-dev libgsl-dev libmpfr-dev libgmp-dev catch2 clang
        gnuplot-nox latexmk texlive-latex-recommended texlive-latex-extra poppler-utils python3-mpmath
        python3-pandas"
for p in $needed; do
    grep -qx -- "$p" "$STANDIN_STATE/installed" || fail "package $p was never installed"
done
# The third run found every package installed.
! grep -q '^start [0-9]* both ' "$STANDIN_APT_LOG" || fail "make -n paper check ran apt-get again"
echo "deps_install: $installs apt-get install runs for make -n paper and make -n check at once, none overlapping," \
     "$(wc -l < "$STANDIN_STATE/installed") packages, each once"
