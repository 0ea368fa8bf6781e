// Communicator: what a decomposed World needs from a message-passing
// library: its rank among the processes, reductions, and an all-to-all
// exchange of byte buffers. libdem itself does not depend on MPI; the MPI
// implementation is MpiCommunicator (library demmpi), and a test may
// supply its own.
//
// Every call is collective: every rank of the communicator makes it, in
// the same order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace dem
{

class Communicator
{
public:
    virtual ~Communicator() = default;

    virtual int rank() const = 0;
    virtual int size() const = 0;

    //- Element-wise reductions over the ranks, in place
    virtual void sum(double* values, std::size_t n) = 0;
    virtual void min(double* values, std::size_t n) = 0;
    virtual void max(double* values, std::size_t n) = 0;
    virtual void sum(std::uint64_t* values, std::size_t n) = 0;

    //- Is flag true on any rank?
    bool any(bool flag)
    {
        double v = flag ? 1.0 : 0.0;
        max(&v, 1);
        return v > 0.0;
    }

    //- send[r]: the bytes for rank r (size() buffers, empty ones too);
    //  recv[r] becomes the bytes rank r sent to this one
    virtual void exchange
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& recv
    ) = 0;

    //- The same when each rank knows what it receives: recv[r] is sized
    //  by the caller to the bytes rank r sends (0: nothing from r), and
    //  only ranks with something to send or receive take part (the
    //  ghosts' exchanges of a step, fixed between rebuilds). The default
    //  is exchange().
    virtual void exchangeKnown
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& recv
    )
    {
        std::vector<std::size_t> expected(recv.size());
        for (std::size_t r = 0; r < recv.size(); ++r)
        {
            expected[r] = recv[r].size();
        }
        exchange(send, recv);
        for (std::size_t r = 0; r < recv.size(); ++r)
        {
            if (recv[r].size() != expected[r])
            {
                throw std::runtime_error("dem::Communicator: unexpected message size");
            }
        }
    }

    //- Every rank's bytes, in rank order, on every rank
    virtual std::vector<std::vector<char>> allGather
    (
        const std::vector<char>& mine
    ) = 0;

    //- A new HDF5 file-access property list (an hid_t) for a file that
    //  every rank of this communicator opens together (MPI-IO), which the
    //  caller closes; or -1 when there is none (HDF5 built without MPI, or
    //  a communicator without MPI): the state file is then gathered and
    //  written by rank 0 alone
    virtual std::int64_t parallelFileAccess() const { return -1; }
};


//- Append trivially copyable values to a byte buffer, and read them back
//  in the same order
class ByteWriter
{
public:
    explicit ByteWriter(std::vector<char>& buffer) : b_(buffer) {}

    template<class T>
    void put(const T& value)
    {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        const std::size_t at = b_.size();
        b_.resize(at + sizeof(T));
        std::memcpy(b_.data() + at, &value, sizeof(T));
    }

private:
    std::vector<char>& b_;
};


class ByteReader
{
public:
    explicit ByteReader(const std::vector<char>& buffer) : b_(buffer) {}

    template<class T>
    T get()
    {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        if (at_ + sizeof(T) > b_.size())
        {
            throw std::runtime_error("dem::ByteReader: message too short");
        }
        T value;
        std::memcpy(&value, b_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return value;
    }

    bool done() const { return at_ == b_.size(); }

private:
    const std::vector<char>& b_;
    std::size_t at_ = 0;
};

} // namespace dem
