# The fuzz targets: one per capture format and one per tests/fuzz/fuzz_<name>.cpp (the whole
# fit, the command line). A format is found by its reader's `kName = "<format>"` in src/read/;
# its target is tests/fuzz/fuzz_<format>.cpp when it has one (options of its own to vary),
# else tests/fuzz/fuzz_format.cpp compiled with OBC_FUZZ_FORMAT="<format>". Names use
# underscores ("skeleton_json"); seeds are in tests/fuzz/corpus/<format>/ (dashes), if any.

# OUT: every target's short name, sorted.
function(obc_fuzz_targets out)
  file(GLOB own CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
  set(names "")
  foreach(src ${own})
    get_filename_component(n ${src} NAME_WE)
    string(REGEX REPLACE "^fuzz_" "" n ${n})
    if(NOT n STREQUAL "format")
      list(APPEND names ${n})
    endif()
  endforeach()
  file(GLOB readers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/read/*.cpp)
  foreach(src ${readers})
    file(STRINGS ${src} lines REGEX "kName = \"[a-z0-9-]+\"")
    foreach(line ${lines})
      string(REGEX REPLACE ".*kName = \"([a-z0-9-]+)\".*" "\\1" format "${line}")
      string(REPLACE "-" "_" n ${format})
      list(APPEND names ${n})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES names)
  list(SORT names)
  set(${out} ${names} PARENT_SCOPE)
endfunction()

# Adds executable TARGET running the fuzz target SHORT (a name of obc_fuzz_targets) with EXTRA
# sources; links what every target needs.
function(obc_add_fuzz_executable target short)
  set(own ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_${short}.cpp)
  if(EXISTS ${own})
    add_executable(${target} ${own} ${ARGN})
  else()
    string(REPLACE "_" "-" format ${short})
    add_executable(${target} ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_format.cpp ${ARGN})
    target_compile_definitions(${target} PRIVATE OBC_FUZZ_FORMAT="${format}")
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
  target_link_libraries(${target} PRIVATE obc_core obc_cli obc_rosbag_reader)  # the bag reader linked in
endfunction()
