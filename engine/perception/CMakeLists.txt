# Robot-centric elevation map (seed §67.3; Fankhauser et al. 2014).
# Terrain analysis: steppability layers + signed distance field (seed §67.3 step 1, §67.4).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(terrace_perception STATIC elevation_map.cpp terrain_analysis.cpp)
target_include_directories(terrace_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(terrace_perception PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(terrace_perception PUBLIC terrace_core Eigen3::Eigen ${OpenCV_LIBS})

# Tests live in tests/perception but are declared here (the top-level CMakeLists
# is shared; only the add_subdirectory line for this folder was added there).
terrace_test(test_perception SOURCES ${PROJECT_SOURCE_DIR}/tests/perception/test_perception.cpp
             LIBS terrace_perception terrace_camera)
terrace_test(test_terrain_analysis SOURCES ${PROJECT_SOURCE_DIR}/tests/perception/test_terrain_analysis.cpp
             LIBS terrace_perception terrace_camera)
# Benchmark: built, not registered with ctest.
add_executable(bench_perception ${PROJECT_SOURCE_DIR}/tests/perception/bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE terrace_perception terrace_camera terrace_core)
