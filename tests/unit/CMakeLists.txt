# GoogleTest unit tests of the pieces below the solvers (parameters, input
# errors, tables, the oscillation monitor, the collocation-element geometry, the Lagrangian mesh motion, the collision forces, the neighbour list, random suspensions, the profile regions, the Brownian random force, the fast diagonalisation). One executable; each TEST is its own ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(unit_tests main.cc test_parameters.cc test_csv_table.cc test_oscillation_monitor.cc test_collocation_elements.cc
               test_lagrangian_mesh.cc test_collisions.cc test_checkpoint.cc test_profile.cc test_brownian.cc
               test_fast_diagonalisation.cc test_soft_contact.cc test_spheres.cc
               test_sphere_contact.cc)
target_link_libraries(unit_tests ${DLMFD_LIB} GTest::gtest)
# the shipped calibration, for the test that carries one of its radii to another
target_compile_definitions(unit_tests PRIVATE DLMFD_RESOLVED_LUBRICATION_TABLE="${CMAKE_SOURCE_DIR}/data/resolved_lubrication.csv")
deal_ii_setup_target(unit_tests ${DLMFD_BUILD_TYPE_FOR_EXE})
gtest_discover_tests(unit_tests TEST_PREFIX "unit." WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
