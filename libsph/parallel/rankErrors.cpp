// Errors of one rank on every rank (rankErrors.hpp).
#include "parallel/rankErrors.hpp"

#include "core/error.hpp"

#include <string>
#include <vector>

namespace sph {

namespace {

std::string failureOf(const std::function<void()>& body)
{
    try {
        body();
    } catch (const std::exception& e) {
        const std::string text = e.what();
        return text.empty() ? "unknown error" : text;
    }
    return {};
}

} // namespace

void onFirstRank(const Communicator& comm, const std::function<void()>& body)
{
    if (!comm.parallel()) {
        body();
        return;
    }
    const std::string failure = comm.rank() == 0 ? failureOf(body) : std::string();
    const std::vector<char> text = comm.broadcast(std::vector<char>(failure.begin(), failure.end()), 0);
    if (!text.empty()) throw Error(std::string(text.begin(), text.end()));
}

void onEveryRank(const Communicator& comm, const std::function<void()>& body)
{
    if (!comm.parallel()) {
        body();
        return;
    }
    const std::string failure = failureOf(body);
    const double first = comm.min(failure.empty() ? double(comm.size()) : double(comm.rank()));
    if (first >= comm.size()) return;
    const int root = static_cast<int>(first);
    const std::vector<char> text = comm.broadcast(std::vector<char>(failure.begin(), failure.end()), root);
    throw Error("rank " + std::to_string(root) + ": " + std::string(text.begin(), text.end()));
}

} // namespace sph
