#!/usr/bin/env bash
# An edit anywhere in the C++ or CMake sources reaches the build: in a copy of the tree, with a
# stand-in cmake that logs its calls, touch one file in every folder that holds a C++ or CMake
# file and check that `make` then calls cmake --build for the pipeline's programs (make paper) and
# for everything (make check), and that with nothing touched it calls nothing.
#
#   sources_rebuild.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
source "$(dirname "${BASH_SOURCE[0]}")/standins.sh"  # sets work

tree=$work/tree build=$work/build
copy_tree "$source_dir" "$tree"
git -C "$tree" init -q  # a clone: the Makefile asks git for the list of files
standins_install "$work/bin"
export STANDIN_LOG=$work/calls.log
STANDIN_PROGRAMS=$(standin_programs "$tree" "$build")
export STANDIN_PROGRAMS PATH=$work/bin:$PATH

stamps="$build/stamps/programs-built $build/stamps/built"
build_calls() {  # runs make on the build stamps; prints the targets of its cmake --build calls
    : > "$STANDIN_LOG"
    make -C "$tree" --no-print-directory BUILD="$build" CMAKE="$work/bin/cmake" $stamps > "$work/make.log" 2>&1 \
        || { cat "$work/make.log" >&2; echo "sources_rebuild: make failed" >&2; exit 1; }
    awk '$2 == "--build" { t = "all"; for (i = 3; i <= NF; i++) if ($i == "--target") t = $(i + 1); print t }' \
        "$STANDIN_LOG" | sort | tr '\n' ' '
}

# Every file of the copy a moment in the past, so that a touch makes one file the newest.
old=@$(( $(date +%s) - 3600 ))
find "$tree" -type f -exec touch -d "$old" {} +
build_calls > /dev/null
calls=$(build_calls)
[[ -z $calls ]] || { echo "sources_rebuild: nothing touched, yet cmake --build ran for: $calls" >&2; exit 1; }

# The folders, found here by file name: every folder with a C++ file or a CMake file in it.
mapfile -t files < <(cd "$tree" && find . -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \
    -o -name CMakeLists.txt -o -name '*.cmake' -o -name '*.cmake.in' \) -printf '%h %p\n' | sort -k1,1 -u | cut -d' ' -f2)
((${#files[@]} >= 10)) || { echo "sources_rebuild: only ${#files[@]} source folders found" >&2; exit 1; }
stale=()
for f in "${files[@]}"; do
    touch "$tree/$f"
    calls=$(build_calls)
    [[ $calls == *pipeline_programs* && $calls == *all* ]] || stale+=("$f (cmake --build for: ${calls:-nothing})")
    touch -d "$old" "$tree/$f"
done
if ((${#stale[@]})); then
    printf 'sources_rebuild: touching %s did not rebuild the programs\n' "${stale[@]}" >&2
    exit 1
fi
echo "sources_rebuild: a touched file in each of ${#files[@]} source folders rebuilds the programs"
