find_package(Eigen3 REQUIRED NO_MODULE)
add_library(terrace_core STATIC rng.cpp bus.cpp engine.cpp profiler.cpp)
target_include_directories(terrace_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_core PUBLIC terrace_msgs Eigen3::Eigen)
