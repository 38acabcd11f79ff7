// Atomic file replacement (temporary + rename), shared by the HDF5, .vtp and .pvd writers.
#include "io/atomicFile.hpp"

#include "core/error.hpp"
#include "io/durable.hpp"

#include <system_error>

namespace sph::io {

std::filesystem::path temporaryPath(const std::filesystem::path& file)
{
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    return tmp;
}

void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& temporary)>& write)
{
    const std::filesystem::path tmp = temporaryPath(file);
    const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(file.string() + ": cannot write, folder " + folder.string() + " does not exist");
    const auto discard = [&tmp] {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
    };
    try {
        discard(); // a stale temporary left by a killed run
        write(tmp);
        syncFile(tmp);   // the data is on the disk before the name points at it
    } catch (const std::filesystem::filesystem_error& e) {
        discard();
        throw Error(file.string() + ": cannot write " + tmp.string() + ": " + e.code().message());
    } catch (...) {
        discard();
        throw;
    }
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        discard();
        throw Error(file.string() + ": cannot rename " + tmp.string() + " over it: " + ec.message());
    }
    syncFolder(folder);
}

} // namespace sph::io
