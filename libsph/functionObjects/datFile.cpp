// DatFile: creating postProcessing/<name>/<startTime>/<name>.dat and writing its rows.
#include "functionObjects/datFile.hpp"

#include "case/timeName.hpp"
#include "core/error.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <charconv>
#include <system_error>

namespace sph {

namespace fs = std::filesystem;

namespace {

void appendNumber(std::string& row, double v)
{
    std::array<char, 32> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    row.append(buf.data(), ec == std::errc() ? end : buf.data());
}

bool validColumn(const std::string& c)
{
    if (c.empty()) return false;
    for (char ch : c)
        if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r') return false;
    return true;
}

bool quietProcess = false;

} // namespace

void DatFile::setQuietProcess(bool quiet) { quietProcess = quiet; }

DatFile::DatFile(const fs::path& caseRoot, const std::string& name, double startTime,
                 const std::vector<std::string>& columns, const std::vector<std::string>& notes)
    : columns_(columns)
{
    for (const std::string& c : columns)
        if (!validColumn(c)) throw Error("DatFile '" + name + "': invalid column name '" + c + "'");
    const fs::path folder = caseRoot / "postProcessing" / name / timeName(startTime);
    path_ = folder / (name + ".dat");
    if (quietProcess) return;
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw Error("cannot create folder '" + folder.string() + "': " + ec.message());
    out_.open(path_, std::ios::out | std::ios::trunc);
    if (!out_) throw Error("cannot open '" + path_.string() + "' for writing: " + std::strerror(errno));
    errno = 0;
    for (const std::string& note : notes)
        out_ << "# " << note << '\n';
    out_ << "# time";
    for (const std::string& c : columns_)
        out_ << ' ' << c;
    out_ << '\n';
    flushOrThrow();
}

void DatFile::flushOrThrow()
{
    out_.flush();
    if (!out_)
        throw Error("cannot write to '" + path_.string() + "'" + (errno != 0 ? ": " + std::string(std::strerror(errno)) : ""));
}

void DatFile::write(double time, const std::vector<double>& values)
{
    if (values.size() != columns_.size())
        throw Error("DatFile '" + path_.string() + "': " + std::to_string(values.size()) + " values for " +
                    std::to_string(columns_.size()) + " columns");
    if (quietProcess) return;
    row_.clear();
    appendNumber(row_, time);
    for (double v : values) {
        row_ += ' ';
        appendNumber(row_, v);
    }
    row_ += '\n';
    errno = 0;
    out_ << row_;
    flushOrThrow();
}

} // namespace sph
