# The DDS nodes (docs/ros2.md): ROS 2 topics and types on Eclipse Cyclone DDS's C API, without
# ROS 2. The test peer is on eProsima Fast DDS, the other ROS 2 RMW's library.

# Not under the sanitizers (the sanitize and fuzz presets): Cyclone DDS and Fast DDS are not built
# with them, as ROS 1's libraries are not (those presets leave ros/ out).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "Sanitizer build: the DDS nodes are not built (the DDS libraries are not instrumented)")
  return()
endif()

find_package(CycloneDDS 0.10 CONFIG QUIET)
find_program(MRTT_IDLC idlc)
find_package(Python3 COMPONENTS Interpreter)
if(NOT CycloneDDS_FOUND OR NOT MRTT_IDLC OR NOT Python3_Interpreter_FOUND)
  message(STATUS "Cyclone DDS not found (Debian: cyclonedds-dev, cyclonedds-tools): the DDS nodes are not built")
  if(MRTT_BUILD_TESTS)
    add_test(NAME dds_nodes COMMAND ${CMAKE_COMMAND} -E echo "Cyclone DDS not installed: the dds tests skipped")
    set_tests_properties(dds_nodes PROPERTIES SKIP_REGULAR_EXPRESSION "skipped" LABELS dds)
  endif()
  return()
endif()
enable_language(C)

# The types. The standard ones' IDL is written by hand (dds/idl/, checked against the rosidl
# definitions by the test dds_idl_matches_rosidl); mrtt's is generated from ros2/mrtt_msgs/msg,
# its one source. idlc compiles each IDL file to C, in the <package>/msg/<Type>.h layout.
set(mrtt_dds_idl_generated "${CMAKE_CURRENT_BINARY_DIR}/idl")
set(mrtt_dds_types_dir "${CMAKE_CURRENT_BINARY_DIR}/types")
set(mrtt_msgs_dir "${PROJECT_SOURCE_DIR}/ros2/mrtt_msgs/msg")
set(mrtt_dds_rosidl "${CMAKE_CURRENT_SOURCE_DIR}/rosidl_dds.py")
set(mrtt_dds_idl_files "")
foreach(type builtin_interfaces/Time std_msgs/Header geometry_msgs/Point geometry_msgs/Quaternion
             geometry_msgs/Pose geometry_msgs/Pose2D geometry_msgs/Vector3 geometry_msgs/Twist
             geometry_msgs/PoseWithCovariance geometry_msgs/TwistWithCovariance geometry_msgs/PoseArray
             nav_msgs/Odometry)
  string(REPLACE "/" "/msg/" path "${type}")
  list(APPEND mrtt_dds_idl_files "${CMAKE_CURRENT_SOURCE_DIR}/idl/${path}.idl")
endforeach()
set(mrtt_msgs_types Measurement Team Assignment TargetEstimates RadioMessage RobotTeam RobotDiagnostics)
foreach(name IN LISTS mrtt_msgs_types)
  set(idl "${mrtt_dds_idl_generated}/mrtt_msgs/msg/${name}.idl")
  add_custom_command(
    OUTPUT "${idl}"
    COMMAND Python3::Interpreter "${mrtt_dds_rosidl}" generate mrtt_msgs "${mrtt_msgs_dir}/${name}.msg" "${idl}"
    DEPENDS "${mrtt_msgs_dir}/${name}.msg" "${mrtt_dds_rosidl}"
    COMMENT "rosidl_dds mrtt_msgs/${name}" VERBATIM)
  list(APPEND mrtt_dds_idl_files "${idl}")
endforeach()
set(mrtt_dds_type_sources "")
foreach(idl IN LISTS mrtt_dds_idl_files)
  get_filename_component(name "${idl}" NAME_WE)
  get_filename_component(msg_dir "${idl}" DIRECTORY)
  get_filename_component(package "${msg_dir}" DIRECTORY)
  get_filename_component(package "${package}" NAME)
  set(out "${mrtt_dds_types_dir}/${package}/msg")
  add_custom_command(
    OUTPUT "${out}/${name}.c" "${out}/${name}.h"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${out}"
    COMMAND "${MRTT_IDLC}" -x final -I "${CMAKE_CURRENT_SOURCE_DIR}/idl" -I "${mrtt_dds_idl_generated}" -o "${out}" "${idl}"
    DEPENDS "${idl}" ${mrtt_dds_idl_files}
    COMMENT "idlc ${package}/${name}" VERBATIM)
  list(APPEND mrtt_dds_type_sources "${out}/${name}.c")
endforeach()
add_library(mrtt_dds_types STATIC ${mrtt_dds_type_sources})
target_include_directories(mrtt_dds_types SYSTEM PUBLIC "${mrtt_dds_types_dir}")
target_link_libraries(mrtt_dds_types PUBLIC CycloneDDS::ddsc)
set_target_properties(mrtt_dds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(CLI11 2.1 REQUIRED)
add_library(mrtt_dds_io STATIC src/participant.cpp src/messages.cpp src/node_options.cpp src/step_trigger.cpp)
target_include_directories(mrtt_dds_io PUBLIC src)
target_link_libraries(mrtt_dds_io PUBLIC mrtt_online mrtt_dds_types CLI11::CLI11 PRIVATE mrtt_warnings)

foreach(node planner world robot)
  add_executable(mrtt_dds_${node} src/${node}_node.cpp)
  target_link_libraries(mrtt_dds_${node} PRIVATE mrtt_dds_io mrtt_warnings)
endforeach()

if(MRTT_BUILD_TESTS)
  add_subdirectory(test)
endif()
