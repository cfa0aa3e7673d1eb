# Reading: one file per capture format, the registry that lists them, detection, and the
# pieces the readers share. Every source of this folder is obc's, except the ROS bag reader's
# (below): a new reader's file is picked up when cmake runs again (CONFIGURE_DEPENDS).
file(GLOB OBC_READ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM OBC_READ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rosbag_reader.cpp)
target_sources(obc_core PRIVATE ${OBC_READ_SOURCES})

# The ROS bag reader needs librosbag and the twenty libraries it brings (4.7 MiB at start-up),
# so obc does not link it: its object is built into the module obc-rosbag.so beside obc, which
# rosbag.cpp loads when a bag is opened (rosbag_reader.hpp), and test and fuzz executables link
# the object directly.
add_library(obc_rosbag_reader OBJECT rosbag_reader.cpp)
set_target_properties(obc_rosbag_reader PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(obc_rosbag_reader PRIVATE $<TARGET_PROPERTY:obc_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(obc_rosbag_reader PRIVATE $<TARGET_PROPERTY:obc_core,INTERFACE_COMPILE_DEFINITIONS>)
target_link_libraries(obc_rosbag_reader PUBLIC ROSBag::ROSBag PRIVATE Eigen3::Eigen obc_warnings)
# The module's calls into obc_core are resolved against the executable when it is loaded: obc
# exports exactly the symbols the reader's object uses (obc_rosbag_exports, a dynamic list).
add_library(obc_rosbag MODULE)
target_link_libraries(obc_rosbag PRIVATE obc_rosbag_reader obc_warnings)
set_target_properties(obc_rosbag PROPERTIES PREFIX "" OUTPUT_NAME obc-rosbag
                                            LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
set(OBC_ROSBAG_EXPORTS ${CMAKE_CURRENT_BINARY_DIR}/rosbag_reader.exports PARENT_SCOPE)
add_custom_command(
  OUTPUT rosbag_reader.exports
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:obc_rosbag_reader>"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rosbag_reader.exports -P ${PROJECT_SOURCE_DIR}/cmake/DynamicList.cmake
  DEPENDS obc_rosbag_reader $<TARGET_OBJECTS:obc_rosbag_reader> ${PROJECT_SOURCE_DIR}/cmake/DynamicList.cmake
  COMMAND_EXPAND_LISTS VERBATIM)
add_custom_target(obc_rosbag_exports DEPENDS rosbag_reader.exports)
