# libFuzzer targets, one per capture format plus the whole fit and the command line
# (cmake/FuzzTargets.cmake): seeds in tests/fuzz/corpus/<name>/, crash inputs kept in
# tests/fuzz/regressions/<name>/. Configure with clang and -DOBC_FUZZ=ON (which also turns on
# ASan and UBSan).
include(FuzzTargets)
obc_fuzz_targets(OBC_FUZZ_NAMES)
foreach(short ${OBC_FUZZ_NAMES})
  obc_add_fuzz_executable(fuzz_${short} ${short})
  target_link_options(fuzz_${short} PRIVATE -fsanitize=fuzzer)
endforeach()
