#pragma once
// Flushing a written file, or the folder entry of a rename, to the disk.
#include <string>

namespace vfs {

// Best effort: the data reaches the disk before a rename makes it visible
// (a file), or the rename itself survives a crash (`directory`). Errors are
// ignored: the result is complete either way, only less durable.
void fsync_path(const std::string& path, bool directory);

}  // namespace vfs
