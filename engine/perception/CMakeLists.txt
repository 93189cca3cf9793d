# Robot-centric elevation map (seed §67.3; Fankhauser et al. 2014).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(terrace_perception STATIC elevation_map.cpp)
target_include_directories(terrace_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_perception PUBLIC terrace_core Eigen3::Eigen)

# Tests live in tests/perception but are declared here (the top-level CMakeLists
# is shared; only the add_subdirectory line for this folder was added there).
terrace_test(test_perception SOURCES ${PROJECT_SOURCE_DIR}/tests/perception/test_perception.cpp
             LIBS terrace_perception terrace_camera)
# Benchmark: built, not registered with ctest.
add_executable(bench_perception ${PROJECT_SOURCE_DIR}/tests/perception/bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE terrace_perception terrace_camera terrace_core)
