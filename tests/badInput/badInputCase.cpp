// One row of the bad-input table (badInput.table), run as its own CTest test:
//   badInputCase TABLE --prepare DIR prepare the cases the rows start from (a CTest fixture)
//   badInputCase TABLE NAME DIR      copy the row's case from DIR, break it, run the application, check
//                                    one stderr line matching the row's regex, the exit code,
//                                    and every file of the case unchanged; exit 0 pass, 1 fail,
//                                    77 skipped (CTest SKIP_RETURN_CODE)
//   badInputCase TABLE --markdown    every row (cases prepared in a temporary folder), printed as
//                                    the table of docs/badInput.md
#include "caseBreakers.hpp"
#include "folderSnapshot.hpp"
#include "inputTable.hpp"

#include <algorithm>
#include <iostream>
#include <regex>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace badInput;

namespace {

constexpr int skipped = 77;

struct Outcome {
    int code = 0; // 0 pass, 1 fail, 77 skipped
    std::vector<std::string> failures;
    RunResult run;
    Breakage breakage;
    std::string stderrLine; // with "<case>" for the case folder
};

// The case folder as "<case>", and a temporary's process id ("<file>.<pid>.tmp") as "<pid>", so
// that the messages are the same in every run.
std::string withCasePlaceholder(std::string text, const std::string& casePath)
{
    for (std::size_t at; (at = text.find(casePath)) != std::string::npos;)
        text.replace(at, casePath.size(), "<case>");
    static const std::regex temporary(R"(\.[0-9]+\.tmp\b)");
    return std::regex_replace(text, temporary, ".<pid>.tmp");
}

Outcome runRow(const Row& row, const fs::path& basesDir)
{
    const fs::path scratch =
        fs::temp_directory_path() / ("sphFoam-badInput-" + row.name + "-" + std::to_string(::getpid()));
    const fs::path caseDir = scratch / "tank2D";
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    Outcome o;
    copyBase(basesDir, row.base, caseDir);
    o.breakage = breakCase(caseDir, row.breakage, basesDir);
    if (o.breakage.readOnly && !readOnlyWorks(scratch)) {
        makeWritable(caseDir);
        fs::remove_all(scratch);
        o.code = skipped;
        o.failures.push_back(
            "SKIP: running as root and no user namespace (unshare -U) here, so a chmod -R a-w case "
            "stays writable for the application: nothing to test");
        return o;
    }
    const Snapshot before = takeSnapshot(caseDir);
    o.run = runApplication(row.application, row.arguments, caseDir, o.breakage);
    if (o.breakage.readOnly) makeWritable(caseDir);
    const std::vector<std::string> changed = changedFiles(before, takeSnapshot(caseDir));

    o.stderrLine = withCasePlaceholder(o.run.err, caseDir.string());
    if (!o.stderrLine.empty() && o.stderrLine.back() == '\n') o.stderrLine.pop_back();
    if (o.run.exitCode != row.exitCode)
        o.failures.push_back("exit code " + std::to_string(o.run.exitCode) + ", expected " +
                             std::to_string(row.exitCode));
    const auto lines = std::count(o.run.err.begin(), o.run.err.end(), '\n');
    if (lines != 1) o.failures.push_back(std::to_string(lines) + " lines on stderr, expected one");
    if (!std::regex_search(o.stderrLine, std::regex(row.message)))
        o.failures.push_back("the message does not match /" + row.message + "/");
    for (const std::string& c : changed)
        o.failures.push_back("already written: " + c);
    o.code = o.failures.empty() ? 0 : 1;
    if (o.code == 0)
        fs::remove_all(scratch);
    else
        o.failures.push_back("case kept in " + scratch.string());
    return o;
}

std::string markdownCell(std::string text)
{
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2)
        text.replace(at, 1, "\\|");
    return text;
}

// A code span, with double backticks around text that holds one.
std::string code(const std::string& text)
{
    const std::string fence = text.find('`') == std::string::npos ? "`" : "`` ";
    const std::string close = fence == "`" ? "`" : " ``";
    return fence + markdownCell(text) + close;
}

int runOne(const std::vector<Row>& rows, const std::string& name, const fs::path& basesDir)
{
    for (const Row& row : rows) {
        if (row.name != name) continue;
        const Outcome o = runRow(row, basesDir);
        std::cout << "row " << row.name << " (table line " << row.line << "): " << o.breakage.description
                  << "\n"
                  << "command: " << o.run.command << "\nexit code: " << o.run.exitCode
                  << "\nstderr: " << o.stderrLine << "\n";
        if (o.code != 0) std::cout << "stdout:\n" << o.run.out;
        for (const std::string& f : o.failures)
            std::cout << (o.code == skipped ? "" : "FAIL: ") << f << "\n";
        if (o.code == 0) std::cout << "PASS\n";
        return o.code;
    }
    std::cerr << "badInputCase: no row '" << name << "' in the table\n";
    return 2;
}

int printMarkdown(const std::vector<Row>& rows)
{
    const fs::path basesDir =
        fs::temp_directory_path() / ("sphFoam-badInput-bases-" + std::to_string(::getpid()));
    prepareBases(basesDir);
    std::cout << "| # | application | base | broken input | message (stderr) | exit |\n"
                 "| --- | --- | --- | --- | --- | --- |\n";
    int failed = 0, n = 0;
    for (const Row& row : rows) {
        const Outcome o = runRow(row, basesDir);
        failed += o.code == 1 ? 1 : 0;
        std::cout << "| " << ++n << " | " << code(o.run.command) << " | " << row.base << " | "
                  << markdownCell(o.breakage.description) << " | "
                  << (o.code == skipped ? "(skipped)" : code(o.stderrLine)) << " | " << o.run.exitCode
                  << (o.code == 1 ? " **FAILS**" : "") << " |\n";
    }
    fs::remove_all(basesDir);
    return failed == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv)
{
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.size() == 3 && args[1] == "--prepare") {
            prepareBases(args[2]);
            return 0;
        }
        if (args.size() == 2 && args[1] == "--markdown") return printMarkdown(readTable(args[0]));
        if (args.size() == 3) return runOne(readTable(args[0]), args[1], args[2]);
    } catch (const std::exception& e) {
        std::cerr << "badInputCase: " << e.what() << "\n";
        return 2;
    }
    std::cerr << "usage: badInputCase TABLE --prepare DIR | badInputCase TABLE NAME DIR | badInputCase TABLE "
                 "--markdown\n";
    return 2;
}
