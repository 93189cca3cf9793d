pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
add_library(terrace_sim STATIC terrain.cpp world.cpp)
target_include_directories(terrace_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_sim PUBLIC terrace_core terrace_robot terrace_scenario PkgConfig::ODE)
