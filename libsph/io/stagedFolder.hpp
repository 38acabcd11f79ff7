// Folders that appear complete or not at all: a time folder is filled under a hidden sibling
// name "<case>/.<time>.writing" and then renamed to "<time>" in one step, so a run killed at
// any moment (SIGKILL included) never leaves a half-filled time folder that a restart or a
// utility could take for a written time. Stale staging folders are recovered on the next start.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

// "<parent>/.<name>.writing": where `folder` is filled before it is published.
[[nodiscard]] std::filesystem::path stagingFolder(const std::filesystem::path& folder);

// "<parent>/.<name>.old": where a replaced `folder` waits for its removal when the file
// system cannot swap two folders atomically (renameat2 RENAME_EXCHANGE).
[[nodiscard]] std::filesystem::path retiredFolder(const std::filesystem::path& folder);

// A fresh, empty staging folder for `folder` (a stale one is removed first). Throws sph::Error
// naming the folder when it cannot be created (unwritable case, ...).
[[nodiscard]] std::filesystem::path beginStagedFolder(const std::filesystem::path& folder);

// Makes the filled `staging` folder the new `folder`: a rename when `folder` does not exist,
// otherwise an atomic swap with the old one, which is then removed. At no moment is there a
// `folder` that is not complete. Throws sph::Error naming both on failure.
void publishStagedFolder(const std::filesystem::path& staging, const std::filesystem::path& folder);

// Cleans up after a killed writer in `parent`: removes every ".<name>.writing" folder, and
// moves a ".<name>.old" back to "<name>" where that is missing (a kill between the two renames
// of the fallback), else removes it. Returns one line per folder handled, for the log.
std::vector<std::string> recoverStagedFolders(const std::filesystem::path& parent);

} // namespace sph::io
