#!/usr/bin/env bash
# headline.sh LEDGER OUT: the paper's headline claims, as the ledger judges them, in a short table
# (the README's first screen quotes it): the abstract's error reduction and highest order, the
# conclusions' levels, error and order. Every value is the ledger's; nothing is computed here.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: headline.sh LEDGER OUT" >&2; exit 2; }
ledger=$1 out=$2
temp=$(mktemp "$out.tmp.XXXXXX")
trap 'rm -f "$temp"' EXIT
{
  echo "# The paper's headline claims beside ours (binary128) and the exact-arithmetic value of the same quantity,"
  echo "# with the ledger's verdict; exact holds exact-arithmetic values only, resolved what binary128 resolves under"
  echo "# the criterion; selected from $ledger, which gives every reason"
  awk '
    /^#/ || NF == 0 { next }
    !header { for (i = 1; i <= NF; i++) c[$i] = i; header = 1; next }
    { row[$c["id"]] = $0; paper[$c["id"]] = $c["paper"]; ours[$c["id"]] = $c["ours"];
      exact[$c["id"]] = $c["exact"]; resolved[$c["id"]] = $c["resolved"]; verdict[$c["id"]] = $c["verdict"] }
    END {
      n = split("A.error.m0 A.error.m4 A.order.highest C.steady.levels C.steady.order C.unsteady.order", ids, " ")
      label["A.error.m0"] = "abstract: |E| of psi(1/2), N_p = 1024"
      label["A.error.m4"] = "abstract: ... after four extrapolations"
      label["A.order.highest"] = "abstract: highest order"
      label["C.steady.levels"] = "conclusions: levels enough (steady)"
      label["C.steady.order"] = "conclusions: order (steady)"
      label["C.unsteady.order"] = "conclusions: order (unsteady)"
      printf "%-41s %-9s %-12s %-12s %-9s %s\n", "claim", "paper", "ours", "exact", "resolved", "verdict"
      for (k = 1; k <= n; k++) {
        id = ids[k]
        if (!(id in row)) { print "headline.sh: no ledger row " id > "/dev/stderr"; exit 1 }
        printf "%-41s %-9s %-12s %-12s %-9s %s\n", "\"" label[id] "\"", paper[id], ours[id], exact[id], resolved[id], verdict[id]
      }
    }' "$ledger"
} > "$temp"
mv -f "$temp" "$out"
trap - EXIT
