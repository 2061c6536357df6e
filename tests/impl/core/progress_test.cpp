// SPDX-License-Identifier: BSD-3-Clause
#include "core/progress.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hxs {
namespace {

TEST(Progress, SlicesMapTheirFractionIntoTheirRangeAndCompose) {
  std::vector<double> seen;
  const Progress whole([&](double f, const char*) {
    seen.push_back(f);
    return false;
  });
  const Progress step = whole.slice(0.2, 0.6);
  step.report(0.0, "a");
  step.report(0.5, "a");
  step.report(1.0, "a");
  step.report(2.0, "a");   // clamped to the slice's end
  step.report(-1.0, "a");  // clamped to its start
  step.slice(0.5, 1.0).report(0.5, "b");
  ASSERT_EQ(seen.size(), 6u);
  const double want[] = {0.2, 0.4, 0.6, 0.6, 0.2, 0.5};
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(seen[i], want[i], 1e-15) << i;
}

TEST(Progress, ASliceCancelsLikeItsWholeAndOutlivesIt) {
  Progress step;
  {
    const Progress whole([](double f, const char*) { return f > 0.5; });
    step = whole.slice(0.0, 0.5);
  }
  EXPECT_NO_THROW(step.report(1.0, "first half"));  // 0.5: not above
  const Progress late = Progress([](double f, const char*) { return f > 0.5; }).slice(0.5, 1.0);
  try {
    late.report(0.5, "second half");
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
    EXPECT_NE(std::string(e.what()).find("second half"), std::string::npos);
  }
  EXPECT_NO_THROW(Progress().slice(0, 1).report(0.5, "nothing"));
}

}  // namespace
}  // namespace hxs
