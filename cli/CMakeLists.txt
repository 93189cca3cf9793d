find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# PNG output: a module beside the terrace binary, dlopen()ed by export (grid_export.cpp).
add_library(terrace_png MODULE png_writer.cpp)
target_include_directories(terrace_png PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(terrace_png PRIVATE opencv_imgcodecs opencv_core)
set_target_properties(terrace_png PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} PREFIX "")
add_library(terrace_cli STATIC run_command.cpp log_commands.cpp grid_export.cpp manifest.cpp json.cpp)
target_include_directories(terrace_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_cli PUBLIC terrace_replay yaml-cpp PRIVATE opencv_imgproc opencv_core ${CMAKE_DL_LIBS})
target_include_directories(terrace_cli PRIVATE ${OpenCV_INCLUDE_DIRS})
add_executable(terrace main.cpp)
target_link_libraries(terrace PRIVATE terrace_cli)
add_dependencies(terrace terrace_png)
set_target_properties(terrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# A genuinely different build, for the cross-build verification test
# (tests/logs/test_cross_build.cpp): terrace with the MPC model compiled with
# FMA contraction, as a build that allows it on a newer CPU would be. Its
# objects come first on the link line, so the archive's copies stay out.
# Eigen keeps 16-byte alignment there: AVX would otherwise change the layout
# of fixed-size types that other translation units share.
add_library(terrace_fma_variant OBJECT ${PROJECT_SOURCE_DIR}/engine/mpc/kinodynamic_model.cpp ${PROJECT_SOURCE_DIR}/logs/fingerprint.cpp)
target_link_libraries(terrace_fma_variant PRIVATE terrace_mpc terrace_logs)
target_include_directories(terrace_fma_variant PRIVATE ${OpenCV_INCLUDE_DIRS} /usr/include/eigen3)
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/mpc/kinodynamic_model.cpp PROPERTIES COMPILE_OPTIONS "-mfma;-ffp-contract=fast;-DEIGEN_MAX_ALIGN_BYTES=16")
target_compile_definitions(terrace_fma_variant PRIVATE
  TERRACE_BUILD_VARIANT="engine/mpc/kinodynamic_model.cpp with -mfma -ffp-contract=fast")
add_dependencies(terrace_fma_variant terrace_git_commit)
add_executable(terrace_fma_variant_cli main.cpp)
target_link_libraries(terrace_fma_variant_cli PRIVATE terrace_fma_variant terrace_cli)
set_target_properties(terrace_fma_variant_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} OUTPUT_NAME terrace_fma)
