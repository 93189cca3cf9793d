#pragma once
// Shared by the camera and perception tests: the scenes (tests/camera/scenes.hpp),
// archive round trips and bitwise comparison.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/archive.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/camera/scenes.hpp"

namespace terrace::fixtures {

// b takes a's snapshot state, and the archive is consumed exactly.
template <class T>
void archiveRoundTrip(const T& a, T& b) {
  ArchiveWriter w;
  w(a);
  ArchiveReader rd(w.bytes());
  rd(b);
  EXPECT_TRUE(rd.atEnd());
}

template <class T>
bool bitIdentical(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace terrace::fixtures
