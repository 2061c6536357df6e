// SPDX-License-Identifier: BSD-3-Clause
#include "study/write_perturbed_dataset.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/read_file_bytes.hpp"

namespace hxs {
namespace {

// Little-endian bytes of a 64-bit value, whatever the host's order.
void put_le(std::string& out, uint64_t v) {
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
}
uint64_t get_le(const unsigned char* p) {
  uint64_t v = 0;
  for (int b = 7; b >= 0; --b) v = (v << 8) | p[b];
  return v;
}

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::Format, path + ": not a hexstruct dataset: " + what);
}

}  // namespace

void write_perturbed_dataset(const std::string& path, const PerturbedDataset& d) {
  AtomicFileWriter w(path);
  std::string head = "hexstruct-dataset 1\nvertices " + std::to_string(d.num_vertices) + "\nhexes " +
                     std::to_string(d.num_hexes()) + "\nsamples " + std::to_string(d.num_samples()) + "\n";
  for (const DatasetSample& s : d.samples)
    head += std::to_string(static_cast<int>(s.level)) + " " + std::to_string(s.statistic) + " " + std::to_string(s.sub_range) +
            " " + std::to_string(s.parent) + "\n";
  head += "binary\n";
  w.write(head);
  std::string chunk;
  chunk.reserve(1 << 20);
  for (int64_t id : d.hexes) put_le(chunk, static_cast<uint64_t>(id));
  w.write(chunk);
  chunk.clear();
  for (double x : d.coordinates) {
    uint64_t bits;
    std::memcpy(&bits, &x, 8);
    put_le(chunk, bits);
    if (chunk.size() >= (1 << 20)) w.write(chunk), chunk.clear();
  }
  w.write(chunk);
  w.commit();
}

PerturbedDataset read_perturbed_dataset(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  const size_t body = bytes.find("\nbinary\n");
  if (bytes.rfind("hexstruct-dataset 1\n", 0) != 0 || body == std::string::npos) bad(path, "no header");
  std::istringstream in(bytes.substr(0, body));
  std::string word;
  int64_t v = -1, h = -1, s = -1;
  in >> word >> word;  // magic, version
  in >> word >> v;
  if (word != "vertices") bad(path, "no vertex count");
  in >> word >> h;
  if (word != "hexes") bad(path, "no hex count");
  in >> word >> s;
  if (word != "samples" || !in || v < 0 || h < 0 || s < 0) bad(path, "bad counts");
  PerturbedDataset d;
  d.num_vertices = v;
  const size_t first = body + 8;
  const unsigned long long want = (8ull * static_cast<unsigned long long>(h)) * 8ull +
                                  static_cast<unsigned long long>(s) * 3ull * static_cast<unsigned long long>(v) * 8ull;
  if (bytes.size() - first != want)
    bad(path, "body of " + std::to_string(bytes.size() - first) + " bytes, the header announces " + std::to_string(want));
  for (int64_t i = 0; i < s; ++i) {
    int level = 0;
    DatasetSample sample;
    in >> level >> sample.statistic >> sample.sub_range >> sample.parent;
    if (!in || (level != 1 && level != 2)) bad(path, "sample line " + std::to_string(i) + " is malformed");
    sample.level = static_cast<SampleLevel>(level);
    d.samples.push_back(sample);
  }
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + first;
  d.hexes.resize(static_cast<size_t>(8 * h));
  for (int64_t& id : d.hexes) {
    id = static_cast<int64_t>(get_le(p));
    p += 8;
    if (id < 0 || id >= v) bad(path, "vertex id " + std::to_string(id) + " of " + std::to_string(v));
  }
  d.coordinates.resize(static_cast<size_t>(s * 3 * v));
  for (double& x : d.coordinates) {
    const uint64_t bits = get_le(p);
    std::memcpy(&x, &bits, 8);
    p += 8;
    if (!std::isfinite(x)) bad(path, "a coordinate is not finite");
  }
  return d;
}

}  // namespace hxs
