// SPDX-License-Identifier: BSD-3-Clause
// Internal: replacing a file atomically, for documents and exports alike.
#pragma once

#include <filesystem>
#include <string>

namespace sketch::detail {

/// Writes `text` to a temporary file next to `path` (same file system), flushes it to disk and
/// renames it over `path`, keeping the mode of the file it replaces (0644 for a new one). On
/// failure the temporary file is removed, `path` is untouched, and std::runtime_error says
/// "<path>: <what failed>: <reason>".
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

/// The folder `path` is in ("." for a bare file name).
std::filesystem::path folder_of(const std::filesystem::path& path);

}  // namespace sketch::detail
