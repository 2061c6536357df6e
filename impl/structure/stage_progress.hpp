// SPDX-License-Identifier: BSD-3-Clause
// A slice [begin, end] of an operation's progress, so that each step of the structure
// extraction reports its own 0..1 progress (and gives the callback its chance to cancel)
// without the overall fraction running backwards.
#pragma once
#include "core/progress.hpp"

namespace hxs {

class StageProgress {
 public:
  StageProgress(const Progress& progress, double begin, double end) : progress_(progress), begin_(begin), end_(end) {}
  /// The sub-slice [b, e] of this slice (b, e in 0..1).
  StageProgress slice(double b, double e) const {
    return StageProgress(progress_, begin_ + (end_ - begin_) * b, begin_ + (end_ - begin_) * e);
  }
  /// Throws Error(Cancelled) if the callback asks to cancel.
  void report(double fraction, const char* stage) const {
    progress_.report(begin_ + (end_ - begin_) * (fraction < 0 ? 0 : fraction > 1 ? 1 : fraction), stage);
  }

 private:
  const Progress& progress_;
  double begin_, end_;
};

}  // namespace hxs
