// Communicator and MpiSession with MPI (SPH_WITH_MPI) or as a single rank.
#include "parallel/communicator.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cstdlib>

#if SPH_WITH_MPI
#include <mpi.h>
#endif

namespace sph {

namespace {
bool sessionActive = false;
std::uint64_t sent = 0;    // MPI calls come from one thread (funneled)
std::uint64_t calls = 0;

template <class T> std::vector<T> combine(const std::vector<T>& gathered, std::size_t count, int ranks, bool takeMax)
{
    std::vector<T> out(gathered.begin(), gathered.begin() + static_cast<std::ptrdiff_t>(count));
    for (int r = 1; r < ranks; ++r)
        for (std::size_t k = 0; k < count; ++k) {
            const T v = gathered[static_cast<std::size_t>(r) * count + k];
            out[k] = takeMax ? std::max(out[k], v) : out[k] + v;
        }
    return out;
}
} // namespace

bool MpiSession::available() { return SPH_WITH_MPI != 0; }
std::uint64_t Communicator::bytesSent() { return sent; }
std::uint64_t Communicator::communicationRounds() { return calls; }
bool MpiSession::active() { return sessionActive; }

#if SPH_WITH_MPI

MpiSession::MpiSession(int& argc, char**& argv)
{
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    // An error on one rank must end the job, not leave the others waiting in a collective.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
    sessionActive = true;
}

MpiSession::~MpiSession()
{
    sessionActive = false;
    MPI_Finalize();
}

Communicator::Communicator(bool world) : world_(world)
{
    if (!world_) return;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &nodeSize_);
    MPI_Comm_free(&node);
}

Communicator Communicator::world()
{
    if (!sessionActive) throw Error("Communicator::world: MPI is not initialised (no MpiSession)");
    return Communicator(true);
}

std::vector<double> Communicator::allGather(const std::vector<double>& values) const
{
    if (!world_) return values;
    std::vector<double> out(values.size() * static_cast<std::size_t>(size_));
    sent += values.size() * sizeof(double) * std::uint64_t(size_ - 1);
    ++calls;
    MPI_Allgather(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, out.data(), static_cast<int>(values.size()),
                  MPI_DOUBLE, MPI_COMM_WORLD);
    return out;
}

std::vector<std::int64_t> Communicator::allGather(const std::vector<std::int64_t>& values) const
{
    if (!world_) return values;
    std::vector<std::int64_t> out(values.size() * static_cast<std::size_t>(size_));
    sent += values.size() * sizeof(std::int64_t) * std::uint64_t(size_ - 1);
    ++calls;
    MPI_Allgather(values.data(), static_cast<int>(values.size()), MPI_INT64_T, out.data(),
                  static_cast<int>(values.size()), MPI_INT64_T, MPI_COMM_WORLD);
    return out;
}

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& outgoing) const
{
    if (static_cast<int>(outgoing.size()) != size_)
        throw Error("Communicator::exchange: " + std::to_string(outgoing.size()) + " buffers for " +
                    std::to_string(size_) + " ranks");
    if (!world_) return outgoing;
    const auto n = static_cast<std::size_t>(size_);
    std::vector<int> sendCounts(n), recvCounts(n), sendOffsets(n), recvOffsets(n);
    for (std::size_t r = 0; r < n; ++r) {
        sendCounts[r] = static_cast<int>(outgoing[r].size());
        if (int(r) != rank_) sent += outgoing[r].size();
    }
    ++calls;
    MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<char> send, recv;
    int sendTotal = 0, recvTotal = 0;
    for (std::size_t r = 0; r < n; ++r) {
        sendOffsets[r] = sendTotal;
        recvOffsets[r] = recvTotal;
        sendTotal += sendCounts[r];
        recvTotal += recvCounts[r];
    }
    send.reserve(static_cast<std::size_t>(sendTotal));
    for (const auto& b : outgoing) send.insert(send.end(), b.begin(), b.end());
    recv.resize(static_cast<std::size_t>(recvTotal));
    ++calls;
    MPI_Alltoallv(send.data(), sendCounts.data(), sendOffsets.data(), MPI_CHAR, recv.data(), recvCounts.data(),
                  recvOffsets.data(), MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::vector<char>> incoming(n);
    for (std::size_t r = 0; r < n; ++r)
        incoming[r].assign(recv.begin() + recvOffsets[r], recv.begin() + recvOffsets[r] + recvCounts[r]);
    return incoming;
}

std::vector<std::vector<char>> Communicator::exchangeKnown(const std::vector<std::vector<char>>& outgoing,
                                                          const std::vector<std::size_t>& incomingBytes) const
{
    if (static_cast<int>(outgoing.size()) != size_ || static_cast<int>(incomingBytes.size()) != size_)
        throw Error("Communicator::exchangeKnown: " + std::to_string(outgoing.size()) + " buffers and " +
                    std::to_string(incomingBytes.size()) + " sizes for " + std::to_string(size_) + " ranks");
    if (!world_) return outgoing;
    const auto n = static_cast<std::size_t>(size_);
    std::vector<std::vector<char>> incoming(n);
    std::vector<MPI_Request> requests;
    requests.reserve(2 * n);
    constexpr int tag = 27;
    for (std::size_t r = 0; r < n; ++r) {
        if (int(r) == rank_ || incomingBytes[r] == 0) continue;
        incoming[r].resize(incomingBytes[r]);
        requests.emplace_back();
        MPI_Irecv(incoming[r].data(), static_cast<int>(incomingBytes[r]), MPI_CHAR, int(r), tag, MPI_COMM_WORLD,
                  &requests.back());
    }
    for (std::size_t r = 0; r < n; ++r) {
        if (int(r) == rank_ || outgoing[r].empty()) continue;
        sent += outgoing[r].size();
        requests.emplace_back();
        MPI_Isend(outgoing[r].data(), static_cast<int>(outgoing[r].size()), MPI_CHAR, int(r), tag, MPI_COMM_WORLD,
                  &requests.back());
    }
    ++calls;
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    incoming[std::size_t(rank_)] = outgoing[std::size_t(rank_)];
    return incoming;
}

std::vector<char> Communicator::broadcast(std::vector<char> bytes, int root) const
{
    if (!world_) return bytes;
    long long size = static_cast<long long>(bytes.size());
    ++calls;
    MPI_Bcast(&size, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD);
    bytes.resize(static_cast<std::size_t>(size));
    if (rank_ == root) sent += bytes.size() * std::uint64_t(size_ - 1);
    ++calls;
    MPI_Bcast(bytes.data(), static_cast<int>(size), MPI_CHAR, root, MPI_COMM_WORLD);
    return bytes;
}

std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& bytes, int root) const
{
    if (!world_) return {bytes};
    const auto n = static_cast<std::size_t>(size_);
    int count = static_cast<int>(bytes.size());
    if (rank_ != root) sent += bytes.size();
    std::vector<int> counts(n), offsets(n);
    ++calls;
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, root, MPI_COMM_WORLD);
    std::vector<char> all;
    int total = 0;
    if (rank_ == root) {
        for (std::size_t r = 0; r < n; ++r) {
            offsets[r] = total;
            total += counts[r];
        }
        all.resize(static_cast<std::size_t>(total));
    }
    ++calls;
    MPI_Gatherv(bytes.data(), count, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, root, MPI_COMM_WORLD);
    std::vector<std::vector<char>> out;
    if (rank_ != root) return out;
    out.resize(n);
    for (std::size_t r = 0; r < n; ++r) out[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
    return out;
}

void Communicator::abort(int code) const
{
    if (world_) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

#else

MpiSession::MpiSession(int&, char**&) { throw Error("this build of sphFoam has no MPI (configure with -DSPH_WITH_MPI=ON)"); }
MpiSession::~MpiSession() = default;

Communicator::Communicator(bool world) : world_(world) {}

Communicator Communicator::world()
{
    throw Error("this build of sphFoam has no MPI (configure with -DSPH_WITH_MPI=ON)");
}

std::vector<double> Communicator::allGather(const std::vector<double>& values) const { return values; }
std::vector<std::int64_t> Communicator::allGather(const std::vector<std::int64_t>& values) const { return values; }

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& outgoing) const
{
    if (outgoing.size() != 1)
        throw Error("Communicator::exchange: " + std::to_string(outgoing.size()) + " buffers for 1 rank");
    return outgoing;
}
std::vector<std::vector<char>> Communicator::exchangeKnown(const std::vector<std::vector<char>>& outgoing,
                                                          const std::vector<std::size_t>&) const
{
    return exchange(outgoing);
}
std::vector<char> Communicator::broadcast(std::vector<char> bytes, int) const { return bytes; }
std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& bytes, int) const { return {bytes}; }
void Communicator::abort(int code) const { std::exit(code); }

#endif

double Communicator::sum(double value) const { return sum(std::vector<double>{value})[0]; }
std::int64_t Communicator::sum(std::int64_t value) const { return sum(std::vector<std::int64_t>{value})[0]; }

std::vector<double> Communicator::sum(const std::vector<double>& values) const
{
    if (!parallel()) return values;
    return combine(allGather(values), values.size(), size_, false);
}

std::vector<std::int64_t> Communicator::sum(const std::vector<std::int64_t>& values) const
{
    if (!parallel()) return values;
    return combine(allGather(values), values.size(), size_, false);
}

double Communicator::max(double value) const
{
    if (!parallel()) return value;
    return combine(allGather(std::vector<double>{value}), 1, size_, true)[0];
}

std::vector<double> Communicator::max(const std::vector<double>& values) const
{
    if (!parallel()) return values;
    return combine(allGather(values), values.size(), size_, true);
}

double Communicator::min(double value) const { return -max(-value); }

bool Communicator::any(bool value) const { return sum(std::int64_t(value ? 1 : 0)) > 0; }

} // namespace sph
