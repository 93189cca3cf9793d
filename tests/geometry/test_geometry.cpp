// Convex polygons and region growing (engine/geometry): half-planes, projection, and polygons grown
// inside free-space tests with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/geometry/convex_polygon.hpp"

using namespace terrace;

namespace {

bool strictlyConvex(const ConvexPolygon& p) {
  const std::size_t m = p.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d a = p.vertices[i], b = p.vertices[(i + 1) % m], c = p.vertices[(i + 2) % m];
    if (!((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x() > 0.0)) return false;
  }
  return true;
}

}  // namespace

TEST(ConvexPolygon, HalfPlanesProjectionAndArea) {
  const ConvexPolygon sq = ConvexPolygon::fromVertices({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  EXPECT_DOUBLE_EQ(sq.area(), 2.0);
  EXPECT_TRUE(sq.contains({1.0, 0.5}));
  EXPECT_TRUE(sq.contains({2.0, 1.0}));  // the boundary is inside
  EXPECT_FALSE(sq.contains({2.1, 0.5}));
  // Row values are distances to the edge lines.
  const Eigen::VectorXd d = sq.A * Eigen::Vector2d(0.5, 0.25) + sq.b;
  EXPECT_NEAR(d.minCoeff(), 0.25, 1e-15);
  EXPECT_TRUE(sq.project({3.0, 2.0}).isApprox(Eigen::Vector2d(2.0, 1.0)));
  EXPECT_TRUE(sq.project({1.0, -5.0}).isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_EQ(sq.project({1.0, 0.5}), Eigen::Vector2d(1.0, 0.5));
  EXPECT_LT(signedArea({{0, 0}, {0, 1}, {1, 0}}), 0.0);  // clockwise
}

TEST(ConvexRegionGrowing, FillsARectangleAndADisc) {
  // Free: the rectangle [0, 1] x [0, 0.4]. The 16-gon grows from its centre until its edges touch.
  const auto in_rect = [](const Eigen::Vector2d& p) { return p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 0.4; };
  const ConvexPolygon r = growConvexRegion({0.5, 0.2}, 0.05, in_rect, {});
  EXPECT_EQ(r.vertices.size(), 16u);
  EXPECT_TRUE(strictlyConvex(r));
  for (const Eigen::Vector2d& v : r.vertices) EXPECT_TRUE(in_rect(v)) << v.transpose();
  std::printf("[ growing ] rectangle 1 x 0.4 m: %.0f%% covered\n", 100 * r.area() / 0.4);
  EXPECT_GT(r.area(), 0.75 * 0.4);
  // Free: a disc of radius 0.3; the polygon approaches the inscribed 16-gon (area 3.06 r²).
  const auto in_disc = [](const Eigen::Vector2d& p) { return p.norm() <= 0.3; };
  const ConvexPolygon d = growConvexRegion({0.05, 0.0}, 0.02, in_disc, {});
  EXPECT_TRUE(strictlyConvex(d));
  for (const Eigen::Vector2d& v : d.vertices) EXPECT_LE(v.norm(), 0.3 + 1e-12);
  EXPECT_GT(d.area(), 0.85 * M_PI * 0.09);
  // Deterministic: the same call gives the same vertices.
  const ConvexPolygon again = growConvexRegion({0.05, 0.0}, 0.02, in_disc, {});
  ASSERT_EQ(again.vertices.size(), d.vertices.size());
  for (std::size_t i = 0; i < d.vertices.size(); ++i) EXPECT_EQ(again.vertices[i], d.vertices[i]);
}

TEST(ConvexRegionGrowing, AvoidsObstaclePointsAndStopsWhenBlocked) {
  // A free square with a one-point hole to the right of the seed: the polygon stops short of it.
  const auto in_sq = [](const Eigen::Vector2d& p) { return p.cwiseAbs().maxCoeff() <= 1.0; };
  const Eigen::Vector2d hole(0.5, 0.0);
  const ConvexPolygon p = growConvexRegion({0.0, 0.0}, 0.1, in_sq, {hole});
  EXPECT_TRUE(strictlyConvex(p));
  EXPECT_FALSE(p.contains(hole));
  EXPECT_TRUE(p.contains({-0.5, 0.0}));
  // The start polygon not free: returned as it is, not grown.
  const auto tiny = [](const Eigen::Vector2d& q) { return q.norm() <= 0.05; };
  const ConvexPolygon blocked = growConvexRegion({0.0, 0.0}, 0.1, tiny, {});
  EXPECT_NEAR(blocked.area(), 0.5 * 16 * 0.01 * std::sin(2 * M_PI / 16), 1e-12);
}
