# terrace_dynamics: floating-base rigid-body dynamics (CRBA, RNEA) of the robot model.
add_library(terrace_dynamics STATIC rigid_body.cpp)
target_include_directories(terrace_dynamics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_dynamics PUBLIC terrace_robot)

terrace_test(test_dynamics GCC_ONLY SOURCES ${PROJECT_SOURCE_DIR}/tests/dynamics/test_dynamics.cpp LIBS terrace_dynamics terrace_core)

# Timing of massMatrix + nonlinearEffects (benchmark, not a test): build/release/bench_dynamics
add_executable(bench_dynamics ${PROJECT_SOURCE_DIR}/tests/dynamics/bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE terrace_dynamics)
target_compile_definitions(bench_dynamics PRIVATE TERRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
