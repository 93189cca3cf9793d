# terrace_qp: dense strictly convex QP solver (Goldfarb–Idnani dual active set).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(terrace_qp STATIC dense_qp.cpp)
target_include_directories(terrace_qp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_qp PUBLIC Eigen3::Eigen)

terrace_test(test_qp SOURCES ${PROJECT_SOURCE_DIR}/tests/qp/test_qp.cpp LIBS terrace_qp)
# Benchmark: built, not registered with ctest.
add_executable(bench_qp ${PROJECT_SOURCE_DIR}/tests/qp/bench_qp.cpp)
target_link_libraries(bench_qp PRIVATE terrace_qp)
