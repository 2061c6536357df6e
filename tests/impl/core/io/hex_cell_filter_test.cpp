// SPDX-License-Identifier: BSD-3-Clause
// The one cell filter of the legacy VTK and VTU readers: what is kept, skipped, refused and
// noted. Both readers' own tests (read_legacy_vtk_test, read_vtu_test) read files through it.
#include "core/io/hex_cell_filter.hpp"

#include <gtest/gtest.h>

namespace hxs {
namespace {

const int64_t kHex[8] = {0, 1, 2, 3, 4, 5, 6, 7};
const int64_t kQuad[4] = {0, 1, 2, 3};

TEST(HexCellFilter, KeepsHexahedraReordersVoxelsAndSkipsTheRest) {
  HexCellFilter f(HexCellFilter::Layout::Xml, false);
  EXPECT_FALSE(f.add(0, 12, kHex, 8, 8));
  EXPECT_FALSE(f.add(1, 9, kQuad, 4, 8));
  EXPECT_FALSE(f.add(2, 11, kHex, 8, 8, 100));  // a voxel of a later piece
  EXPECT_EQ(f.num_cells(), 3);
  EXPECT_EQ(f.num_hexes(), 2);
  std::vector<std::string> notes;
  f.append_notes(notes);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0], "skipped 1 cells of type 9 (quad)");
  EXPECT_NE(notes[1].find("voxel"), std::string::npos);
  EXPECT_EQ(f.take_hexes(), (std::vector<int64_t>{0, 1, 2, 3, 4, 5, 6, 7, 100, 101, 103, 102, 104, 105, 107, 106}));
}

TEST(HexCellFilter, CellDataKeepTheEntriesOfTheHexesInOrder) {
  HexCellFilter f(HexCellFilter::Layout::Legacy, false);
  for (const int64_t type : {12, 9, 9, 12}) f.add(0, type, kHex, type == 12 ? 8 : 4, 8);
  DataArray a;
  a.on_cells = true;
  a.components = 2;
  a.values = {0, 1, 10, 11, 20, 21, 30, 31};
  f.keep_hex_entries(a);
  EXPECT_EQ(a.values, (std::vector<double>{0, 1, 30, 31}));
  DataArray p;
  p.on_cells = false;
  p.values = {1, 2, 3};
  f.keep_hex_entries(p);
  EXPECT_EQ(p.values.size(), 3u);
}

TEST(HexCellFilter, ProblemsSayWhichPartOfTheCell) {
  HexCellFilter f(HexCellFilter::Layout::Xml, false);
  auto p = f.add(5, 200, kHex, 8, 8);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->part, HexCellFilter::Part::Type);
  EXPECT_EQ(p->message, "cell 5 has unknown cell type 200");
  p = f.add(6, 10, kHex, 8, 8);  // 8 ids under VTK_TETRA
  ASSERT_TRUE(p);
  EXPECT_EQ(p->part, HexCellFilter::Part::Type);
  EXPECT_NE(p->message.find("accept_hex_as_cell_type_10"), std::string::npos);
  p = f.add(7, 12, kHex, 7, 8);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->part, HexCellFilter::Part::Count);
  p = f.add(8, 12, kHex, 8, 6);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->part, HexCellFilter::Part::Vertex);
  EXPECT_EQ(p->id_index, 6);
  EXPECT_EQ(p->message, "cell 8 uses vertex 6 of 6");
  EXPECT_EQ(f.num_cells(), 0) << "a refused cell is not kept";
  std::vector<std::string> notes;
  f.append_notes(notes);
  EXPECT_EQ(notes, std::vector<std::string>{"the file has no hexahedra: the mesh is empty"});
}

TEST(HexCellFilter, TypeTenHexesWhenAcceptedAndLegacyPolyhedraUnchecked) {
  HexCellFilter accept(HexCellFilter::Layout::Legacy, true);
  EXPECT_FALSE(accept.add(0, 10, kHex, 8, 8));
  EXPECT_EQ(accept.num_hexes(), 1);
  // Legacy polyhedron records interleave face sizes with ids: not vertex ids.
  const int64_t poly[5] = {1, 4, 0, 1, 99};
  EXPECT_FALSE(accept.add(1, 42, poly, 5, 8));
  HexCellFilter xml(HexCellFilter::Layout::Xml, true);
  EXPECT_TRUE(xml.add(0, 42, poly, 5, 8));
}

}  // namespace
}  // namespace hxs
