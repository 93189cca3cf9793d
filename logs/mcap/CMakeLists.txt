# terrace_mcap: self-contained MCAP writer + reader (logs/mcap/mcap.hpp).
find_package(ZLIB REQUIRED)

add_library(terrace_mcap STATIC
  mcap_writer.cpp
  mcap_reader.cpp)
target_include_directories(terrace_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_mcap PRIVATE PkgConfig::ZSTD ZLIB::ZLIB)

terrace_test(test_mcap
  SOURCES ${PROJECT_SOURCE_DIR}/tests/mcap/test_mcap.cpp
  LIBS terrace_mcap)
# ./<build>/test_mcap, like the other top-level binaries
set_target_properties(test_mcap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
terrace_fuzz_target(fuzz_mcap_reader ${PROJECT_SOURCE_DIR}/tests/mcap/fuzz_mcap_reader.cpp terrace_mcap
                    ${PROJECT_SOURCE_DIR}/golden/drop_settle.mcap)
