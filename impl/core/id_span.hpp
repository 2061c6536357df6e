// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstddef>
#include <cstdint>

namespace hxs {

/// A read-only view of compactly stored (32-bit) indices that hands out typed 64-bit ids.
/// Valid until the owner (e.g. the HexTopology) is destroyed.
template <class Id>
class IdSpan {
 public:
  class iterator {
   public:
    explicit iterator(const int32_t* p) : p_(p) {}
    Id operator*() const { return Id(*p_); }
    iterator& operator++() { ++p_; return *this; }
    bool operator!=(const iterator& o) const { return p_ != o.p_; }
    bool operator==(const iterator& o) const { return p_ == o.p_; }

   private:
    const int32_t* p_;
  };
  IdSpan(const int32_t* begin, const int32_t* end) : begin_(begin), end_(end) {}
  size_t size() const { return static_cast<size_t>(end_ - begin_); }
  bool empty() const { return begin_ == end_; }
  Id operator[](size_t i) const { return Id(begin_[i]); }
  iterator begin() const { return iterator(begin_); }
  iterator end() const { return iterator(end_); }

 private:
  const int32_t* begin_;
  const int32_t* end_;
};

}  // namespace hxs
