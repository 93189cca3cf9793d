# terrace_json: the JSON the harness writes (json.hpp), shared by run, check and campaign.
add_library(terrace_json STATIC json.cpp)
target_include_directories(terrace_json PUBLIC ${PROJECT_SOURCE_DIR})
# terrace_run: a run as a function (run.hpp).
add_library(terrace_run STATIC run.cpp)
target_include_directories(terrace_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_run PUBLIC terrace_replay terrace_json PRIVATE yaml-cpp)
