# Catch2 v2 (Debian's catch2 package) unit and physics tests of libdem
find_path(CATCH2_INCLUDE_DIR catch2/catch.hpp REQUIRED)

add_executable(demTests
    main.cpp
    testContact.cpp
    testBond.cpp
    testBondStore.cpp
    testFlatJoint.cpp
    testBondStrength.cpp
    testNeighbour.cpp
    testWorld.cpp
    testStateFile.cpp
    testGenesis.cpp
    testMicrocracks.cpp
    testLabTest.cpp
    testCorrelations.cpp
    testRockPermeability.cpp
    testFluidProperties.cpp
    testBoreExposure.cpp
)
target_include_directories(demTests PRIVATE ${CATCH2_INCLUDE_DIR})
# The drag laws and fluid properties: pure headers of the coupling layer,
# tested without OpenFOAM
target_include_directories(demTests PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/../../coupling/correlations)
target_link_libraries(demTests PRIVATE dem)

add_test(NAME demUnit COMMAND demTests "[unit]")
add_test(NAME demPhysics COMMAND demTests "[physics]")

# A bonded lattice with a planar crack of known aperture, for the
# parallel-plate flow test (tests/cases/parallelPlate)
add_executable(latticeCrackSample latticeCrackSample.cpp)
target_link_libraries(latticeCrackSample PRIVATE dem)

# The decomposed DEM against the serial one, on 1, 2 and 3 ranks
if(TARGET demmpi)
    add_executable(demMpiTests mpi/main.cpp mpi/testDecomposition.cpp)
    target_include_directories(demMpiTests PRIVATE ${CATCH2_INCLUDE_DIR})
    target_link_libraries(demMpiTests PRIVATE demmpi)
    foreach(np 1 2 3)
        add_test(NAME demMpi${np}
            COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np}
                    --oversubscribe $<TARGET_FILE:demMpiTests> "[mpi]")
        set_tests_properties(demMpi${np} PROPERTIES
            ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
            PROCESSORS ${np})
    endforeach()
endif()
