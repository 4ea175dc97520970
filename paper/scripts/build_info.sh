#!/usr/bin/env bash
# build_info.sh OUT: the report's title-page facts as LaTeX macros (\BuildCommit, \BuildDate,
# \BuildCompiler, \BuildBoost, \BuildGSL, \BuildMPFR, \BuildMpmath, \BuildCMake, \BuildGnuplot, \BuildTeX). Machine- and commit-dependent,
# so it lives under build/ and is never committed. OUT is rewritten only when its text changes, so
# that the PDF is not rebuilt for nothing.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: build_info.sh OUT" >&2; exit 2; }
out=$1

first_line() { "$@" 2>/dev/null | head -n 1 || true; }
# LaTeX-safe text: the characters that version strings can hold and TeX treats specially.
tex() { sed -e 's/\\/\\textbackslash{}/g' -e 's/[_&%#$]/\\&/g' -e 's/[{}]/\\&/g' -e 's/~/\\textasciitilde{}/g'; }

if git rev-parse --git-dir >/dev/null 2>&1; then
  commit=$(git describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)
  commit_date=$(git log -1 --format=%cs 2>/dev/null || echo unknown)
else
  commit="not a git checkout"
  commit_date=unknown
fi
boost=$(sed -n 's/^#define BOOST_LIB_VERSION "\(.*\)"/\1/p' /usr/include/boost/version.hpp 2>/dev/null | tr _ .)
mpfr=$(sed -n 's/^#define MPFR_VERSION_STRING "\(.*\)"/\1/p' /usr/include/mpfr.h 2>/dev/null)
mpmath=$(python3 -c 'import mpmath; print(mpmath.__version__)' 2>/dev/null || true)

mkdir -p "$(dirname "$out")"
temp=$(mktemp "$out.tmp.XXXXXX")
trap 'rm -f "$temp"' EXIT
{
  echo "% build_info.sh: the build this report came from (not committed)"
  printf '\\newcommand\\BuildCommit{%s}\n' "$(printf '%s' "$commit" | tex)"
  printf '\\newcommand\\BuildDate{%s (commit of %s)}\n' "$(date -u +%Y-%m-%d)" "$commit_date"
  printf '\\newcommand\\BuildCompiler{%s}\n' "$(first_line g++ --version | tex)"
  printf '\\newcommand\\BuildBoost{%s}\n' "${boost:-unknown}"
  printf '\\newcommand\\BuildGSL{%s}\n' "$(first_line gsl-config --version | tex)"
  printf '\\newcommand\\BuildMPFR{%s}\n' "$(printf '%s' "${mpfr:-unknown}" | tex)"
  printf '\\newcommand\\BuildMpmath{%s}\n' "$(printf '%s' "${mpmath:-unknown}" | tex)"
  printf '\\newcommand\\BuildCMake{%s}\n' "$(first_line cmake --version | tex)"
  printf '\\newcommand\\BuildGnuplot{%s}\n' "$(first_line gnuplot --version | tex)"
  printf '\\newcommand\\BuildTeX{%s}\n' "$(first_line pdflatex --version | tex)"
} > "$temp"
if cmp -s "$temp" "$out" 2>/dev/null; then exit 0; fi
mv -f "$temp" "$out"
trap - EXIT
