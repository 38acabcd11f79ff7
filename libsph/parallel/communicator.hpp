// The ranks of a run (docs/parallel.md): MPI_COMM_WORLD in a `sphFoam -parallel` run of a build
// with MPI (CMake option SPH_WITH_MPI), a single rank otherwise. Only communicator.cpp sees MPI,
// so the numerics compile the same with and without it.
//
// Reductions are deterministic: every rank's contribution is gathered and combined in rank order
// on every rank, so a sum is the same number on every rank and in every run with the same rank
// count (MPI_Allreduce leaves the order to the library).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

class Communicator {
public:
    // One rank: every collective returns its own input.
    static Communicator serial() { return Communicator(false); }
    // Every rank of the MPI job; throws sph::Error in a build without MPI or before MpiSession.
    static Communicator world();

    [[nodiscard]] int rank() const { return rank_; }
    [[nodiscard]] int size() const { return size_; }
    [[nodiscard]] bool parallel() const { return size_ > 1; }
    // The ranks that share this rank's machine (its memory), this one included.
    [[nodiscard]] int ranksOnThisNode() const { return nodeSize_; }

    // Every rank's values, in rank order (each rank gives the same count).
    [[nodiscard]] std::vector<double> allGather(const std::vector<double>& values) const;
    [[nodiscard]] std::vector<std::int64_t> allGather(const std::vector<std::int64_t>& values) const;

    // Sums and maxima over the ranks, element by element, combined in rank order.
    [[nodiscard]] double sum(double value) const;
    [[nodiscard]] std::int64_t sum(std::int64_t value) const;
    [[nodiscard]] std::vector<double> sum(const std::vector<double>& values) const;
    [[nodiscard]] std::vector<std::int64_t> sum(const std::vector<std::int64_t>& values) const;
    [[nodiscard]] double max(double value) const;
    [[nodiscard]] std::vector<double> max(const std::vector<double>& values) const;
    [[nodiscard]] double min(double value) const;
    // True on every rank when it is true on any rank (an error on one rank stops all of them).
    [[nodiscard]] bool any(bool value) const;

    // Personalised all-to-all of bytes: outgoing[r] goes to rank r (outgoing.size() == size());
    // returns incoming[r], what rank r sent to this rank.
    [[nodiscard]] std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& outgoing) const;
    // The same when each rank knows what it receives (incomingBytes[r] from rank r): point to point
    // with the ranks that send or receive something only, one round.
    [[nodiscard]] std::vector<std::vector<char>> exchangeKnown(const std::vector<std::vector<char>>& outgoing,
                                                              const std::vector<std::size_t>& incomingBytes) const;
    // Rank `root`'s bytes on every rank.
    [[nodiscard]] std::vector<char> broadcast(std::vector<char> bytes, int root) const;
    // Every rank's bytes on rank `root` (empty elsewhere), in rank order.
    [[nodiscard]] std::vector<std::vector<char>> gather(const std::vector<char>& bytes, int root) const;

    // Bytes this process has sent to other ranks so far, and its rounds of communication (each
    // collective and each exchangeKnown one).
    [[nodiscard]] static std::uint64_t bytesSent();
    [[nodiscard]] static std::uint64_t communicationRounds();
    // Ends every rank of the job with `code` (an error that the other ranks cannot see).
    [[noreturn]] void abort(int code) const;

private:
    explicit Communicator(bool world);
    bool world_ = false;
    int rank_ = 0;
    int size_ = 1;
    int nodeSize_ = 1;
};

// MPI_Init_thread ... MPI_Finalize around a `-parallel` run (funneled: OpenMP threads inside each
// rank, MPI calls from the main thread only). available() is false in a build without MPI.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    [[nodiscard]] static bool available();
    // True between the MPI_Init of a session and its MPI_Finalize.
    [[nodiscard]] static bool active();
};

} // namespace sph
