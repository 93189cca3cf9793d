// The PNG writer of `terrace export --format png`, built as a module that the
// command loads on demand: OpenCV's imgcodecs pulls in GDAL, TIFF, OpenEXR, ...
// (about 110 ms of dynamic loading), which every other terrace command should
// not pay for at start-up.
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <cstdint>

extern "C" int terrace_write_png(const char* path, const std::uint8_t* bgr, int width, int height, char* error, int error_size) {
  try {
    const cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(bgr));
    if (cv::imwrite(path, image)) return 0;
    std::snprintf(error, static_cast<std::size_t>(error_size), "cv::imwrite failed");
  } catch (const cv::Exception& e) {
    std::snprintf(error, static_cast<std::size_t>(error_size), "%s", e.what());
  }
  return 1;
}
