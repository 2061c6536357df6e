#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The shared library exports exactly the C ABI: every defined dynamic symbol is hxs_*, and
# every function declared in hexstruct.h is exported.
# usage: check_exports.sh LIBRARY HEADER [EXPORT_MACRO]   (default HXS_API)
set -eu
lib=$1
header=$2
macro=${3:-HXS_API}
exported=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sed 's/@.*//' | sort -u)
bad=$(printf '%s\n' "$exported" | grep -v '^hxs_' || true)
if [ -n "$bad" ]; then
  echo "symbols exported beyond hxs_*:"; printf '%s\n' "$bad" | head -20; exit 1
fi
declared=$(grep -o "$macro"'[^(]*(' "$header" | sed 's/($//' | awk '{print $NF}' | tr -d '*' | sort -u)
missing=$(printf '%s\n' "$declared" | while read -r f; do printf '%s\n' "$exported" | grep -qx "$f" || echo "$f"; done)
if [ -n "$missing" ]; then
  echo "declared in $header but not exported:"; printf '%s\n' "$missing"; exit 1
fi
echo "exports ok: $(printf '%s\n' "$exported" | wc -l) hxs_* symbols, all declared functions present"
