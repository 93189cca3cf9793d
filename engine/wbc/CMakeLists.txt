# terrace_wbc: whole-body controller (weighted QP over v̇ and contact forces, 400 Hz).
add_library(terrace_wbc STATIC whole_body_controller.cpp)
target_include_directories(terrace_wbc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_wbc PUBLIC terrace_dynamics terrace_qp)

# The closed-loop tests run the controller against the ODE world (terrace_sim).
terrace_test(test_wbc GCC_ONLY SOURCES ${PROJECT_SOURCE_DIR}/tests/wbc/test_wbc.cpp LIBS terrace_wbc terrace_sim)

# Timing of compute() (benchmark, not a test): build/release/bench_wbc
add_executable(bench_wbc ${PROJECT_SOURCE_DIR}/tests/wbc/bench_wbc.cpp)
target_link_libraries(bench_wbc PRIVATE terrace_wbc terrace_core)
target_compile_definitions(bench_wbc PRIVATE TERRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
