// Catch2 runner for the decomposed-DEM tests: every rank runs every test;
// the tests compare gathered results, which are the same on every rank, so
// every rank reaches the same verdict (and no rank waits in a collective
// call that another has left).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "decompositionTest.hpp"

#include <mpi.h>

std::shared_ptr<dem::MpiCommunicator> demTestCommunicator;

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    demTestCommunicator = std::make_shared<dem::MpiCommunicator>();
    Catch::Session session;
    int code = session.applyCommandLine(argc, argv);
    if (code == 0)
    {
        code = session.run();
    }
    int worst = code;
    MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    demTestCommunicator.reset();
    MPI_Finalize();
    return worst;
}
