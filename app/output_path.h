#pragma once
// Checks an output path before any work is done, so that a run is not
// wasted and no input is destroyed: refuses an empty path, a folder, a path
// in a missing folder, and a path that names one of the inputs.
#include <string>
#include <vector>

namespace vfs::app {

// Throws InputError naming `option` (e.g. "-o") and, for a clash, the input.
void refuse_bad_output(const std::string& output, const std::vector<std::string>& inputs,
                       const std::string& option = "-o");

}  // namespace vfs::app
