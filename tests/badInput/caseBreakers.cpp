// Preparing, breaking and running the table's case (caseBreakers.hpp).
#include "caseBreakers.hpp"

#include <hdf5.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace badInput {

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeFile(const fs::path& file, const std::string& text)
{
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

// Words of an action list: blanks separate, '...' quotes (no escapes inside).
std::vector<std::string> words(const std::string& text)
{
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < text.size()) {
        if (text[i] == ' ') {
            ++i;
        } else if (text[i] == '\'') {
            const std::size_t end = text.find('\'', i + 1);
            if (end == std::string::npos) throw std::runtime_error("unclosed quote in '" + text + "'");
            out.push_back(text.substr(i + 1, end - i - 1));
            i = end + 1;
        } else {
            const std::size_t end = std::min(text.find(' ', i), text.size());
            out.push_back(text.substr(i, end - i));
            i = end;
        }
    }
    return out;
}

void runOrThrow(const std::string& application, const fs::path& caseDir)
{
    const RunResult r = runApplication(application, "", caseDir, {});
    if (r.exitCode != 0)
        throw std::runtime_error("preparing the case: " + application + " failed:\n" + r.out + r.err);
}

void setWritable(const fs::path& caseDir, bool writable)
{
    const auto perms = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
    const auto option = writable ? fs::perm_options::add : fs::perm_options::remove;
    fs::permissions(caseDir, writable ? fs::perms::owner_write : perms, option);
    for (const auto& item : fs::recursive_directory_iterator(caseDir))
        fs::permissions(item.path(), writable ? fs::perms::owner_write : perms, option);
}

// A fresh copy of tests/badInput/<name> in `caseDir`, brought to `base`.
void prepareCase(const fs::path& caseDir, const std::string& base)
{
    const fs::path source = fs::path(SPH_SOURCE_DIR) / "tests" / "badInput" / caseDir.filename();
    fs::create_directories(caseDir);
    for (const char* part : {"system", "constant"})
        fs::copy(source / part, caseDir / part, fs::copy_options::recursive);
    if (base == "fresh") return;
    runOrThrow("caseSetup", caseDir);
    if (base == "run") runOrThrow("sphFoam", caseDir);
}

} // namespace

void prepareBases(const fs::path& dir)
{
    fs::remove_all(dir);
    for (const char* base : {"fresh", "setUp", "run"})
        prepareCase(dir / base / "tank2D", base);
    prepareCase(dir / "tank3D", "setUp");
}

void copyBase(const fs::path& basesDir, const std::string& base, const fs::path& caseDir)
{
    const fs::path source = basesDir / base / "tank2D";
    if (!fs::is_directory(source))
        throw std::runtime_error("no prepared case " + source.string() +
                                 " (run the test 'badInput: prepare' first)");
    fs::create_directories(caseDir.parent_path());
    fs::copy(source, caseDir, fs::copy_options::recursive);
}

Breakage breakCase(const fs::path& caseDir, const std::string& actions, const fs::path& basesDir)
{
    Breakage b;
    const std::vector<std::string> w = words(actions);
    std::size_t i = 0;
    auto next = [&](const std::string& action) {
        if (i >= w.size() || w[i] == "&&")
            throw std::runtime_error(action + ": missing argument in '" + actions + "'");
        return w[i++];
    };
    auto describe = [&b](const std::string& text) {
        b.description += (b.description.empty() ? "" : "; ") + text;
    };
    while (i < w.size()) {
        const std::string action = w[i++];
        if (action == "&&" || action == "-") continue;
        if (action == "replace") {
            const std::string file = next(action), from = next(action), to = next(action);
            std::string text = readFile(caseDir / file);
            const auto at = text.find(from);
            if (at == std::string::npos)
                throw std::runtime_error("replace: '" + from + "' is not in " + file);
            text.replace(at, from.size(), to);
            writeFile(caseDir / file, text);
            describe(file + ": `" + from + "` → `" + to + "`");
        } else if (action == "write") {
            const std::string file = next(action), text = next(action);
            writeFile(caseDir / file, text);
            describe(file + " is `" + text + "`");
        } else if (action == "remove") {
            const std::string path = next(action);
            if (fs::remove_all(caseDir / path) == 0) throw std::runtime_error("remove: no " + path);
            describe(path + " deleted");
        } else if (action == "copy") {
            const std::string from = next(action), to = next(action);
            fs::copy(caseDir / from, caseDir / to, fs::copy_options::recursive);
            describe(from + " copied to " + to);
        } else if (action == "truncate") {
            const std::string file = next(action);
            const auto size = fs::file_size(caseDir / file);
            fs::resize_file(caseDir / file, size / 2);
            describe(file + " cut to half its size");
        } else if (action == "foreign3D") {
            const std::string file = next(action);
            fs::copy_file(basesDir / "tank3D" / "0" / "particles.h5", caseDir / file,
                          fs::copy_options::overwrite_existing);
            describe(file + " replaced by a 3D case's");
        } else if (action == "oldFormat") {
            // A particle file as sphFoam wrote it before time folders described their case.
            const std::string file = next(action);
            const hid_t h5 = H5Fopen((caseDir / file).c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
            if (h5 < 0 || H5Adelete(h5, "caseFormat") < 0 || H5Fclose(h5) < 0)
                throw std::runtime_error("oldFormat: cannot remove attribute 'caseFormat' of " + file);
            describe(file + " without its case description");
        } else if (action == "setValue") {
            // setValue FILE DATASET ROW VALUE: one stored number changed (a hand-edited or foreign file).
            const std::string file = next(action), dataset = next(action);
            const auto row = static_cast<hsize_t>(std::stoull(next(action)));
            const double value = std::stod(next(action));
            const hid_t h5 = H5Fopen((caseDir / file).c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
            const hid_t d = h5 < 0 ? -1 : H5Dopen2(h5, dataset.c_str(), H5P_DEFAULT);
            const hid_t space = d < 0 ? -1 : H5Dget_space(d);
            hsize_t dims[2] = {0, 1};
            if (space < 0 || H5Sget_simple_extent_dims(space, dims, nullptr) < 1 || row >= dims[0])
                throw std::runtime_error("setValue: no row " + std::to_string(row) + " in " + file + ":" + dataset);
            std::vector<double> values(static_cast<std::size_t>(dims[0] * dims[1]));
            if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
                throw std::runtime_error("setValue: cannot read " + file + ":" + dataset);
            values[static_cast<std::size_t>(row * dims[1])] = value;
            if (H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0 || H5Sclose(space) < 0 ||
                H5Dclose(d) < 0 || H5Fclose(h5) < 0)
                throw std::runtime_error("setValue: cannot write " + file + ":" + dataset);
            describe(file + ": " + dataset + " row " + std::to_string(row) + " set to " + std::to_string(value));
        } else if (action == "readOnly") {
            b.readOnly = true;
            describe("case made unwritable (chmod -R a-w)");
        } else if (action == "fileLimit") {
            b.fileLimit = std::stoull(next(action));
            describe("disk full: writes fail beyond " + std::to_string(b.fileLimit) + " bytes per file");
        } else {
            throw std::runtime_error("unknown action '" + action + "' in '" + actions + "'");
        }
    }
    if (b.description.empty()) b.description = "none: the case as its base leaves it";
    if (b.readOnly) setWritable(caseDir, false);
    return b;
}

void makeWritable(const fs::path& caseDir)
{
    setWritable(caseDir, true);
}

RunResult runApplication(const std::string& application, const std::string& arguments,
                         const fs::path& caseDir, const Breakage& breakage)
{
    const fs::path out = caseDir.parent_path() / (application + ".stdout");
    const fs::path err = caseDir.parent_path() / (application + ".stderr");
    std::vector<std::string> argv;
    if (breakage.readOnly && ::geteuid() == 0) argv = {"unshare", "-U"};
    argv.push_back(std::string(SPH_BIN_DIR) + "/" + application);
    argv.push_back("-case");
    argv.push_back(caseDir.string());
    std::istringstream extra(arguments);
    for (std::string word; extra >> word;)
        argv.push_back(word);

    RunResult r;
    r.command = application + " -case <case>" + (arguments.empty() ? "" : " " + arguments);
    if (breakage.fileLimit > 0)
        r.command = "sh -c \"trap '' XFSZ; ulimit -f " + std::to_string(breakage.fileLimit / 512) + "; " +
                    r.command + "\"";

    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0) ::_exit(126);
        if (breakage.fileLimit > 0) {
            ::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{breakage.fileLimit, breakage.fileLimit};
            if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(126);
        }
        std::vector<char*> args;
        for (std::string& a : argv)
            args.push_back(a.data());
        args.push_back(nullptr);
        ::execvp(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error("waitpid failed");
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readFile(out);
    r.err = readFile(err);
    return r;
}

bool readOnlyWorks(const fs::path& scratch)
{
    // Under the same wrapper: a writable folder takes a file, a read-only one does not.
    const fs::path probe = scratch / "readOnlyProbe";
    fs::create_directories(probe / "closed");
    fs::permissions(probe / "closed", fs::perms::owner_read | fs::perms::owner_exec);
    const std::string command = std::string(::geteuid() == 0 ? "unshare -U " : "") + "sh -c 'touch " +
                                (probe / "open").string() + " && ! touch " +
                                (probe / "closed" / "x").string() + "' 2>/dev/null";
    const int status = std::system(command.c_str());
    fs::permissions(probe / "closed", fs::perms::owner_all);
    const bool works = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(probe / "open") &&
                       !fs::exists(probe / "closed" / "x");
    fs::remove_all(probe);
    return works;
}

} // namespace badInput
