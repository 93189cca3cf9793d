# The MCAP library (logs/mcap) is added by the top-level CMakeLists.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
get_directory_property(_opts COMPILE_OPTIONS)
string(REPLACE ";" " " _opts "${_opts}")
set(TERRACE_EFFECTIVE_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} ${_opts}")
string(STRIP "${TERRACE_EFFECTIVE_FLAGS}" TERRACE_EFFECTIVE_FLAGS)
configure_file(build_info.hpp.in ${PROJECT_BINARY_DIR}/logs/build_info.hpp @ONLY)
add_custom_target(terrace_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/logs/git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/logs/git_commit.hpp
  COMMENT "" VERBATIM)

find_package(OpenCV REQUIRED COMPONENTS core)
add_library(terrace_logs STATIC fingerprint.cpp hash_chain.cpp chain_audit.cpp recorder.cpp log_file.cpp log_scenario.cpp signature.cpp log_seek.cpp compare.cpp manifest.cpp grid_layer.cpp)
add_dependencies(terrace_logs terrace_git_commit)
target_include_directories(terrace_logs PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
  PRIVATE ${OpenCV_INCLUDE_DIRS} /usr/include/eigen3)
target_link_libraries(terrace_logs PUBLIC terrace_core terrace_mcap PkgConfig::XXHASH PkgConfig::ZSTD PRIVATE PkgConfig::SODIUM opencv_core yaml-cpp terrace_scenario)
