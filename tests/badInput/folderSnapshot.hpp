// Every file under a folder with its bytes, to show that a failed application left what was
// already written exactly as it was.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace badInput {

using Snapshot = std::map<std::string, std::string>; // relative path -> bytes

[[nodiscard]] Snapshot takeSnapshot(const std::filesystem::path& folder);

// One line per file of `before` that is missing or changed in `after`.
[[nodiscard]] std::vector<std::string> changedFiles(const Snapshot& before, const Snapshot& after);

} // namespace badInput
