// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/check_netcdf_classic_header.hpp"

#include <cstdint>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

class HeaderReader {
 public:
  HeaderReader(const std::string& file, std::string_view bytes) : file_(file), bytes_(bytes) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(ErrorCode::Format, file_ + ": NetCDF header byte " + std::to_string(at_) + ": " + problem);
  }
  uint64_t left() const { return bytes_.size() - at_; }
  uint64_t word(int width) {
    if (left() < static_cast<uint64_t>(width)) fail("the header is truncated");
    uint64_t v = 0;
    for (int i = 0; i < width; ++i) v = (v << 8) | static_cast<unsigned char>(bytes_[at_++]);
    return v;
  }
  void skip(uint64_t n, const char* what) {
    if (n > left()) fail(std::string(what) + " of " + std::to_string(n) + " bytes runs past the end of the file");
    at_ += static_cast<size_t>(n);
  }
  // A count of items of at least `min_bytes` each, which must fit in what is left.
  uint64_t count(int width, uint64_t min_bytes, const char* what) {
    const uint64_t n = word(width);
    if (n > left() / min_bytes) fail(std::string(what) + " count " + std::to_string(n) + " cannot fit in the file");
    return n;
  }
  void name(int width) {
    const uint64_t n = word(width);
    skip((n + 3) / 4 * 4 < n ? UINT64_MAX : (n + 3) / 4 * 4, "a name");
  }
  size_t at() const { return at_; }

 private:
  const std::string& file_;
  std::string_view bytes_;
  size_t at_ = 0;
};

uint64_t type_size(uint64_t type) {
  switch (type) {
    case 1: case 2: case 7: return 1;    // byte, char, ubyte
    case 3: case 8: return 2;            // short, ushort
    case 4: case 5: case 9: return 4;    // int, float, uint
    case 6: case 10: case 11: return 8;  // double, int64, uint64
    default: return 0;
  }
}

void attributes(HeaderReader& r, int width) {
  const uint64_t tag = r.word(4);
  const uint64_t n = r.count(width, 12, "attribute");
  if (tag == 0 && n == 0) return;
  if (tag != 0x0C) r.fail("expected an attribute list");
  for (uint64_t i = 0; i < n; ++i) {
    r.name(width);
    const uint64_t size = type_size(r.word(4));
    if (size == 0) r.fail("unknown attribute type");
    const uint64_t values = r.word(width);
    if (values > r.left() / size) r.fail("attribute values cannot fit in the file");
    r.skip((values * size + 3) / 4 * 4, "attribute values");
  }
}

}  // namespace

void check_netcdf_classic_header(const std::string& file, std::string_view bytes) {
  HeaderReader r(file, bytes);
  if (bytes.size() < 4 || bytes.substr(0, 3) != "CDF") r.fail("not a classic NetCDF file");
  r.skip(3, "the magic");
  const uint64_t version = r.word(1);
  if (version != 1 && version != 2 && version != 5) r.fail("unknown NetCDF version " + std::to_string(version));
  const int width = version == 5 ? 8 : 4;          // counts and lengths
  const int offset_width = version == 1 ? 4 : 8;  // variable offsets
  r.word(width);  // the record count
  // Dimensions.
  const uint64_t dim_tag = r.word(4);
  const uint64_t num_dims = r.count(width, 8, "dimension");
  if (!(dim_tag == 0 && num_dims == 0) && dim_tag != 0x0A) r.fail("expected a dimension list");
  std::vector<uint64_t> dims;
  dims.reserve(static_cast<size_t>(num_dims));
  for (uint64_t d = 0; d < num_dims; ++d) {
    r.name(width);
    dims.push_back(r.word(width));
  }
  attributes(r, width);
  // Variables: each one's data must lie inside the file.
  const uint64_t var_tag = r.word(4);
  const uint64_t num_vars = r.count(width, 16, "variable");
  if (!(var_tag == 0 && num_vars == 0) && var_tag != 0x0B) r.fail("expected a variable list");
  for (uint64_t v = 0; v < num_vars; ++v) {
    r.name(width);
    const uint64_t rank = r.count(width, 4, "dimension id");
    double extent = 1;  // values of one record (or of the whole variable)
    bool record = false;
    for (uint64_t k = 0; k < rank; ++k) {
      const uint64_t id = r.word(width);
      if (id >= dims.size()) r.fail("variable " + std::to_string(v) + " uses dimension " + std::to_string(id) + " of " +
                                    std::to_string(dims.size()));
      if (dims[static_cast<size_t>(id)] == 0 && k == 0)
        record = true;
      else
        extent *= static_cast<double>(dims[static_cast<size_t>(id)]);
    }
    attributes(r, width);
    const uint64_t size = type_size(r.word(4));
    if (size == 0) r.fail("variable " + std::to_string(v) + " has an unknown type");
    r.word(width);  // vsize: redundant, and wrong by design for variables over 4 GiB
    const uint64_t begin = r.word(offset_width);
    // Fixed-size variables must lie inside the file; record variables must start inside it
    // (a writer may not have written every record yet; libnetcdf reads those as fill values).
    const double end = static_cast<double>(begin) + (record ? 0.0 : extent * static_cast<double>(size));
    if (end > static_cast<double>(bytes.size()) + 4.0)
      r.fail("variable " + std::to_string(v) + " declares data beyond the end of the file");
  }
}

}  // namespace hxs
