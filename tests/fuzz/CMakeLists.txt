# libFuzzer targets, one per reader plus the whole fit: tests/fuzz/fuzz_<name>.cpp, seeds in
# tests/fuzz/corpus/<name>/, crash inputs kept in tests/fuzz/regressions/<name>/.
# Configure with clang and -DOBC_FUZZ=ON (which also turns on ASan and UBSan).
file(GLOB OBC_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${OBC_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE obc_core obc_cli obc_rosbag_reader)  # the bag reader linked in
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
