# Offscreen depth camera (OSMesa software rendering of the simulator's terrain).
# find_library: the build checks OSMesa is installed even though it loads it at run time.
find_library(OSMESA_LIB OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(terrace_camera STATIC osmesa.cpp terrain_mesh.cpp depth_camera.cpp camera_rig.cpp colour_view.cpp)
target_include_directories(terrace_camera PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(terrace_camera PRIVATE ${OSMESA_INCLUDE_DIR})
# libOSMesa is dlopen()ed by the first DepthCamera (see depth_camera.cpp), not linked.
target_link_libraries(terrace_camera PUBLIC terrace_sim terrace_core terrace_msgs terrace_scenario PRIVATE ${CMAKE_DL_LIBS})

# Tests live in tests/camera but are declared here (the top-level CMakeLists is
# shared; only the add_subdirectory line for this folder was added there).
terrace_test(test_camera SOURCES ${PROJECT_SOURCE_DIR}/tests/camera/test_camera.cpp LIBS terrace_camera)
# Benchmark: built, not registered with ctest.
add_executable(bench_camera ${PROJECT_SOURCE_DIR}/tests/camera/bench_camera.cpp)
target_link_libraries(bench_camera PRIVATE terrace_camera)
