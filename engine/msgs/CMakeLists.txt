find_package(Protobuf REQUIRED)
add_library(terrace_msgs STATIC)
protobuf_generate(TARGET terrace_msgs LANGUAGE cpp
  PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/terrace_msgs.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/Grid.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/PackedElementField.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/Pose.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/Quaternion.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/RawImage.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/SceneUpdate.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/Vector2.proto
         ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/Vector3.proto
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${PROJECT_BINARY_DIR}/engine/msgs)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/engine/msgs)
# foxglove/*.pb.h include each other relative to the generated folder.
target_include_directories(terrace_msgs PUBLIC ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/engine/msgs ${PROJECT_SOURCE_DIR})
target_link_libraries(terrace_msgs PUBLIC protobuf::libprotobuf)
target_compile_options(terrace_msgs PRIVATE -Wno-extra)
