// Checking, before a run starts, that every output file it will write can be created: a run of
// minutes must not end with "cannot write the metrics file" and its outcome lost.
#pragma once

#include <string>

#include "nav/common/result.hpp"

namespace bipednav::cli {

/// OK when `path` can be written: its directory exists and takes a new file (probed by creating
/// and removing one), and `path` is not a directory, a device or another non-regular file.
/// Errors read `OPTION PATH: cannot create it: why` (e.g. "--metrics /nonexistent/m.json: cannot
/// create it: the directory /nonexistent does not exist").
Result<bool> CheckOutputPath(const std::string& option, const std::string& path);

}  // namespace bipednav::cli
