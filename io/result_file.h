#pragma once
// HDF5 result files (SPEC §3).
#include <string>

#include "io/result.h"

namespace vfs {

// Writes `r` to `path` atomically: to a temporary file in the same folder,
// renamed over `path` only when complete. On failure nothing is left behind
// and an existing `path` is untouched. Throws std::runtime_error.
void write_result(const std::string& path, const ViewFactorResult& r);

// Reads a file in the SPEC §3 layout (dense or CSR view factors). Throws
// InputError (io/scene.h) naming the file and the dataset when the file is
// not in the layout: missing datasets, wrong shapes or types.
ViewFactorResult read_result(const std::string& path);

}  // namespace vfs
