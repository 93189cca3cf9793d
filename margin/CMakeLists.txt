# terrace_margin: the boundary of a fault field where a case starts to fail (bisection over trials).
add_library(terrace_margin STATIC margin.cpp)
target_include_directories(terrace_margin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_margin PUBLIC terrace_trial PRIVATE yaml-cpp)
