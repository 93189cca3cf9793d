# terrace_falsify: the worst case of a campaign cell's drawn fault fields (NLopt over trials), then minimize.
find_library(NLOPT_LIBRARY nlopt REQUIRED)
add_library(terrace_falsify STATIC search.cpp falsify.cpp)
target_include_directories(terrace_falsify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_falsify PUBLIC terrace_trial terrace_campaign terrace_minimize PRIVATE ${NLOPT_LIBRARY})
terrace_test(test_search SOURCES ${PROJECT_SOURCE_DIR}/tests/falsify/test_search.cpp LIBS terrace_falsify)
