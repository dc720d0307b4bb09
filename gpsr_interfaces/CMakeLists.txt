cmake_minimum_required(VERSION 3.20)
project(gpsr_interfaces)

find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

# The ROS 2 wheels install an ament prefix inside the Python environment
# (sys.prefix). Find it from the interpreter so no variable has to be set.
if(NOT DEFINED ENV{AMENT_PREFIX_PATH})
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c "import sys; print(sys.prefix)"
    OUTPUT_VARIABLE _ros_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND CMAKE_PREFIX_PATH "${_ros_prefix}")
  set(ENV{AMENT_PREFIX_PATH} "${_ros_prefix}")
endif()

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(action_msgs REQUIRED)

# The wheels' exported *__rosidl_generator_py targets carry the Python include
# path of the machine that built them; point them at ours.
foreach(_pkg builtin_interfaces std_msgs action_msgs unique_identifier_msgs service_msgs)
  if(TARGET ${_pkg}::${_pkg}__rosidl_generator_py)
    set_target_properties(${_pkg}::${_pkg}__rosidl_generator_py PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${Python3_INCLUDE_DIRS}")
  endif()
endforeach()

file(GLOB _msgs RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" msg/*.msg)
file(GLOB _srvs RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" srv/*.srv)
file(GLOB _actions RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" action/*.action)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${_msgs} ${_srvs} ${_actions}
  DEPENDENCIES builtin_interfaces std_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
