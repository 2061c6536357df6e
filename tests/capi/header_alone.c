/* SPDX-License-Identifier: BSD-3-Clause */
/* hexstruct.h must compile alone as C99 (-Wall -Wextra -pedantic -Werror) and expose its
 * version macros; this program is also built as C++17 from header_alone.cpp. */
#include "hexstruct/hexstruct.h"

int main(void) {
  const hxs_id invalid = HXS_ID_INVALID;
  return (hxs_version() == HXS_VERSION && invalid == -1) ? 0 : 1;
}
