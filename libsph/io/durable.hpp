// Durability of what the toolkit writes: a file's data and a folder's entries forced to the
// disk (fsync), so that a published time folder survives a power cut and a full disk is seen
// at the write, not later (docs/robustness.md).
#pragma once
#include <filesystem>

namespace sph::io {

// fsync of a written file; an sph::Error naming it and the system's reason (a full disk is
// "No space left on device") when the data cannot be made durable.
void syncFile(const std::filesystem::path& file);

// fsync of a folder, so that a rename or a new entry in it is durable.
void syncFolder(const std::filesystem::path& folder);

} // namespace sph::io
