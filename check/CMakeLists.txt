add_library(terrace_check STATIC requirements.cpp)
target_include_directories(terrace_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_check PUBLIC terrace_logs terrace_scenario terrace_msgs terrace_json yaml-cpp)
terrace_test(test_requirements SOURCES ${PROJECT_SOURCE_DIR}/tests/check/test_requirements.cpp LIBS terrace_check)
