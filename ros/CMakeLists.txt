# The ROS 1 nodes (docs/ros.md): plain CMake on the Debian ROS packages, no catkin workspace.
# The build directory doubles as the ROS package mrtt_ros (package.xml, launch files and the
# nodes), so `ROS_PACKAGE_PATH=<build>/ros roslaunch mrtt_ros paper-limited.launch` finds it.

pkg_check_modules(MRTT_ROS IMPORTED_TARGET roscpp std_msgs geometry_msgs nav_msgs visualization_msgs)
find_program(MRTT_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)  # ROS's python, not a virtualenv's
find_file(MRTT_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
if(NOT MRTT_ROS_FOUND OR NOT MRTT_ROS_PYTHON OR NOT MRTT_GENCPP)
  message(STATUS "ROS 1 not found (Debian: ros-core-dev, ros-message-generation and the message packages): the ROS nodes are not built")
  if(MRTT_BUILD_TESTS)
    add_test(NAME ros_integration COMMAND ${CMAKE_COMMAND} -E echo "ROS 1 packages not installed: ros_integration skipped")
    set_tests_properties(ros_integration PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endif()
  return()
endif()

# Messages. The Debian message headers and ros/serialization.h were written for C++17: they use
# std::allocator<T>::rebind, removed in C++20. So the build generates every header it includes
# (ours and those of the standard packages, with Debian's own gencpp, whose template uses
# std::allocator_traits; same definitions, same MD5 sums, so the wire format is unchanged) and
# shadows ros/serialization.h with a copy whose three uses of rebind go through allocator_traits.
set(mrtt_ros_generated "${CMAKE_CURRENT_BINARY_DIR}/include")
set(mrtt_ros_message_paths -Imrtt_ros:${CMAKE_CURRENT_SOURCE_DIR}/msg)
foreach(package std_msgs geometry_msgs nav_msgs visualization_msgs rosgraph_msgs)
  list(APPEND mrtt_ros_message_paths -I${package}:/usr/share/${package}/msg)
endforeach()
set(mrtt_ros_headers "")
function(mrtt_ros_generate package msg_file)
  get_filename_component(name "${msg_file}" NAME_WE)
  set(header "${mrtt_ros_generated}/${package}/${name}.h")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "${MRTT_ROS_PYTHON}" "${MRTT_GENCPP}" "${msg_file}" ${mrtt_ros_message_paths} -p ${package}
            -o "${mrtt_ros_generated}/${package}" -e /usr/share/gencpp
    DEPENDS "${msg_file}"
    COMMENT "gencpp ${package}/${name}" VERBATIM)
  set(mrtt_ros_headers ${mrtt_ros_headers} "${header}" PARENT_SCOPE)
endfunction()
foreach(package std_msgs geometry_msgs nav_msgs visualization_msgs rosgraph_msgs)
  file(GLOB msg_files /usr/share/${package}/msg/*.msg)
  list(FILTER msg_files EXCLUDE REGEX "Action[A-Za-z]*\\.msg$")  # actionlib's, which we do not use
  foreach(msg_file IN LISTS msg_files)
    mrtt_ros_generate(${package} "${msg_file}")
  endforeach()
endforeach()
foreach(name Measurement Team Assignment TargetEstimates RadioMessage RobotTeam RobotDiagnostics Detection Detections
             Track Tracks)
  mrtt_ros_generate(mrtt_ros "${CMAKE_CURRENT_SOURCE_DIR}/msg/${name}.msg")
endforeach()
add_custom_target(mrtt_ros_messages DEPENDS ${mrtt_ros_headers})

file(MAKE_DIRECTORY "${mrtt_ros_generated}/ros")
file(GLOB ros_headers /usr/include/ros/*)
foreach(header IN LISTS ros_headers)
  get_filename_component(name "${header}" NAME)
  if(NOT name STREQUAL "serialization.h")
    file(CREATE_LINK "${header}" "${mrtt_ros_generated}/ros/${name}" SYMBOLIC)
  endif()
endforeach()
file(READ /usr/include/ros/serialization.h serialization)
string(REPLACE "typename ContainerAllocator::template rebind<T>::other"
               "typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<T>" serialization "${serialization}")
file(CONFIGURE OUTPUT "${mrtt_ros_generated}/ros/serialization.h" CONTENT "${serialization}" @ONLY)

# ROS conversions shared by the nodes.
add_library(mrtt_ros_io STATIC src/messages.cpp src/markers.cpp src/node_parameters.cpp)
add_dependencies(mrtt_ros_io mrtt_ros_messages)
target_include_directories(mrtt_ros_io SYSTEM PUBLIC "${mrtt_ros_generated}")
target_link_libraries(mrtt_ros_io PUBLIC mrtt_online PkgConfig::MRTT_ROS PRIVATE mrtt_warnings)

foreach(node planner world robot radio)
  add_executable(mrtt_${node} src/${node}_node.cpp)
  target_link_libraries(mrtt_${node} PRIVATE mrtt_ros_io mrtt_warnings)
endforeach()

configure_file(package.xml package.xml COPYONLY)
file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/launch" "${CMAKE_CURRENT_BINARY_DIR}/launch" SYMBOLIC)
file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/rviz" "${CMAKE_CURRENT_BINARY_DIR}/rviz" SYMBOLIC)

if(MRTT_BUILD_TESTS)
  set(MRTT_ROS_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}")  # what ROS_PACKAGE_PATH names for roslaunch
  add_subdirectory(test)
endif()
