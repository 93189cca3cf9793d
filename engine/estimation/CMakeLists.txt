# terrace_estimation: the base state estimator (engine/estimation/state_estimator.hpp).
add_library(terrace_estimation STATIC state_estimator.cpp)
target_include_directories(terrace_estimation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_estimation PUBLIC terrace_core terrace_robot)

# Closed-loop accuracy, snapshot and robustness tests against the simulator.
terrace_test(test_estimation SOURCES ${PROJECT_SOURCE_DIR}/tests/estimation/test_estimation.cpp
             LIBS terrace_estimation terrace_harness)
# Per-step cost; built, not registered with ctest (it measures wall time).
add_executable(bench_estimation ${PROJECT_SOURCE_DIR}/tests/estimation/bench_estimation.cpp)
target_link_libraries(bench_estimation PRIVATE terrace_estimation terrace_harness)
target_compile_definitions(bench_estimation PRIVATE TERRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
