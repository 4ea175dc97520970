#!/usr/bin/env bash
# make paper as a reviewer may run it: in a clone whose path holds a space, twice at the same time,
# then asked what it would still do. In a copy of the tree under "sp ace/", with stand-ins for
# cmake, dpkg-query, gnuplot and latexmk (tests/make/standins.sh) and the committed data as it is
# (every file of the copy one moment old, the programs older):
#   - two concurrent `make paper` runs both succeed, and every figure and paper/main.pdf is there,
#     with no temporary file left;
#   - right after, `make -q paper` returns 0, and `make -n paper` lists no program, gnuplot or
#     latexmk run;
#   - `make -n check-regen` works there too (its sub-make runs in the copy under build/regen/).
#
#   concurrent_paper.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
source "$(dirname "${BASH_SOURCE[0]}")/standins.sh"  # sets work

tree="$work/sp ace/clone"
copy_tree "$source_dir" "$tree"
git -C "$tree" init -q && git -C "$tree" add -A  # a clone: check-regen copies git's file list
standins_install "$work/bin"
export STANDIN_LOG=$work/calls.log
STANDIN_PROGRAMS=$(standin_programs "$tree" build)
# A figure takes long enough that the two runs draw the same ones at the same time.
export STANDIN_PROGRAMS PATH=$work/bin:$PATH STANDIN_GNUPLOT_SECONDS=0.5
fail() { echo "concurrent_paper: $*" >&2; exit 1; }

# The committed files one moment old; the machine-dependent outputs (timings, Table 2), which a
# clone does not have, made as if by an earlier run; the programs and the CMake cache older still.
old=$(( $(date +%s) - 3600 ))
for f in $(make -s -C "$tree" PREBUILT=yes --eval 'machine-dependent: ; @echo $(MACHINE_DEPENDENT)' machine-dependent); do
    mkdir -p "$(dirname "$tree/$f")" && echo "stand-in timing" > "$tree/$f"
done
mkdir -p "$tree/build/bin"
for p in $STANDIN_PROGRAMS; do touch "$tree/build/bin/$p" && chmod +x "$tree/build/bin/$p"; done
touch "$tree/build/CMakeCache.txt"
find "$tree" -path "$tree/.git" -prune -o -type f -exec touch -d "@$old" {} +
find "$tree/build" -type f -exec touch -d "@$((old - 60))" {} +

for run in 1 2; do
    make -C "$tree" --no-print-directory $( ((run == 2)) && echo -j8 ) paper > "$work/make$run.log" 2>&1 &
done
status=0
wait -n || status=1
wait -n || status=1
if ((status)); then
    tail -n 8 "$work/make1.log" "$work/make2.log" >&2
    fail "a make paper run failed"
fi
figures=$(make -s -C "$tree" PREBUILT=yes --eval 'figure-files: ; @echo $(FIGURES_PDF) paper/main.pdf' figure-files)
count=0
for f in $figures; do
    [[ -s $tree/$f ]] || fail "$f is missing after two concurrent make paper runs"
    count=$((count + 1))
done
leftover=$(find "$tree/paper" -name '*.tmp.*')
[[ -z $leftover ]] || fail "temporary files left: $leftover"

# Nothing is out of date now: make -q says so, make -n lists no run.
rc=0
make -q -C "$tree" --no-print-directory paper > "$work/q.log" 2>&1 || rc=$?
((rc == 0)) || { cat "$work/q.log" >&2; fail "make -q paper returned $rc right after make paper"; }
make -n -C "$tree" --no-print-directory paper > "$work/n.log" 2>&1 || { cat "$work/n.log" >&2; fail "make -n paper failed"; }
runs=$(grep -E '(^|[ /])(build/bin/|gnuplot|latexmk)' "$work/n.log" || true)
[[ -z $runs ]] || fail "make -n paper lists runs when nothing is out of date:"$'\n'"$runs"

make -n -C "$tree" --no-print-directory check-regen > "$work/regen.log" 2>&1 \
    || { tail -n 8 "$work/regen.log" >&2; fail "make -n check-regen failed under a path with a space"; }
grep -q 'bin/solver ' "$work/regen.log" || fail "make -n check-regen did not list the regeneration's solver runs"

echo "concurrent_paper: two concurrent make paper runs under '$tree' made all $count figures and the report;" \
     "make -q paper then returns 0 and make -n paper lists $(wc -l < "$work/n.log") lines, no run"
