add_library(terrace_scenario STATIC scenario.cpp)
target_include_directories(terrace_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_scenario PUBLIC yaml-cpp)
