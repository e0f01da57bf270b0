// Reading a file that comes from outside (a recording, a mesh, a scene file) whole and
// safely: the path must name a regular file (not a device such as /dev/zero, a FIFO that
// would block, or a directory), its size must be within a stated limit before a byte is
// read, and what is read is exactly what stat reported, bounded even if the file grows
// while it is read. Every failure is an InputError naming the path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace skylit::sim {

// Returns the file's bytes. `what` names what was expected ("a trajectory recording"),
// `limitName` the limit in skylit::limits that maxBytes comes from (for the message).
// Throws InputError(path) when the path does not exist, is not a regular file, is larger
// than maxBytes, or cannot be read.
std::string readInputFile(const std::filesystem::path& path, std::uint64_t maxBytes, std::string_view limitName,
                          std::string_view what);

// Throws InputError(path) unless the path names an existing regular file (symlinks are
// followed). For readers that open the file themselves (OpenMesh).
void requireRegularFile(const std::filesystem::path& path, std::string_view what);

}  // namespace skylit::sim
