# terrace_calibrate: latency models from the measured compute in logs' profile records.
add_library(terrace_calibrate STATIC calibrate.cpp)
target_include_directories(terrace_calibrate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_calibrate PUBLIC terrace_logs terrace_core)
