// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <functional>

namespace hxs {

/// A typed 64-bit id: a VertexId cannot be passed where a HexId is expected.
/// value() is the 0-based index; invalid() (-1) marks "none".
template <class Tag>
class StrongId {
 public:
  constexpr StrongId() = default;
  constexpr explicit StrongId(int64_t value) : value_(value) {}
  constexpr int64_t value() const { return value_; }
  constexpr bool valid() const { return value_ >= 0; }
  static constexpr StrongId invalid() { return StrongId(-1); }
  friend constexpr bool operator==(StrongId a, StrongId b) { return a.value_ == b.value_; }
  friend constexpr bool operator!=(StrongId a, StrongId b) { return a.value_ != b.value_; }
  friend constexpr bool operator<(StrongId a, StrongId b) { return a.value_ < b.value_; }

 private:
  int64_t value_ = -1;
};

struct VertexTag {};
struct EdgeTag {};
struct QuadTag {};
struct HexTag {};
struct ComponentTag {};

using VertexId = StrongId<VertexTag>;
using EdgeId = StrongId<EdgeTag>;
using QuadId = StrongId<QuadTag>;
using HexId = StrongId<HexTag>;
using ComponentId = StrongId<ComponentTag>;

}  // namespace hxs

template <class Tag>
struct std::hash<hxs::StrongId<Tag>> {
  size_t operator()(hxs::StrongId<Tag> id) const noexcept { return std::hash<int64_t>()(id.value()); }
};
