// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/zlib_inflate.hpp"

#include <zlib.h>

#include <algorithm>
#include <climits>

namespace hxs {
namespace {

// Ends the stream on every path out.
class InflateStream {
 public:
  InflateStream() { ok_ = inflateInit(&z_) == Z_OK; }
  InflateStream(const InflateStream&) = delete;
  InflateStream& operator=(const InflateStream&) = delete;
  ~InflateStream() {
    if (ok_) inflateEnd(&z_);
  }
  bool ok() const { return ok_; }
  z_stream& z() { return z_; }

 private:
  z_stream z_{};
  bool ok_ = false;
};

}  // namespace

std::string zlib_inflate(std::string_view in, size_t expected, std::string& out) {
  InflateStream stream;
  if (!stream.ok()) return "zlib could not start";
  z_stream& z = stream.z();
  const size_t start = out.size();
  size_t consumed = 0;
  constexpr size_t kStep = size_t(1) << 16;
  // Each pass hands zlib at most UINT_MAX input bytes and grows the output by at most kStep
  // (plus one spare byte to see a stream that would run past `expected`); it stops when the
  // stream ends or makes no progress, so it is bounded by the input and output sizes.
  for (;;) {
    const size_t produced = out.size() - start;
    const size_t room = std::min(kStep, expected - produced) + 1;
    out.resize(start + produced + room);
    z.next_out = reinterpret_cast<Bytef*>(&out[start + produced]);
    z.avail_out = static_cast<uInt>(room);
    const size_t chunk = std::min<size_t>(in.size() - consumed, UINT_MAX);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + consumed));
    z.avail_in = static_cast<uInt>(chunk);
    const int rc = inflate(&z, Z_NO_FLUSH);
    consumed += chunk - z.avail_in;
    const size_t now = produced + (room - z.avail_out);
    out.resize(start + now);
    if (now > expected) return "it expands to more than the " + std::to_string(expected) + " bytes its header declares";
    if (rc == Z_STREAM_END) {
      if (now != expected)
        return "it expands to " + std::to_string(now) + " bytes, not the " + std::to_string(expected) +
               " its header declares";
      if (consumed != in.size())
        return std::to_string(in.size() - consumed) + " bytes follow the end of its zlib stream";
      return "";
    }
    if (rc == Z_NEED_DICT) return "corrupt data: the stream needs a preset dictionary";
    if (rc == Z_DATA_ERROR) return std::string("corrupt data: ") + (z.msg ? z.msg : "invalid stream");
    if (rc == Z_MEM_ERROR) return "zlib ran out of memory";
    if (rc == Z_BUF_ERROR && consumed == in.size()) return "the zlib stream is truncated";
    if (rc != Z_OK && rc != Z_BUF_ERROR) return "zlib failed (code " + std::to_string(rc) + ")";
  }
}

}  // namespace hxs
