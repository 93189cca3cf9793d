# terrace_process: child processes with their own group, a deadline and interrupt handling.
add_library(terrace_process STATIC child_process.cpp)
target_include_directories(terrace_process PUBLIC ${PROJECT_SOURCE_DIR})
