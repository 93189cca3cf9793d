# terrace_campaign: many runs at once (campaign.hpp), locally or on Slurm.
add_library(terrace_campaign STATIC campaign_file.cpp runner.cpp report.cpp slurm.cpp statistics.cpp fmea.cpp margins.cpp)
target_include_directories(terrace_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_campaign PUBLIC terrace_run terrace_check terrace_margin yaml-cpp PRIVATE terrace_process PkgConfig::XXHASH)
terrace_test(test_statistics SOURCES ${PROJECT_SOURCE_DIR}/tests/campaign/test_statistics.cpp LIBS terrace_campaign)
