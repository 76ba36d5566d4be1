// Reading a file named on the command line or in another file, with limits: only a regular file
// is read (a FIFO, device, socket or directory is refused at once, without blocking on it), and
// at most `max_bytes` of it. Errors start with the path: `PATH: cannot read the scenario file: it
// is a FIFO, not a regular file`.
#pragma once

#include <cstddef>
#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim::input {

/// The whole content of the regular file `path` if it holds at most `max_bytes`. `what` names
/// the file's role in messages ("scenario file").
Result<std::string> ReadRegularFile(const std::string& path, std::size_t max_bytes, const std::string& what);

/// "1 MiB", "512 KiB", "300 bytes": a size for messages.
std::string FormatBytes(std::size_t bytes);

}  // namespace bipednav::sim::input
