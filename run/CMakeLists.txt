# terrace_run: a run as a function (run.hpp) and the JSON the harness writes.
add_library(terrace_run STATIC run.cpp json.cpp)
target_include_directories(terrace_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_run PUBLIC terrace_replay PRIVATE yaml-cpp)
