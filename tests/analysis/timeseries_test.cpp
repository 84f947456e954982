#include "analysis/timeseries.hpp"

#include <gtest/gtest.h>

#include "core/initial.hpp"

namespace boidloop {
namespace {

TEST(TimeSeries, RecordsStepTimeObservablesAndModes) {
  Params p;
  TimeSeries ts;
  State s = initial_state(p);
  s.step = 40;
  ts.record(s, p.dt);
  ASSERT_EQ(ts.samples().size(), 1u);
  EXPECT_EQ(ts.samples()[0].step, 40);
  EXPECT_DOUBLE_EQ(ts.samples()[0].t, 0.2);
  EXPECT_EQ(ts.samples()[0].modes.m_max(), 40);
}

}  // namespace
}  // namespace boidloop
