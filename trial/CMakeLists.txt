# terrace_trial: one run of a case in a child process, judged (the unit of minimize and margin).
add_library(terrace_trial STATIC trial.cpp)
target_include_directories(terrace_trial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_trial PUBLIC terrace_run terrace_check terrace_process)
