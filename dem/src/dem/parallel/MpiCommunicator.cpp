#include "dem/parallel/MpiCommunicator.hpp"

#include <hdf5.h>

#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace dem
{

namespace
{
void check(int code, const char* what)
{
    if (code != MPI_SUCCESS)
    {
        throw std::runtime_error
        (
            std::string("dem::MpiCommunicator: ") + what + " failed (MPI error "
          + std::to_string(code) + ")"
        );
    }
}

int count(std::size_t n)
{
    if (n > std::size_t(std::numeric_limits<int>::max()))
    {
        throw std::runtime_error("dem::MpiCommunicator: message over 2 GiB");
    }
    return int(n);
}
} // namespace


MpiCommunicator::MpiCommunicator(MPI_Comm comm)
{
    check(MPI_Comm_dup(comm, &comm_), "MPI_Comm_dup");
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
}


MpiCommunicator::~MpiCommunicator()
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && comm_ != MPI_COMM_NULL)
    {
        MPI_Comm_free(&comm_);
    }
}


void MpiCommunicator::allReduce
(
    void* values, std::size_t n, MPI_Datatype type, MPI_Op op
)
{
    check
    (
        MPI_Allreduce(MPI_IN_PLACE, values, count(n), type, op, comm_),
        "MPI_Allreduce"
    );
}


void MpiCommunicator::sum(double* values, std::size_t n)
{
    allReduce(values, n, MPI_DOUBLE, MPI_SUM);
}


void MpiCommunicator::min(double* values, std::size_t n)
{
    allReduce(values, n, MPI_DOUBLE, MPI_MIN);
}


void MpiCommunicator::max(double* values, std::size_t n)
{
    allReduce(values, n, MPI_DOUBLE, MPI_MAX);
}


void MpiCommunicator::sum(std::uint64_t* values, std::size_t n)
{
    allReduce(values, n, MPI_UINT64_T, MPI_SUM);
}


void MpiCommunicator::exchange
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv
)
{
    if (int(send.size()) != size_)
    {
        throw std::invalid_argument
        (
            "dem::MpiCommunicator::exchange: one buffer per rank expected"
        );
    }
    std::vector<int> sendCounts(size_), recvCounts(size_);
    std::vector<int> sendOffsets(size_), recvOffsets(size_);
    std::size_t total = 0;
    for (int r = 0; r < size_; ++r)
    {
        sendCounts[r] = count(send[r].size());
        sendOffsets[r] = count(total);
        total += send[r].size();
    }
    check
    (
        MPI_Alltoall
        (
            sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, comm_
        ),
        "MPI_Alltoall"
    );
    sendFlat_.resize(total);
    for (int r = 0; r < size_; ++r)
    {
        std::copy(send[r].begin(), send[r].end(), sendFlat_.begin() + sendOffsets[r]);
    }
    std::size_t recvTotal = 0;
    for (int r = 0; r < size_; ++r)
    {
        recvOffsets[r] = count(recvTotal);
        recvTotal += std::size_t(recvCounts[r]);
    }
    recvFlat_.resize(recvTotal);
    check
    (
        MPI_Alltoallv
        (
            sendFlat_.data(), sendCounts.data(), sendOffsets.data(), MPI_BYTE,
            recvFlat_.data(), recvCounts.data(), recvOffsets.data(), MPI_BYTE,
            comm_
        ),
        "MPI_Alltoallv"
    );
    recv.resize(std::size_t(size_));
    for (int r = 0; r < size_; ++r)
    {
        recv[r].assign
        (
            recvFlat_.begin() + recvOffsets[r],
            recvFlat_.begin() + recvOffsets[r] + recvCounts[r]
        );
    }
}


void MpiCommunicator::exchangeKnown
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv
)
{
    if (int(send.size()) != size_ || int(recv.size()) != size_)
    {
        throw std::invalid_argument
        (
            "dem::MpiCommunicator::exchangeKnown: one buffer per rank expected"
        );
    }
    constexpr int tag = 7301;
    requests_.clear();
    for (int r = 0; r < size_; ++r)
    {
        if (!recv[r].empty())
        {
            requests_.emplace_back();
            check
            (
                MPI_Irecv
                (
                    recv[r].data(), count(recv[r].size()), MPI_BYTE, r, tag,
                    comm_, &requests_.back()
                ),
                "MPI_Irecv"
            );
        }
        if (!send[r].empty())
        {
            requests_.emplace_back();
            check
            (
                MPI_Isend
                (
                    send[r].data(), count(send[r].size()), MPI_BYTE, r, tag,
                    comm_, &requests_.back()
                ),
                "MPI_Isend"
            );
        }
    }
    check
    (
        MPI_Waitall(int(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE),
        "MPI_Waitall"
    );
}


std::vector<std::vector<char>> MpiCommunicator::allGather
(
    const std::vector<char>& mine
)
{
    const int n = count(mine.size());
    std::vector<int> counts(size_), offsets(size_);
    check
    (
        MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_),
        "MPI_Allgather"
    );
    std::size_t total = 0;
    for (int r = 0; r < size_; ++r)
    {
        offsets[r] = count(total);
        total += std::size_t(counts[r]);
    }
    recvFlat_.resize(total);
    check
    (
        MPI_Allgatherv
        (
            mine.data(), n, MPI_BYTE, recvFlat_.data(), counts.data(),
            offsets.data(), MPI_BYTE, comm_
        ),
        "MPI_Allgatherv"
    );
    std::vector<std::vector<char>> all(static_cast<std::size_t>(size_));
    for (int r = 0; r < size_; ++r)
    {
        all[r].assign
        (
            recvFlat_.begin() + offsets[r],
            recvFlat_.begin() + offsets[r] + counts[r]
        );
    }
    return all;
}

std::int64_t MpiCommunicator::parallelFileAccess() const
{
#ifdef H5_HAVE_PARALLEL
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl < 0 || H5Pset_fapl_mpio(fapl, comm_, MPI_INFO_NULL) < 0)
    {
        if (fapl >= 0)
        {
            H5Pclose(fapl);
        }
        return -1;
    }
    return fapl;
#else
    return -1;
#endif
}

} // namespace dem
