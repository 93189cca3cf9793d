cmake_minimum_required(VERSION 3.20)
project(terrace VERSION 0.1.0 LANGUAGES C CXX)

# Determinism rules (docs/ARCHITECTURE.md): no fast-math, no FMA contraction,
# no -march=native. Baseline x86-64 code so every machine with the same
# fingerprint computes the same bits.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter)
# No uninitialised memory can reach a message or a hash through an Eigen value.
add_compile_definitions(EIGEN_INITIALIZE_MATRICES_BY_ZERO)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the checkout, so a fresh clone elsewhere (CI's) hits
  # the cache that another clone filled.
  set(_ccache ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_ccache})
  set(CMAKE_C_COMPILER_LAUNCHER ${_ccache})
endif()

# The clang build of `make test` (build/clang): AddressSanitizer and
# UndefinedBehaviorSanitizer change no arithmetic, so this build must give the
# gcc goldens' log hashes bit for bit as well as run the suite clean.
option(TERRACE_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(TERRACE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Line tables are all a sanitizer report needs (file:line in every frame);
  # full debug info cost a quarter of the build's compile time (sqp.cpp 59 -> 44 s).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-gline-tables-only)
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(yaml-cpp REQUIRED)

enable_testing()
find_package(GTest REQUIRED)

# terrace_test(NAME [GCC_ONLY] SOURCES... LIBS ...): one gtest binary registered with ctest.
# GCC_ONLY: what it judges no sanitizer changes (numbers: dynamics, model derivatives,
# locomotion figures; closed-loop behaviour: the state machine's detections), so the gcc
# build judges it; the sanitizer build does not build it (its code runs under the
# sanitizers in every golden scenario there).
function(terrace_test name)
  cmake_parse_arguments(T "GCC_ONLY" "" "SOURCES;LIBS" ${ARGN})
  if(T_GCC_ONLY AND TERRACE_SANITIZE)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TERRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TERRACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# terrace_fuzz_target(NAME SOURCE LIB SEEDS...): in the clang sanitizer build, a
# libFuzzer binary over LIB (which gets libFuzzer's coverage instrumentation;
# it changes no arithmetic) and a test that runs it for 20 000 inputs from SEEDS
# with a fixed fuzzer seed.
function(terrace_fuzz_target name source lib)
  if(NOT (TERRACE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
    return()
  endif()
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${lib})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  add_test(NAME ${name} COMMAND bash ${PROJECT_SOURCE_DIR}/tests/run_fuzzer.sh
           $<TARGET_FILE:${name}> 20000 ${ARGN})
endfunction()

add_subdirectory(logs/mcap)
add_subdirectory(process)
add_subdirectory(engine/msgs)
add_subdirectory(engine/core)
add_subdirectory(engine/geometry)
add_subdirectory(engine/robot)
add_subdirectory(engine/sim)
add_subdirectory(engine/sensors)
add_subdirectory(engine/camera)
add_subdirectory(engine/perception)
add_subdirectory(engine/dynamics)
add_subdirectory(engine/qp)
add_subdirectory(engine/estimation)
add_subdirectory(engine/mpc)
add_subdirectory(engine/wbc)
add_subdirectory(engine/control)
add_subdirectory(engine/supervisor)
add_subdirectory(fault_injection)
add_subdirectory(engine/harness)
add_subdirectory(logs)
add_subdirectory(replay)
add_subdirectory(check)
add_subdirectory(run)
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(bisect)
add_subdirectory(trial)
add_subdirectory(minimize)
add_subdirectory(margin)
add_subdirectory(falsify)
add_subdirectory(calibrate)
add_subdirectory(cli)
add_subdirectory(engine/scenario)

add_subdirectory(tests/cli)
terrace_test(test_simulation SOURCES tests/harness/test_simulation.cpp LIBS terrace_harness PkgConfig::XXHASH)
terrace_test(test_criteria SOURCES tests/harness/test_criteria.cpp LIBS terrace_harness)
terrace_test(test_locomotion GCC_ONLY SOURCES tests/harness/test_locomotion.cpp LIBS terrace_harness)
# The courses' tracking and stairs are judged in the gcc build; the sanitizers run
# every perceptive term up and down the stairs in the stairs_10 golden.
terrace_test(test_courses GCC_ONLY SOURCES tests/harness/test_courses.cpp LIBS terrace_harness)
terrace_test(test_perception_run SOURCES tests/harness/test_perception_run.cpp LIBS terrace_harness PkgConfig::XXHASH)
terrace_test(test_core SOURCES tests/core/test_core.cpp LIBS terrace_core)
terrace_test(test_robot SOURCES tests/robot/test_robot.cpp LIBS terrace_robot)
terrace_test(test_world SOURCES tests/sim/test_world.cpp LIBS terrace_harness)
terrace_test(test_faults SOURCES tests/faults/test_faults.cpp LIBS terrace_harness)
# The state machine in closed loop, judged in the gcc build: the sanitizers run every
# detector and reaction in its fault golden (golden_logs), so here they would add 2 minutes
# of ASan time and no code path.
terrace_test(test_supervisor GCC_ONLY SOURCES tests/supervisor/test_supervisor.cpp LIBS terrace_harness)
# Camera loss on the stairs and the stones, judged from the ground truth (the gcc build's: the
# sanitizers run the stop in stance in the fault_mpc_overrun golden).
terrace_test(test_degraded_on_steps GCC_ONLY SOURCES tests/supervisor/test_degraded_on_steps.cpp LIBS terrace_harness)
# depth_degraded on synthetic images and in closed loop (the sanitizers run it in the depth fault goldens).
terrace_test(test_depth_quality GCC_ONLY SOURCES tests/supervisor/test_depth_quality.cpp LIBS terrace_harness terrace_supervisor)
# Verification across builds whose numbers differ (the x87 variant is gcc's): the gcc build's.
terrace_test(test_cross_build GCC_ONLY SOURCES tests/logs/test_cross_build.cpp LIBS terrace_harness terrace_logs)
if(TARGET test_cross_build)
  add_dependencies(test_cross_build terrace)
  if(TARGET terrace_x87)
    add_dependencies(test_cross_build terrace_x87)
    target_compile_definitions(test_cross_build PRIVATE TERRACE_HAVE_X87_VARIANT=1)
  endif()
endif()
terrace_test(test_replay_snapshot SOURCES tests/replay/test_replay_snapshot.cpp LIBS terrace_logs)
add_dependencies(test_replay_snapshot terrace)
terrace_test(test_log_seek SOURCES tests/logs/test_log_seek.cpp LIBS terrace_logs)
add_dependencies(test_log_seek terrace)
add_test(NAME golden_logs COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden/verify_goldens.sh $<TARGET_FILE:terrace> ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_logs PROPERTIES PROCESSORS 2)  # a campaign, two cases at a time
add_test(NAME golden_budget COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden/budget.sh ${PROJECT_SOURCE_DIR})
add_test(NAME golden_update COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden/golden_update.sh $<TARGET_FILE:terrace> ${PROJECT_SOURCE_DIR})
add_test(NAME golden_cpu_levels COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden/cpu_levels.sh $<TARGET_FILE:terrace> ${PROJECT_SOURCE_DIR} perceive_step)
add_executable(bench_mcap_writer bench/bench_mcap_writer.cpp)
target_link_libraries(bench_mcap_writer PRIVATE terrace_mcap)
add_executable(bench_audit bench/bench_audit.cpp)
target_link_libraries(bench_audit PRIVATE terrace_logs)
add_executable(bench_search bench/falsify/bench_search.cpp)
target_link_libraries(bench_search PRIVATE terrace_falsify)
add_test(NAME doc_commands COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/docs/doc_commands.py $<TARGET_FILE:terrace> ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_commands PROPERTIES PROCESSORS 2 TIMEOUT 900)
if(TERRACE_SANITIZE)
  # The README's tour runs (a campaign, a minimize) in the gcc build; here every command is checked, not run.
  set_tests_properties(doc_commands PROPERTIES ENVIRONMENT TERRACE_DOC_TOUR=0)
endif()
add_test(NAME determinism_scan COMMAND bash ${PROJECT_SOURCE_DIR}/tests/determinism_scan.sh ${PROJECT_SOURCE_DIR})
# Benchmarks are not tests: built by `make bench` (target `benches`), not by default.
set(TERRACE_BENCHES bench_audit bench_search bench_camera bench_dynamics bench_estimation bench_mcap_writer bench_perception bench_qp bench_wbc)
set_target_properties(${TERRACE_BENCHES} PROPERTIES EXCLUDE_FROM_ALL TRUE)
add_custom_target(benches DEPENDS ${TERRACE_BENCHES} terrace)
if(TERRACE_SANITIZE)
  # UBSan's checks are added before inlining, so Eigen's small kernels (madd,
  # loadRhs, ...) stop being inlined and the MPC ran 16x slower than Release.
  # Forced inlining in the numeric libraries (not everywhere: it costs
  # compile time) changes no arithmetic; the goldens' hashes prove it.
  # In the same libraries UBSan's object-size and pointer-overflow checks on
  # every coefficient access doubled compile time (sqp.cpp: 112 s, 64 s
  # without them); ASan's shadow memory still checks every access there.
  # terrace_harness too: the linker keeps one copy of each Eigen kernel, and
  # it took perception_task.cpp's (madd and loadRhs called, not inlined).
  foreach(lib terrace_dynamics terrace_qp terrace_estimation terrace_mpc terrace_wbc terrace_control terrace_perception terrace_harness)
    target_compile_definitions(${lib} PRIVATE "EIGEN_STRONG_INLINE=__attribute__((always_inline)) inline")
    target_compile_options(${lib} PRIVATE -fno-sanitize=object-size,pointer-overflow)
  endforeach()
endif()
