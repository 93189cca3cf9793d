# terrace_report: self-contained HTML reports of a log or a campaign folder
# (inline SVG plots, PNG images encoded with zlib, OSMesa views of the robot).
find_package(ZLIB REQUIRED)
add_library(terrace_report STATIC png.cpp svg.cpp page.cpp log_report.cpp campaign_report.cpp)
target_include_directories(terrace_report PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(terrace_report PRIVATE /usr/include/eigen3)
target_link_libraries(terrace_report PUBLIC terrace_campaign terrace_check terrace_logs terrace_run PRIVATE terrace_camera terrace_robot ZLIB::ZLIB)
