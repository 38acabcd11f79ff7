// Reading the bad-input table (inputTable.hpp).
#include "inputTable.hpp"

#include <fstream>
#include <stdexcept>

namespace badInput {

namespace {

std::string trimmed(const std::string& text)
{
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

} // namespace

std::vector<Row> readTable(const std::filesystem::path& table)
{
    std::ifstream in(table);
    if (!in) throw std::runtime_error(table.string() + ": cannot read");
    std::vector<Row> rows;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        if (trimmed(text).empty() || trimmed(text)[0] == '#') continue;
        std::vector<std::string> fields;
        std::size_t start = 0;
        for (int k = 0; k < 5; ++k) {
            const std::size_t bar = text.find('|', start);
            if (bar == std::string::npos)
                throw std::runtime_error(table.string() + ":" + std::to_string(line) +
                                         ": expected 6 fields separated by '|'");
            fields.push_back(trimmed(text.substr(start, bar - start)));
            start = bar + 1;
        }
        fields.push_back(trimmed(text.substr(start)));
        Row row;
        row.name = fields[0];
        row.base = fields[1];
        const std::size_t space = fields[2].find(' ');
        row.application = fields[2].substr(0, space);
        row.arguments = space == std::string::npos ? "" : trimmed(fields[2].substr(space));
        row.breakage = fields[3];
        row.exitCode = std::stoi(fields[4]);
        row.message = fields[5];
        row.line = line;
        if (row.base != "fresh" && row.base != "setUp" && row.base != "run")
            throw std::runtime_error(table.string() + ":" + std::to_string(line) + ": base '" + row.base +
                                     "' is not fresh, setUp or run");
        rows.push_back(row);
    }
    return rows;
}

} // namespace badInput
