#!/usr/bin/env bash
# Two make runs in one clone must not run cmake in the same build tree at the same time: the
# Makefile takes a lock (flock on BUILD/.build-lock) around every cmake call. This runs two makes
# of the build stamp at once against a stand-in for cmake that logs when it starts and ends and
# takes a second each time, then checks from the log that no two calls overlapped.
#
#   build_lock.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fake_cmake=$work/cmake
cat > "$fake_cmake" <<'FAKE'
#!/usr/bin/env bash
# Stand-in for cmake: "-S SRC -B DIR ..." writes DIR/CMakeCache.txt; "--build DIR ..." builds nothing.
echo "start $$ $*" >> "$FAKE_CMAKE_LOG"
sleep 1
if [[ $1 == -S ]]; then mkdir -p "$4" && touch "$4/CMakeCache.txt"; fi
echo "end $$" >> "$FAKE_CMAKE_LOG"
FAKE
chmod +x "$fake_cmake"

# A make of its own, not a sub-make of whatever make runs the tests.
unset MAKEFLAGS MFLAGS MAKELEVEL
export FAKE_CMAKE_LOG=$work/cmake.log
build=$work/build
for run in 1 2; do
    make -C "$source_dir" --no-print-directory BUILD="$build" CMAKE="$fake_cmake" "$build/stamps/built" \
        > "$work/make$run.log" 2>&1 &
done
status=0
wait -n || status=1
wait -n || status=1
if ((status)); then
    echo "build_lock: a make run failed:" >&2
    cat "$work/make1.log" "$work/make2.log" >&2
    exit 1
fi

# Every call must end before the next one starts: the log alternates start, end, start, end.
calls=$(grep -c '^start' "$FAKE_CMAKE_LOG")
if ((calls < 2)); then
    echo "build_lock: expected at least two cmake calls, the log has $calls" >&2
    exit 1
fi
awk '
    $1 == "start" { if (running) { print "build_lock: cmake call " $2 " started while " running " was running" > "/dev/stderr"; bad = 1 } running = $2 }
    $1 == "end"   { running = "" }
    END           { exit bad }
' "$FAKE_CMAKE_LOG"
echo "build_lock: $calls cmake calls from two concurrent make runs, none overlapping"
