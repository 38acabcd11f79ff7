// writePvd: the ParaView collection file (<case>.pvd) listing each time's .vtp, sorted by
// time, times in the shortest text that round-trips; written atomically.
#include "io/atomicFile.hpp"
#include "io/vtkOutput.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace sph::io {

namespace {

std::string shortest(double value)
{
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string();
}

std::string xmlEscaped(const std::string& text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

// The file's text, "" when it cannot be read.
std::string currentText(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace

void writePvd(const std::filesystem::path& pvdFile, const std::vector<PvdEntry>& entries)
{
    const std::string name = pvdFile.string();
    std::vector<PvdEntry> sorted = entries;
    for (const PvdEntry& e : sorted)
        if (!std::isfinite(e.time)) throw Error(name + ": time of '" + e.file + "' is not finite");
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const PvdEntry& a, const PvdEntry& b) { return a.time < b.time; });

    std::string text = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "  <Collection>\n";
    for (const PvdEntry& e : sorted)
        text += "    <DataSet timestep=\"" + shortest(e.time) + "\" group=\"\" part=\"0\" file=\"" +
                xmlEscaped(e.file) + "\"/>\n";
    text += "  </Collection>\n</VTKFile>\n";

    if (currentText(pvdFile) == text) return;   // already current: a read-only case stays untouched
    writeAtomically(pvdFile, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw Error(name + ": cannot write " + tmp.string() + ": " + std::strerror(errno));
    });
}

} // namespace sph::io
