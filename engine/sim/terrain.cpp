#include "engine/sim/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terrace {
namespace {
constexpr double kRampThickness = 1.0;
double deg(double d) { return d * M_PI / 180.0; }
}  // namespace

TerrainModel::TerrainModel(const Terrain& terrain) {
  for (const TerrainFeature& f : terrain.features) {
    TerrainPrimitive p;
    p.type = f.type;
    p.feature = &f;
    switch (f.type) {
      case TerrainFeature::Type::Plane:
        p.plane_height = f.height;
        break;
      case TerrainFeature::Type::Box:
        p.pose.translation() = Eigen::Vector3d(f.center[0], f.center[1], f.center[2]);
        p.pose.linear() = Eigen::AngleAxisd(deg(f.yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        p.size = Eigen::Vector3d(f.size[0], f.size[1], f.size[2]);
        break;
      case TerrainFeature::Type::Ramp: {
        // A slab whose top face passes through `origin`, rising along direction_deg.
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(deg(f.direction_deg), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(-deg(f.slope_deg), Eigen::Vector3d::UnitY()))
                                      .toRotationMatrix();
        p.pose.linear() = R;
        p.pose.translation() = Eigen::Vector3d(f.origin[0], f.origin[1], f.origin[2]) - R.col(2) * (0.5 * kRampThickness);
        p.size = Eigen::Vector3d(f.length, f.width, kRampThickness);
        break;
      }
      case TerrainFeature::Type::Heightfield:
        break;
    }
    prims_.push_back(p);
  }
}

double TerrainModel::heightAt(double x, double y) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const TerrainPrimitive& p : prims_) {
    switch (p.type) {
      case TerrainFeature::Type::Plane:
        best = std::max(best, p.plane_height);
        break;
      case TerrainFeature::Type::Box:
      case TerrainFeature::Type::Ramp: {
        // Intersect the vertical line through (x, y) with the top face.
        const Eigen::Matrix3d R = p.pose.linear();
        const Eigen::Vector3d n = R.col(2);
        if (n.z() < 1e-6) break;
        const Eigen::Vector3d top = p.pose.translation() + n * (0.5 * p.size.z());
        const double z = top.z() - (n.x() * (x - top.x()) + n.y() * (y - top.y())) / n.z();
        const Eigen::Vector3d local = R.transpose() * (Eigen::Vector3d(x, y, z) - top);
        if (std::fabs(local.x()) <= 0.5 * p.size.x() && std::fabs(local.y()) <= 0.5 * p.size.y()) best = std::max(best, z);
        break;
      }
      case TerrainFeature::Type::Heightfield: {
        const TerrainFeature& f = *p.feature;
        const double u = (x - f.hf_origin[0]) / f.resolution, v = (y - f.hf_origin[1]) / f.resolution;
        if (u < 0 || v < 0 || u > f.cols - 1 || v > f.rows - 1) break;
        const int c = std::min(static_cast<int>(u), f.cols - 2), r = std::min(static_cast<int>(v), f.rows - 2);
        const double a = u - c, b = v - r;
        const auto H = [&](int rr, int cc) { return f.heights[static_cast<std::size_t>(rr) * f.cols + cc]; };
        best = std::max(best, (1 - a) * (1 - b) * H(r, c) + a * (1 - b) * H(r, c + 1) + (1 - a) * b * H(r + 1, c) +
                                  a * b * H(r + 1, c + 1));
        break;
      }
    }
  }
  return best;
}

}  // namespace terrace
