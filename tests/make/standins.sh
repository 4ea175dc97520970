# Sourced by the tests of the Makefile: stand-ins for the tools its recipes call, so that a test
# runs the Makefile's own recipes without compiling, solving or typesetting anything.
#
#   standins_install BIN          writes the stand-ins into BIN (cmake, dpkg-query, gnuplot, latexmk)
#   standin_programs SOURCE BUILD prints the names of the programs the Makefile expects in BUILD/bin
#   copy_tree SOURCE DEST         copies the tracked files of SOURCE (or, without git, every file
#                                 outside its build trees) to DEST, keeping their relative paths
#
# Sourcing it also sets `work`, a temporary folder removed on exit, and makes every make that the
# test runs a make of its own, not a sub-make of the one that runs the tests.
#
# The stand-ins log one line per call to $STANDIN_LOG. STANDIN_PROGRAMS lists what the stand-in
# cmake "builds" (empty executables in DIR/bin, left alone when they exist); gnuplot takes
# STANDIN_GNUPLOT_SECONDS (0.2 unless set) for each figure.

standins_install() {
    local bin=$1
    mkdir -p "$bin"
    cat > "$bin/cmake" <<'EOF'
#!/usr/bin/env bash
# -S SRC -B DIR ...: writes DIR/CMakeCache.txt. --build DIR [--target T] ...: the programs.
echo "cmake $*" >> "$STANDIN_LOG"
if [[ $1 == -S ]]; then mkdir -p "$4" && touch "$4/CMakeCache.txt"; fi
if [[ $1 == --build ]]; then
    mkdir -p "$2/bin"
    for p in $STANDIN_PROGRAMS; do [[ -e $2/bin/$p ]] || { touch "$2/bin/$p"; chmod +x "$2/bin/$p"; }; done
fi
EOF
    cat > "$bin/dpkg-query" <<'EOF'
#!/usr/bin/env bash
# Every package is installed.
echo 'install ok installed'
EOF
    cat > "$bin/gnuplot" <<'EOF'
#!/usr/bin/env bash
# gnuplot -c SCRIPT DATA... OUT: checks that the script and the data exist, writes OUT.
echo "gnuplot $*" >> "$STANDIN_LOG"
[[ $1 == -c ]] || { echo "gnuplot stand-in: expected -c SCRIPT" >&2; exit 2; }
shift
args=("$@")
out=${args[-1]}
for f in "${args[@]:0:${#args[@]}-1}"; do [[ -f $f ]] || { echo "gnuplot stand-in: no file $f" >&2; exit 1; }; done
# gnuplot opens its output first (set output) and writes it while it draws.
exec 3> "$out"
sleep "${STANDIN_GNUPLOT_SECONDS:-0.2}"
echo "stand-in figure" >&3
EOF
    cat > "$bin/latexmk" <<'EOF'
#!/usr/bin/env bash
# latexmk ... -outdir=DIR -usepretex=TEXT FILE.tex: checks that DIR and every path that TEXT
# defines (\def\NAME{PATH}) exist, writes DIR/FILE.pdf.
echo "latexmk $*" >> "$STANDIN_LOG"
outdir= pretex= file=
for a in "$@"; do
    case $a in
        -outdir=*) outdir=${a#-outdir=} ;;
        -usepretex=*) pretex=${a#-usepretex=} ;;
        -*) ;;
        *) [[ -z $file ]] || { echo "latexmk stand-in: two files: $file, $a" >&2; exit 2; }; file=$a ;;
    esac
done
[[ -d $outdir ]] || { echo "latexmk stand-in: -outdir '$outdir' is not a directory" >&2; exit 1; }
[[ -f $file ]] || { echo "latexmk stand-in: no file '$file'" >&2; exit 1; }
while read -r path; do
    [[ -e $path ]] || { echo "latexmk stand-in: -usepretex names '$path', which does not exist" >&2; exit 1; }
done < <(grep -o '{[^}]*}' <<< "$pretex" | tr -d '{}')
sleep 0.2
echo "stand-in report" > "$outdir/${file%.tex}.pdf"
EOF
    chmod +x "$bin"/*
}

standin_programs() {
    make -s -C "$1" PREBUILT=yes BUILD="$2" \
        --eval 'standin-programs: ; @echo $(notdir $(SOLVER) $(PIPELINE_PROGRAMS))' standin-programs
}

copy_tree() {
    local source=$1 dest=$2
    mkdir -p "$dest"
    if git -C "$source" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
        git -C "$source" ls-files -z
    else
        (cd "$source" && find . \( -path './build*' -o -path ./.git \) -prune -o -type f -print0)
    fi | (cd "$source" && xargs -0 cp --parents -t "$dest")
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset MAKEFLAGS MFLAGS MAKELEVEL
