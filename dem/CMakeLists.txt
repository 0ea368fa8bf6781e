# libdem: the bonded-particle DEM library of bpmFoam (no OpenFOAM).
#   cmake -S dem -B build/dem && cmake --build build/dem && ctest --test-dir build/dem
cmake_minimum_required(VERSION 3.16)
project(bpmFoamDem VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(BPMFOAM_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(BPMFOAM_TESTS "Build the Catch2 tests" ON)

add_library(dem SHARED
    src/dem/World.cpp
    src/dem/WorldDecomposition.cpp
    src/dem/BondStore.cpp
    src/dem/PairList.cpp
    src/dem/kernels/Integration.cpp
    src/dem/kernels/PairForces.cpp
    src/dem/kernels/PairForcesLanes.cpp
    src/dem/kernels/TimeStep.cpp
    src/dem/kernels/WallForces.cpp
    src/dem/procedures/Packing.cpp
    src/dem/procedures/Genesis.cpp
    src/dem/procedures/LabTest.cpp
    src/dem/procedures/Microcracks.cpp
    src/dem/analysis/Dui.cpp
    src/dem/neighbour/NeighbourSearch.cpp
    src/dem/io/StateFile.cpp
    src/dem/io/InstalledFile.cpp
)
# HDF5: the parallel (MPI-IO) build where there is one (Debian's
# libhdf5-openmpi-dev), so that the ranks of a decomposed World write one
# state file together; the serial build otherwise (the file is then
# gathered to rank 0). Both write the same layout.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI COMPONENTS C CXX)
target_include_directories(dem PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(dem PRIVATE ${HDF5_C_LIBRARIES})
if(HDF5_IS_PARALLEL)
    # hdf5.h then includes mpi.h
    if(NOT MPI_C_FOUND)
        message(FATAL_ERROR "parallel HDF5 found, but no MPI for its headers")
    endif()
    target_link_libraries(dem PRIVATE MPI::MPI_C)
endif()
message(STATUS "libdem: HDF5 ${HDF5_VERSION}, parallel: ${HDF5_IS_PARALLEL}")
target_include_directories(dem PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_compile_options(dem PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(BPMFOAM_NATIVE)
    target_compile_options(dem PRIVATE -march=native)
endif()
set_target_properties(dem PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_executable(bpmDemBench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/bpmDemBench.cpp)
target_link_libraries(bpmDemBench PRIVATE dem)
set_target_properties(bpmDemBench PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# demmpi: dem::MpiCommunicator, the MPI transport of a decomposed World
# (and, with parallel HDF5, its MPI-IO file access)
if(MPI_CXX_FOUND)
    add_library(demmpi SHARED src/dem/parallel/MpiCommunicator.cpp)
    target_link_libraries(demmpi PUBLIC dem MPI::MPI_CXX)
    target_include_directories(demmpi PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
    target_link_libraries(demmpi PRIVATE ${HDF5_C_LIBRARIES})
    target_compile_options(demmpi PRIVATE -Wall -Wextra -Wno-unused-parameter)
    set_target_properties(demmpi PROPERTIES
        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
    install(TARGETS demmpi LIBRARY DESTINATION lib)
    target_link_libraries(bpmDemBench PRIVATE demmpi)
    target_compile_definitions(bpmDemBench PRIVATE BPMFOAM_MPI=1)
endif()

install(TARGETS dem LIBRARY DESTINATION lib)
install(TARGETS bpmDemBench RUNTIME DESTINATION bin)

if(BPMFOAM_TESTS)
    enable_testing()
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../tests/dem
                     ${CMAKE_BINARY_DIR}/tests)
endif()
