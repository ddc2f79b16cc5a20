# deal.II-style tests (*.cc + *.output, .mpirun=N. variants, numdiff) in the
# module folders, GoogleTest unit tests in unit/, command-line checks in cli/.
if(TARGET dlmfd_lib_debug)
  set(TEST_LIBRARIES_DEBUG dlmfd_lib_debug)
endif()
if(TARGET dlmfd_lib_release)
  set(TEST_LIBRARIES_RELEASE dlmfd_lib_release)
endif()
set(TEST_TARGET dlmfd)
# deal_ii_pickup_tests() does not tell ctest that a .mpirun=N. test uses N
# cores; without it "ctest -j" runs it beside others and Open MPI's busy
# waiting on an oversubscribed machine makes everything several times slower.
function(dlmfd_reserve_mpi_processors)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test ${_tests})
    if(_test MATCHES "mpirun=([0-9]+)")
      set_tests_properties(${_test} PROPERTIES PROCESSORS ${CMAKE_MATCH_1})
    endif()
  endforeach()
endfunction()
foreach(_dir fe fd coupling particles solid simulation)
  add_subdirectory(${_dir})
endforeach()
add_subdirectory(unit)
add_subdirectory(cli)
