// SPDX-License-Identifier: BSD-3-Clause
// The published counts. Beside every mesh in hex/xu2019_weighted_ranking_simplified/ a .txt
// printed by the reference implementation (Gao et al. 2017's base-complex extraction, run by
// Xu et al. 2019's simplification tool) gives its base-complex on the line
// "B_V B_E B_F B_H C: <nodes> <edges> <patches> <components> <hexes>"; all four counts must be
// reproduced exactly. hex/huang2014_l1polycube/rod.vtk must give the dissertation's 122
// components.
#include "structure/extract_base_complex.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/mesh_io.hpp"
#include "structure/extract_singularity_graph.hpp"
#include "structure/extract_structure.hpp"
#include "structure_invariants.hpp"

namespace hxs {
namespace {

const std::string kFolder = std::string(HXS_SHARED_DATA_DIR) + "/hex/xu2019_weighted_ranking_simplified/";

struct ReferenceCase {
  std::string name;  // file stem
  int64_t nodes = -1, edges = -1, patches = -1, components = -1, hexes = -1;
};

std::vector<ReferenceCase> reference_cases() {
  std::vector<ReferenceCase> cases;
  DIR* dir = opendir(kFolder.c_str());
  if (!dir) return cases;
  while (dirent* entry = readdir(dir)) {
    const std::string file = entry->d_name;
    if (file.size() < 5 || file.substr(file.size() - 4) != ".txt") continue;
    ReferenceCase c;
    c.name = file.substr(0, file.size() - 4);
    std::ifstream in(kFolder + file);
    std::string line;
    while (std::getline(in, line)) {
      const std::string key = "B_V B_E B_F B_H C:";
      if (line.compare(0, key.size(), key) != 0) continue;
      std::istringstream values(line.substr(key.size()));
      values >> c.nodes >> c.edges >> c.patches >> c.components >> c.hexes;
    }
    cases.push_back(c);
  }
  closedir(dir);
  std::sort(cases.begin(), cases.end(), [](const ReferenceCase& a, const ReferenceCase& b) { return a.name < b.name; });
  return cases;
}

HexMesh read(const std::string& path) {
  ReadOptions options;
  options.accept_hex_as_cell_type_10 = true;
  return read_hex_mesh(path, options).mesh;
}

class PublishedCounts : public ::testing::TestWithParam<ReferenceCase> {};
// Without the shared data there is nothing to instantiate; FolderHasAllThirtyOneMeshes says so.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PublishedCounts);

TEST_P(PublishedCounts, MatchTheReferenceImplementation) {
  const ReferenceCase& want = GetParam();
  ASSERT_GE(want.components, 0) << want.name << ".txt has no B_V B_E B_F B_H line";
  const HexMesh mesh = read(kFolder + want.name + ".vtk");
  ASSERT_EQ(mesh.num_hexes(), want.hexes);
  const Structure s = extract_structure(mesh);
  const BaseComplex& bc = s.base_complex;
  EXPECT_EQ(bc.num_nodes(), want.nodes) << "B_V";
  EXPECT_EQ(bc.num_edges(), want.edges) << "B_E";
  EXPECT_EQ(bc.num_patches(), want.patches) << "B_F";
  EXPECT_EQ(bc.num_components(), want.components) << "B_H";
  for (const std::string& p : bc.problems) ADD_FAILURE() << p;
  testing::expect_structure_invariants(mesh, s);
}

INSTANTIATE_TEST_SUITE_P(Xu2019, PublishedCounts, ::testing::ValuesIn(reference_cases()),
                         [](const ::testing::TestParamInfo<ReferenceCase>& info) {
                           std::string n = info.param.name;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(PublishedCounts, FolderHasAllThirtyOneMeshes) { EXPECT_EQ(reference_cases().size(), 31u) << "shared data: " << HXS_SHARED_DATA_DIR; }

TEST(PublishedCounts, RodHas122Components) {
  const HexMesh mesh = read(std::string(HXS_SHARED_DATA_DIR) + "/hex/huang2014_l1polycube/rod.vtk");
  const Structure s = extract_structure(mesh);
  EXPECT_EQ(s.base_complex.num_components(), 122);
  for (const std::string& p : s.base_complex.problems) ADD_FAILURE() << p;
  testing::expect_structure_invariants(mesh, s);
}

}  // namespace
}  // namespace hxs
