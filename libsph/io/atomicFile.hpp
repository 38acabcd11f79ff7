// Atomic file replacement: write "<name>.<pid>.tmp" in the same folder, then rename it over the
// target, so readers (and a killed run) only ever see the old or the complete new file, and two
// processes writing one file never share a temporary.
#pragma once
#include <filesystem>
#include <functional>

namespace sph::io {

// "<file>.<pid>.tmp", in the same folder as `file` (rename is atomic only within a file system),
// <pid> this process's id.
[[nodiscard]] std::filesystem::path temporaryPath(const std::filesystem::path& file);

// Calls write(temporaryPath(file)), forces the temporary to the disk (fsync), renames it over
// `file` and syncs the folder, so a completed call survives a power cut. Temporaries of `file` left
// by a process that no longer runs (killed while writing) are removed first. On any failure
// (an exception from `write` or a failed rename) the temporary is removed and the exception
// propagates (filesystem errors become sph::Error naming the file); `file` is untouched.
void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& temporary)>& write);

// writeAtomically's steps for a temporary that several processes fill (one file from every rank of
// a parallel run), called by one of them: beginAtomicWrite removes stale temporaries of `file` and
// returns the temporary's path; finishAtomicWrite forces it to the disk, renames it over `file` and
// syncs the folder; discardAtomicWrite removes it. Errors as writeAtomically's.
[[nodiscard]] std::filesystem::path beginAtomicWrite(const std::filesystem::path& file);
void finishAtomicWrite(const std::filesystem::path& file, const std::filesystem::path& temporary);
void discardAtomicWrite(const std::filesystem::path& temporary) noexcept;

} // namespace sph::io
