// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target of the C ABI on arbitrary arrays: hxs_mesh_create with counts, ids and
// coordinates taken from the input (out-of-range and negative ids, repeated vertices, NaN,
// Inf, huge and tiny values, negative counts), then validation, quality and structure on
// whatever is accepted. Every call must return a status other than HXS_ERROR_INTERNAL and
// leave no sanitizer report.
#include <hexstruct/hexstruct.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// Reads the input front to back; past its end every value is 0.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double real() {
    const uint8_t mode = byte();
    if (mode < 200) return static_cast<double>(static_cast<int8_t>(byte())) / 4.0;  // a lattice, often valid
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double d;
    std::memcpy(&d, &bits, 8);
    return d;  // anything: NaN, Inf, denormals, 1e300
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t at_ = 0;
};

void check(hxs_status status, const char* call) {
  if (status == HXS_ERROR_INTERNAL) {
    std::fprintf(stderr, "%s returned HXS_ERROR_INTERNAL: %s\n", call, hxs_last_error());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  const uint8_t flags = in.byte();
  const hxs_id nv = in.byte() % 65;
  const hxs_id nh = in.byte() % 17;
  std::vector<double> xyz(static_cast<size_t>(3 * nv) + 1);
  for (hxs_id i = 0; i < 3 * nv; ++i) xyz[static_cast<size_t>(i)] = in.real();
  std::vector<hxs_id> hexes(static_cast<size_t>(8 * nh) + 1);
  for (hxs_id i = 0; i < 8 * nh; ++i) {
    const uint8_t b = in.byte();
    hexes[static_cast<size_t>(i)] = b == 255 ? -1 : b == 254 ? INT64_MAX : static_cast<hxs_id>(b % (nv + 2));
  }
  // The counts may lie about the arrays only downwards or be negative: the C ABI cannot
  // know a buffer's real size.
  const hxs_id pass_nv = (flags & 1) ? -nv - 1 : nv;
  const hxs_id pass_nh = (flags & 2) ? -nh - 1 : nh;
  hxs_mesh_t* mesh = nullptr;
  const hxs_status created =
      hxs_mesh_create((flags & 4) ? nullptr : xyz.data(), pass_nv, (flags & 8) ? nullptr : hexes.data(), pass_nh, &mesh);
  check(created, "hxs_mesh_create");
  if (created != HXS_OK) return 0;
  hxs_validation_report v;
  hxs_validation_report_init(&v);
  check(hxs_mesh_validate(mesh, &v), "hxs_mesh_validate");
  hxs_quality_options q;
  hxs_quality_options_init(&q);
  q.threads = 1;
  hxs_quality_report r;
  hxs_quality_report_init(&r);
  check(hxs_quality_evaluate(mesh, &q, &r), "hxs_quality_evaluate");
  hxs_structure_t* structure = nullptr;
  check(hxs_structure_extract(mesh, nullptr, &structure), "hxs_structure_extract");
  hxs_structure_destroy(structure);
  hxs_mesh_destroy(mesh);
  return 0;
}
