#pragma once
// Internal to engine/perception: the one place that configures OpenCV.
#include <mutex>
#include <opencv2/core.hpp>

namespace terrace {

// Single-threaded OpenCV for bit-reproducible results, set once per process
// before the first OpenCV call of any perception function (see terrain_analysis.hpp).
inline void ensureOpenCvSingleThreaded() {
  static std::once_flag once;
  std::call_once(once, [] { cv::setNumThreads(0); });
}

}  // namespace terrace
