// Preparing the table's case and breaking it. A breakage is a list of actions joined by "&&":
//   replace FILE 'from' 'to'   the first 'from' in FILE (relative to the case) becomes 'to'
//   write FILE 'text'          FILE holds exactly 'text' (created if absent)
//   remove PATH                the file or folder is deleted
//   copy FROM TO               the file or folder FROM is copied (recursively) to TO
//   truncate FILE              FILE is cut to half its size
//   foreign3D FILE             FILE is replaced by the particles.h5 of a 3D case (tank3D)
//   readOnly                   the whole case is made unwritable (chmod -R a-w); as root the
//                              application runs in a user namespace (unshare -U), where root
//                              has no power over the permission bits
//   fileLimit BYTES            the application runs with RLIMIT_FSIZE = BYTES and SIGXFSZ
//                              ignored: a write past it fails with EFBIG, as on a full disk
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

namespace badInput {

struct Breakage {
    bool readOnly = false;
    std::uintmax_t fileLimit = 0; // bytes, 0: none
    std::string description;      // the actions in words, for docs/robustness.md
};

// The prepared cases the rows start from, made once per CTest run (a fixture) in `dir`:
// dir/<base>/tank2D for each base, fresh (dictionaries only), setUp (caseSetup run) and run
// (and sphFoam run to its endTime), and dir/tank3D (set up) for foreign3D. Throws on failure.
void prepareBases(const std::filesystem::path& dir);

// A copy of the prepared case of `base` in `caseDir`.
void copyBase(const std::filesystem::path& basesDir, const std::string& base,
              const std::filesystem::path& caseDir);

// Applies `actions` to the case. Throws std::runtime_error on an action that cannot be applied
// (the table is out of date).
Breakage breakCase(const std::filesystem::path& caseDir, const std::string& actions,
                   const std::filesystem::path& basesDir);

// Undoes readOnly, so the case can be compared and removed.
void makeWritable(const std::filesystem::path& caseDir);

struct RunResult {
    int exitCode = 0;
    std::string out, err;
    std::string command; // as a user would type it, "<case>" for the case folder
};

// Runs "<bin>/<application> -case DIR arguments" as `breakage` says; stdout and stderr are
// kept in files beside the case.
RunResult runApplication(const std::string& application, const std::string& arguments,
                         const std::filesystem::path& caseDir, const Breakage& breakage);

// True when a readOnly case is really unwritable for the application (false e.g. when user
// namespaces are not allowed and the tests run as root).
bool readOnlyWorks(const std::filesystem::path& scratch);

} // namespace badInput
