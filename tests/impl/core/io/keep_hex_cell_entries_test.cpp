// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/keep_hex_cell_entries.hpp"

#include <gtest/gtest.h>

namespace hxs {
namespace {

TEST(KeepHexCellEntries, KeepsTheEntriesOfHexCellsInOrder) {
  DataArray a;
  a.on_cells = true;
  a.components = 2;
  a.values = {0, 1, 10, 11, 20, 21, 30, 31};
  keep_hex_cell_entries({1, 0, 0, 1}, a);
  EXPECT_EQ(a.values, (std::vector<double>{0, 1, 30, 31}));
}

TEST(KeepHexCellEntries, LeavesPointArraysAlone) {
  DataArray a;
  a.on_cells = false;
  a.values = {1, 2, 3};
  keep_hex_cell_entries({0, 0, 0}, a);
  EXPECT_EQ(a.values.size(), 3u);
}

}  // namespace
}  // namespace hxs
