// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <functional>
#include <string>

#include "core/error.hpp"

namespace hxs {

/// Progress reporting for long operations. The callback gets a fraction in [0,1] and a stage
/// name and returns true to cancel; report() then throws Error(Cancelled), so no partial
/// result escapes. An empty Progress reports nothing and never cancels.
class Progress {
 public:
  using Callback = std::function<bool(double fraction, const char* stage)>;
  Progress() = default;
  explicit Progress(Callback callback) : callback_(std::move(callback)) {}

  void report(double fraction, const char* stage) const {
    if (callback_ && callback_(fraction, stage))
      throw Error(ErrorCode::Cancelled, std::string("cancelled by the progress callback during ") + stage);
  }

  /// The slice [begin, end] of this progress, for one step of a longer operation: fraction f
  /// (clamped to [0,1]) of the step reports begin + f * (end - begin), so the overall fraction
  /// never runs backwards. The slice keeps its own copy of the callback; slices of slices
  /// compose. The one progress-slicing helper of impl/.
  Progress slice(double begin, double end) const {
    if (!callback_) return Progress();
    return Progress([callback = callback_, begin, end](double fraction, const char* stage) {
      const double f = fraction < 0 ? 0 : fraction > 1 ? 1 : fraction;
      return callback(begin + (end - begin) * f, stage);
    });
  }

 private:
  Callback callback_;
};

}  // namespace hxs
