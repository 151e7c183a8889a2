// PointGrid against a brute-force search: the same neighbours, the (dx, dy) it reports, and the
// strict / non-strict treatment of a point at exactly the radius.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "tbc/core/point_grid.hpp"

namespace {

TEST(PointGrid, FindsExactlyThePointsWithinTheRadius) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-3.0, 5.0), uy(1.0, 2.5);
  std::vector<double> x(2000), y(2000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = ux(rng), y[i] = uy(rng);
  for (double r : {0.05, 0.3, 1.2}) {
    const tbc::PointGrid grid(x.data(), y.data(), x.size(), r);
    for (std::size_t i = 0; i < x.size(); i += 37) {
      std::set<std::size_t> want, got;
      for (std::size_t j = 0; j < x.size(); ++j) {
        const double dx = x[j] - x[i], dy = y[j] - y[i];
        if (dx * dx + dy * dy < r * r) want.insert(j);
      }
      grid.for_each_within(x[i], y[i], r, true, [&](std::size_t j, double dx, double dy) {
        EXPECT_EQ(dx, x[j] - x[i]);
        EXPECT_EQ(dy, y[j] - y[i]);
        EXPECT_TRUE(got.insert(j).second) << "point " << j << " visited twice";
      });
      EXPECT_EQ(got, want) << "r = " << r << ", point " << i;
      EXPECT_TRUE(got.count(i)) << "a point is its own neighbour";
    }
  }
}

TEST(PointGrid, StrictLeavesOutThePointAtTheRadius) {
  const std::vector<double> x = {0.0, 0.5, 2.0}, y = {0.0, 0.0, 0.0};
  const tbc::PointGrid grid(x.data(), y.data(), x.size(), 0.5);
  std::set<std::size_t> strict, closed;
  grid.for_each_within(0.0, 0.0, 0.5, true, [&](std::size_t j, double, double) { strict.insert(j); });
  grid.for_each_within(0.0, 0.0, 0.5, false, [&](std::size_t j, double, double) { closed.insert(j); });
  EXPECT_EQ(strict, (std::set<std::size_t>{0}));
  EXPECT_EQ(closed, (std::set<std::size_t>{0, 1}));
  EXPECT_EQ(tbc::PointGrid::cells_for(x.data(), y.data(), x.size(), 0.5), 5.0);
  // a query point outside the points' box is clamped to the edge cells, not out of range
  std::set<std::size_t> outside;
  grid.for_each_within(2.3, 0.1, 0.5, true, [&](std::size_t j, double, double) { outside.insert(j); });
  EXPECT_EQ(outside, (std::set<std::size_t>{2}));
}

TEST(PointGrid, EmptySetVisitsNothing) {
  const tbc::PointGrid grid(nullptr, nullptr, 0, 1.0);
  int calls = 0;
  grid.for_each_within(0, 0, 1.0, false, [&](std::size_t, double, double) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
