#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# libhexstruct is meant to be permissive (README, Licences): neither it nor any library it
# loads may be SuiteSparse CHOLMOD (GPL-2+ Supernodal module), TetGen (AGPL-3) or CGAL (GPL-3).
# Those belong to libhexstruct_generate only. Checks the DT_NEEDED entries and ldd's closure.
# usage: check_no_copyleft.sh LIBRARY
set -eu
lib=$1
pattern='libcholmod|libtet\.|libCGAL'
needed=$(readelf -d "$lib" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
bad=$(printf '%s\n' "$needed" | grep -E "$pattern" || true)
if [ -n "$bad" ]; then
  echo "$lib needs copyleft libraries:"; printf '%s\n' "$bad"; exit 1
fi
bad=$(ldd "$lib" | grep -E "$pattern" || true)
if [ -n "$bad" ]; then
  echo "$lib loads copyleft libraries through its dependencies:"; printf '%s\n' "$bad"; exit 1
fi
echo "no copyleft library among the $(printf '%s\n' "$needed" | wc -l) DT_NEEDED entries of $lib or their closure"
