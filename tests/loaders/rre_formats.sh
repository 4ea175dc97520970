#!/usr/bin/env bash
# rre's --format json and csv in their users' loaders: pandas (rre_formats.py), and R's read.csv
# in one call, read.csv(path, comment.char = "#"), when R is installed (else that part says it is
# skipped). Usage: rre_formats.sh RRE LEVELS_FILE
set -eu
rre=$1 levels=$2
/usr/bin/python3 "$(dirname "$0")/rre_formats.py" "$rre" "$levels"
if ! command -v Rscript >/dev/null; then
    echo "rre_formats: R is not installed: read.csv not tried"
    exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$rre" "$levels" --best --var psi_mid,psi_mean --table --format csv -o "$work/best.csv"
"$rre" "$levels" --best --var psi_mid,psi_mean --table >"$work/best.txt"
rows=$(grep -vc '^#' "$work/best.txt")
Rscript -e 'f <- read.csv(commandArgs(TRUE)[1], comment.char = "#", colClasses = "character");
            stopifnot(nrow(f) == as.integer(commandArgs(TRUE)[2]) - 1, names(f)[1] == "var", f$var == c("psi_mid", "psi_mean"))' \
    "$work/best.csv" "$rows"
echo "rre_formats: R read.csv(comment.char = \"#\") loads --format csv"
