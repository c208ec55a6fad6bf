// Files that are either whole or absent: written to a temporary name in the
// same folder (<name>.tmp<host>-<pid>, unique across the hosts of a cluster
// that share the folder), flushed to disk (fsync) and renamed over the target, then the
// folder itself is synced so that the rename survives a power cut.
#pragma once

#include <filesystem>
#include <string>

namespace limbmpc {

// Throws std::runtime_error (with the path and errno text) on any failure;
// the target is then untouched.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// fsync of a folder's entry list (after creating, renaming or removing in it).
void sync_directory(const std::filesystem::path& dir);

// Renames `from` to `to` (both in one file system) and syncs both parents.
void rename_durably(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace limbmpc
