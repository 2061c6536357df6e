#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Every function of hexstruct.h has a bind(C, name="...") interface in the Fortran module,
# and every such name is a function of hexstruct.h (no stale or misspelled bindings).
# usage: check_fortran_coverage.sh HEADER MODULE.f90
set -eu
header=$1
module=$2
declared=$(grep -o 'HXS_API[^(]*(' "$header" | sed 's/($//' | awk '{print $NF}' | tr -d '*' | sort -u)
bound=$(grep -o 'name="hxs_[a-z0-9_]*"' "$module" | sed 's/name="//; s/"$//' | sort -u)
missing=$(printf '%s\n' "$declared" | while read -r f; do printf '%s\n' "$bound" | grep -qx "$f" || echo "$f"; done)
stale=$(printf '%s\n' "$bound" | while read -r f; do printf '%s\n' "$declared" | grep -qx "$f" || echo "$f"; done)
status=0
if [ -n "$missing" ]; then echo "C functions without a Fortran binding:"; printf '  %s\n' $missing; status=1; fi
if [ -n "$stale" ]; then echo "Fortran bindings to functions not in hexstruct.h:"; printf '  %s\n' $stale; status=1; fi
[ $status -eq 0 ] && echo "fortran coverage ok: $(printf '%s\n' "$bound" | wc -l) functions bound"
exit $status
