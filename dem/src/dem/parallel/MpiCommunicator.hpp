// MpiCommunicator: dem::Communicator over an MPI communicator (library
// demmpi). The caller initialises and finalises MPI; the communicator is
// duplicated, so that libdem's messages never meet the caller's.
#pragma once

#include "dem/parallel/Communicator.hpp"

#include <mpi.h>

namespace dem
{

class MpiCommunicator : public Communicator
{
public:
    explicit MpiCommunicator(MPI_Comm comm = MPI_COMM_WORLD);
    ~MpiCommunicator() override;

    MpiCommunicator(const MpiCommunicator&) = delete;
    MpiCommunicator& operator=(const MpiCommunicator&) = delete;

    int rank() const override { return rank_; }
    int size() const override { return size_; }

    void sum(double* values, std::size_t n) override;
    void min(double* values, std::size_t n) override;
    void max(double* values, std::size_t n) override;
    void sum(std::uint64_t* values, std::size_t n) override;

    void exchange
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& recv
    ) override;

    void exchangeKnown
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& recv
    ) override;

    std::vector<std::vector<char>> allGather
    (
        const std::vector<char>& mine
    ) override;

    //- With parallel HDF5: H5Pset_fapl_mpio on this communicator
    std::int64_t parallelFileAccess() const override;

    MPI_Comm comm() const { return comm_; }

private:
    //- In-place MPI_Allreduce of n values
    void allReduce(void* values, std::size_t n, MPI_Datatype type, MPI_Op op);

    MPI_Comm comm_ = MPI_COMM_NULL;
    int rank_ = 0, size_ = 1;
    std::vector<char> sendFlat_, recvFlat_;
    std::vector<MPI_Request> requests_;
};

} // namespace dem
