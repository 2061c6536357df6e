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

 private:
  Callback callback_;
};

}  // namespace hxs
