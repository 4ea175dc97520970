#!/usr/bin/env bash
# README.md quotes generated results verbatim, so that its numbers come from generated files.
# Each quote sits between two marker lines, inside a ``` fence:
#     <!-- BEGIN paper/tables/table5.txt -->
#     ```
#     ...the quoted lines...
#     ```
#     <!-- END paper/tables/table5.txt -->
# The name is a file, from the top of the repository; which of its lines are quoted is fixed
# below, by its base name.
#
#   readme_quotes.sh check  README.md   exit 1 (and say which) when a quote is stale
#   readme_quotes.sh update README.md   rewrite the quotes in place (atomically)
set -euo pipefail

usage() { echo "usage: readme_quotes.sh check|update README.md" >&2; exit 2; }
[ $# -eq 2 ] || usage
mode=$1 readme=$2
[ "$mode" = check ] || [ "$mode" = update ] || usage
[ -f "$readme" ] || { echo "readme_quotes.sh: error: $readme: no such file" >&2; exit 1; }

# The lines of a generated file that README.md quotes.
extract() {
  local file=$1
  [ -f "$file" ] || { echo "readme_quotes.sh: error: $file: no such file (run make paper)" >&2; exit 1; }
  case $(basename "$file") in
    table4.txt|table5.txt|headline.txt) grep -v '^#' "$file" ;;                        # the table itself
    ledger_sensitivity.txt) grep -v '^#' "$file"; grep -E '^# sets reproduced' "$file" ;;  # the table, the tally
    paper_orders.txt) grep -v '^#' "$file" | grep -v '^"Table 1"' ;;                  # the header, the text's cells
    ledger.txt) grep -E '^# (Table [0-9](, elements|, sets)?|abstract, Section 4, conclusions|all|computed numbers|definitional numbers[^:]*|defects):' "$file" ;;  # the counts
    *_best.txt) grep -E '^# (rre |uncertainty)' "$file"; grep -v '^#' "$file" ;;        # command, rule, rows
    coverage.txt) grep -E '^# (best|lsq): ' "$file" ;;                                      # the summary
    *) echo "readme_quotes.sh: error: no quote rule for $1" >&2; exit 1 ;;
  esac
}

# The quote of one name as README.md has it (fences excluded).
quoted() {
  awk -v name="$1" '$0 == "<!-- END " name " -->" { f = 0 }
                    f && $0 != "```" { print }
                    $0 == "<!-- BEGIN " name " -->" { f = 1 }' "$readme"
}

names=$(sed -n 's/^<!-- BEGIN \(.*\) -->$/\1/p' "$readme")
if [ "$mode" = check ]; then
  status=0
  for name in $names; do
    if ! diff <(quoted "$name") <(extract "$name") >/dev/null; then
      echo "readme_quotes.sh: $readme's quote of $name is stale: run make readme" >&2
      status=1
    fi
  done
  exit $status
fi

temp=$(mktemp "$readme.tmp.XXXXXX")
trap 'rm -f "$temp"' EXIT
{
  skip=
  while IFS= read -r line; do
    if [ -n "$skip" ]; then   # inside a quote: its END marker was written with the new text
      [ "$line" = "<!-- END $skip -->" ] && skip=
      continue
    fi
    printf '%s\n' "$line"
    case $line in
      "<!-- BEGIN "*" -->")
        name=${line#<!-- BEGIN }; name=${name% -->}
        echo '```'; extract "$name"; echo '```'
        echo "<!-- END $name -->"
        skip=$name ;;
    esac
  done < "$readme"
} > "$temp"
chmod 644 "$temp"
mv -f "$temp" "$readme"
trap - EXIT
