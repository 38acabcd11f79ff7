// The bad-input table (badInput.table): one row per line,
//   name | base | application [arguments] | breakage | exit code | message regex
// '#' lines and blank lines are skipped; the regex is the rest of the line (it may hold '|').
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace badInput {

struct Row {
    std::string name;        // the CTest name after "badInput: "
    std::string base;        // fresh | setUp | run: how far the case gets before it is broken
    std::string application; // caseSetup, sphFoam, ...
    std::string arguments;   // after "-case DIR"
    std::string breakage;    // actions, see caseBreakers.hpp
    int exitCode = 1;
    std::string message; // ECMAScript regex the one stderr line must match
    int line = 0;        // in the table file
};

// Every row; throws std::runtime_error "table:line: ..." on a malformed row.
[[nodiscard]] std::vector<Row> readTable(const std::filesystem::path& table);

} // namespace badInput
