// Opening a file of a result folder for the pictures: only a regular file (a FIFO would block
// the open until a writer came, a device might never end).
#pragma once

#include <memory>
#include <string>

#include "obc/input.hpp"

namespace obc::plot {

/// Throws Error(no_input) when `path` is there and is not a regular file. Returns whether it is
/// there.
bool regularResultFile(const std::string& path);
/// The file, refused as regularResultFile refuses; an unreadable one is Error(data) saying that
/// the folder may not be obc's.
std::unique_ptr<InputFile> openResultFile(const std::string& path);

}  // namespace obc::plot
