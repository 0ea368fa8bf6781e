#pragma once

#include "dem/parallel/MpiCommunicator.hpp"

#include <memory>

//- MPI_COMM_WORLD, for the tests (main.cpp)
extern std::shared_ptr<dem::MpiCommunicator> demTestCommunicator;
