add_library(terrace_scenario STATIC scenario.cpp)
target_include_directories(terrace_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_scenario PUBLIC yaml-cpp terrace_core)

terrace_test(test_scenario SOURCES ${PROJECT_SOURCE_DIR}/tests/scenario/test_scenario.cpp LIBS terrace_scenario)
file(GLOB _scenario_seeds ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
terrace_fuzz_target(fuzz_scenario_parser ${PROJECT_SOURCE_DIR}/tests/scenario/fuzz_scenario_parser.cpp terrace_scenario ${_scenario_seeds})
