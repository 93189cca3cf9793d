add_library(terrace_control STATIC stand_controller.cpp motion_tracker.cpp drive_gains.cpp safety_layer.cpp)
target_include_directories(terrace_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_control PUBLIC terrace_core terrace_robot terrace_scenario terrace_mpc terrace_wbc terrace_dynamics)
terrace_test(test_safety_layer SOURCES ${PROJECT_SOURCE_DIR}/tests/control/test_safety_layer.cpp LIBS terrace_control)
