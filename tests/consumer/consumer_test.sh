#!/usr/bin/env bash
# consumer_test.sh BUILD_DIR CONSUMER_SOURCE: installs the project from BUILD_DIR into a temporary
# prefix, checks that it holds the public headers and none of the internal ones, then configures,
# builds (every installed header included together, and the program) and runs the consumer project
# there with find_package(sphrre).
# The consumer extrapolates v = 1 + h^2 at h = 1/2, 1/4 (1.25, 1.0625) with rre::extrapolate: one
# order-2 Richardson step, 1.0625 + (1.0625 - 1.25)/3, removes the h^2 term exactly (every term is
# a binary fraction): the answer is 1, printed with binary128's 36 digits. The cell rests on a
# single difference, so it has no diagnosis: NA.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: consumer_test.sh BUILD_DIR CONSUMER_SOURCE" >&2; exit 2; }
build=$1 source=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/sphrre-consumer.XXXXXX")
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
for f in bin/solver bin/rre include/sphrre/levels_file.hpp include/sphrre/richardson.hpp lib/cmake/sphrre/sphrreConfig.cmake; do
  [ -e "$work/prefix/$f" ] || { echo "FAIL: the install lacks $f"; exit 1; }
done
for f in include/sphrre/atomic_file.hpp include/sphrre/decimal.hpp include/sphrre/escape.hpp; do
  [ ! -e "$work/prefix/$f" ] || { echo "FAIL: the install has the internal header $f"; exit 1; }
done
"$work/prefix/bin/rre" --version >/dev/null || { echo "FAIL: the installed rre does not run"; exit 1; }

cmake -S "$source" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }

printf '# v = 1 + h^2\nh v\n5.0e-01 1.25\n2.5e-01 1.0625\n' >"$work/levels.txt"
got=$("$work/build/extrapolate_levels" "$work/levels.txt" v)
want='1.00000000000000000000000000000000000e+00 NA'
[ "$got" = "$want" ] || { echo "FAIL: the consumer printed '$got', expected $want"; exit 1; }
echo "consumer: installed, found with find_package(sphrre), built and ran: $got"
