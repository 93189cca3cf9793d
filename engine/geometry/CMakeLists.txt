# Planar geometry shared by perception and the MPC: the map grid and convex
# foothold polygons (with the region growing that makes them).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(terrace_geometry STATIC grid.cpp convex_polygon.cpp map_frame.cpp)
target_include_directories(terrace_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_geometry PUBLIC Eigen3::Eigen)
terrace_test(test_geometry SOURCES ${PROJECT_SOURCE_DIR}/tests/geometry/test_geometry.cpp LIBS terrace_geometry)
