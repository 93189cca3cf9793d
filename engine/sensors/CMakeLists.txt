add_library(terrace_sensors STATIC sensors.cpp)
target_include_directories(terrace_sensors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_sensors PUBLIC terrace_sim)
