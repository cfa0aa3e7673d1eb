// libFuzzer target of a capture format without a target of its own: arbitrary bytes through
// the reader named by OBC_FUZZ_FORMAT (cmake/FuzzTargets.cmake), with the options every
// reader takes varied by the input's size (see fuzz_reader.hpp).
#include "fuzz_reader.hpp"

#ifndef OBC_FUZZ_FORMAT
#error "OBC_FUZZ_FORMAT names the format (cmake/FuzzTargets.cmake sets it)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return obc::fuzz::readAll(OBC_FUZZ_FORMAT, true, data, size, [](obc::ReaderOptions& o, size_t n) {
        if ((n & 2u) != 0) o.rate_hz = 30.0;
        if ((n & 4u) != 0) o.up = "-z";
    });
}
