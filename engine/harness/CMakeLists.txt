add_library(terrace_harness STATIC stack.cpp simulation.cpp)
target_include_directories(terrace_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_harness PUBLIC terrace_control terrace_sensors terrace_faults)
