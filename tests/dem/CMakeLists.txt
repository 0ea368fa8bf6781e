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
