find_package(OpenCV REQUIRED COMPONENTS core)
add_library(terrace_cli STATIC calibrate_command.cpp run_command.cpp log_commands.cpp golden_commands.cpp sign_commands.cpp grid_export.cpp campaign_command.cpp report_command.cpp bisect_command.cpp minimize_command.cpp margin_command.cpp falsify_command.cpp)
target_include_directories(terrace_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_cli PUBLIC terrace_calibrate terrace_campaign terrace_check terrace_report terrace_bisect terrace_minimize terrace_margin terrace_falsify yaml-cpp)
# main.cpp (CLI11, about 10 s to compile) once, for terrace and terrace_x87 alike.
add_library(terrace_main OBJECT main.cpp)
target_link_libraries(terrace_main PRIVATE terrace_cli)
add_executable(terrace $<TARGET_OBJECTS:terrace_main>)
target_link_libraries(terrace PRIVATE terrace_cli)
set_target_properties(terrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# A genuinely different build, for the cross-build verification test
# (tests/logs/test_cross_build.cpp): terrace with the MPC model's scalar
# arithmetic in x87 80-bit registers (-mfpmath=387), as on a 32-bit x86 build:
# the same equations, other roundings. Its objects come first on the link
# line, so the archive's copies stay out; the ABI is unchanged (doubles still
# travel in SSE registers). gcc only: clang has no x87 math on x86-64.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_library(terrace_x87_variant OBJECT ${PROJECT_SOURCE_DIR}/engine/mpc/kinodynamic_model.cpp ${PROJECT_SOURCE_DIR}/logs/fingerprint.cpp)
  target_link_libraries(terrace_x87_variant PRIVATE terrace_mpc terrace_logs)
  target_include_directories(terrace_x87_variant PRIVATE ${OpenCV_INCLUDE_DIRS} /usr/include/eigen3)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/mpc/kinodynamic_model.cpp PROPERTIES COMPILE_OPTIONS "-mfpmath=387")
  target_compile_definitions(terrace_x87_variant PRIVATE
    TERRACE_BUILD_VARIANT="engine/mpc/kinodynamic_model.cpp with -mfpmath=387")
  add_dependencies(terrace_x87_variant terrace_git_commit)
  add_executable(terrace_x87 $<TARGET_OBJECTS:terrace_main>)
  target_link_libraries(terrace_x87 PRIVATE terrace_x87_variant terrace_cli)
  set_target_properties(terrace_x87 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
