# terrace_minimize: a 1-minimal failing fault plan (ddmin, then windows and magnitudes).
add_library(terrace_minimize STATIC minimize.cpp)
target_include_directories(terrace_minimize PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_minimize PUBLIC terrace_trial)
