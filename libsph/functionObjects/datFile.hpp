// DatFile: the time-series file of a function object, postProcessing/<name>/<startTime>/<name>.dat:
// '#' note lines, then one '# time col1 col2 ...' line, then one row of numbers per sample.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sph {

// Rows are written in the shortest form that reads back to the same double (std::to_chars) and
// flushed at once, so a killed run keeps every row it wrote. The last '#' line names the columns
// (OpenFOAM habit: notes first). A file of the same start time is replaced (a re-run).
class DatFile {
public:
    // Throws sph::Error naming the path when the folder or the file cannot be created, and on a
    // column name that is empty or contains white space.
    DatFile(const std::filesystem::path& caseRoot, const std::string& name, double startTime,
            const std::vector<std::string>& columns, const std::vector<std::string>& notes = {});

    // One row: time, then values (as many as columns). Throws sph::Error naming the path on a
    // write failure (disk full, ...).
    void write(double time, const std::vector<double>& values);

    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    // On the ranks of a parallel run other than the first: every DatFile of the process checks
    // its columns and values but creates and writes nothing (rank 0 writes the file).
    static void setQuietProcess(bool quiet);
    [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }

private:
    void flushOrThrow();   // sph::Error naming the file and errno's reason (callers zero errno first)

    std::filesystem::path path_;
    std::vector<std::string> columns_;
    std::ofstream out_;
    std::string row_;   // reused buffer
};

} // namespace sph
