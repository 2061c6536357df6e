// SPDX-License-Identifier: BSD-3-Clause
// hexstruct.h compiled alone as C++17 under -Wall -Wextra -pedantic -Werror.
#include "hexstruct/hexstruct.h"

int main() { return hxs_version() == HXS_VERSION ? 0 : 1; }
