# Robot-centric elevation map (seed §67.3; Fankhauser et al. 2014).
# Terrain analysis: steppability layers, plane segmentation with foothold
# polygons, signed distance field (seed §67.3–67.5), and the pipeline that runs
# them once per update into an immutable snapshot.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Ceres REQUIRED)  # robust plane fits (PlaneConfig::robust_scale)
add_library(terrace_perception STATIC elevation_map.cpp terrain_analysis.cpp plane_segmentation.cpp
            perception_pipeline.cpp)
target_include_directories(terrace_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(terrace_perception PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(terrace_perception PUBLIC terrace_core terrace_geometry Eigen3::Eigen ${OpenCV_LIBS} PRIVATE Ceres::ceres)

# Tests live in tests/perception but are declared here (the top-level CMakeLists
# is shared; only the add_subdirectory line for this folder was added there).
foreach(t test_perception test_terrain_analysis test_plane_segmentation test_perception_pipeline)
  terrace_test(${t} SOURCES ${PROJECT_SOURCE_DIR}/tests/perception/${t}.cpp LIBS terrace_perception terrace_camera)
endforeach()
# Benchmark: built, not registered with ctest.
add_executable(bench_perception ${PROJECT_SOURCE_DIR}/tests/perception/bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE terrace_perception terrace_camera terrace_core)
