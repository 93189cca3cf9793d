#pragma once
// The frame of every report: one HTML document with its style and script
// inline, nothing fetched from anywhere (readable offline, attachable).
#include <string>

namespace terrace {

std::string reportPage(const std::string& title, const std::string& body);

}  // namespace terrace
