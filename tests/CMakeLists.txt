# deal.II-style tests (*.cc + *.output, .mpirun=N. variants, numdiff) in the
# module folders, GoogleTest unit tests in unit/, command-line checks in cli/.
if(TARGET dlmfd_lib_debug)
  set(TEST_LIBRARIES_DEBUG dlmfd_lib_debug)
endif()
if(TARGET dlmfd_lib_release)
  set(TEST_LIBRARIES_RELEASE dlmfd_lib_release)
endif()
set(TEST_TARGET dlmfd)
foreach(_dir fe coupling particles simulation)
  add_subdirectory(${_dir})
endforeach()
add_subdirectory(unit)
add_subdirectory(cli)
