// Writing files so that a reader (or a killed writer) never leaves half of one behind.
//  - WriteFileAtomically: the text goes to a temporary file next to the target (name + ".tmp." +
//    the process id, so concurrent writers of the same file never share one), is flushed to disk
//    and renamed over the target: readers see the old file or the new one.
//  - AppendLine: one line (a '\n' is added) appended with a single write(2) to a file opened
//    with O_APPEND under an exclusive flock(2), so lines of concurrent processes never interleave;
//    if the file does not end with '\n' (a writer was killed mid-line), a '\n' goes first so the
//    torn line stays on its own and the new one is whole.
#pragma once

#include <string>

#include "nav/common/result.hpp"

namespace bipednav::os {

/// Writes `text` to `path` atomically; creates missing parent folders. The error names the path.
Result<bool> WriteFileAtomically(const std::string& path, const std::string& text);

/// Appends `line` + '\n' to `path` (created if missing) atomically, as described above.
Result<bool> AppendLine(const std::string& path, const std::string& line);

/// The whole file, or an error naming it.
Result<std::string> ReadFile(const std::string& path);

}  // namespace bipednav::os
