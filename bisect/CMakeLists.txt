# terrace_bisect: the first commit whose log of a scenario differs (git worktrees, the project's build).
add_library(terrace_bisect STATIC commit_build.cpp bisect.cpp)
target_include_directories(terrace_bisect PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_bisect PUBLIC terrace_logs terrace_process PRIVATE PkgConfig::XXHASH)
