add_library(terrace_replay STATIC replay.cpp snapshot.cpp verify.cpp)
target_include_directories(terrace_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_replay PUBLIC terrace_harness terrace_logs)
