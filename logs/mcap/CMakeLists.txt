# terrace_mcap: self-contained MCAP writer + reader (logs/mcap/mcap.hpp).
find_package(ZLIB REQUIRED)

add_library(terrace_mcap STATIC
  mcap_writer.cpp
  mcap_reader.cpp)
target_include_directories(terrace_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_mcap PRIVATE PkgConfig::ZSTD ZLIB::ZLIB)

if(TERRACE_FUZZ)
  set(TERRACE_MCAP_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer -g)
  target_compile_options(terrace_mcap PRIVATE ${TERRACE_MCAP_FUZZ_FLAGS})
  target_link_options(terrace_mcap INTERFACE -fsanitize=fuzzer,address,undefined)

  add_executable(fuzz_mcap_reader ${PROJECT_SOURCE_DIR}/tests/mcap/fuzz_mcap_reader.cpp)
  target_compile_options(fuzz_mcap_reader PRIVATE ${TERRACE_MCAP_FUZZ_FLAGS})
  target_link_options(fuzz_mcap_reader PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_mcap_reader PRIVATE terrace_mcap)
  set_target_properties(fuzz_mcap_reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
else()
  terrace_test(test_mcap
    SOURCES ${PROJECT_SOURCE_DIR}/tests/mcap/test_mcap.cpp
    LIBS terrace_mcap)
  # ./<build>/test_mcap, like the other top-level binaries
  set_target_properties(test_mcap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
