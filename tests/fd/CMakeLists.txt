include_directories(${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/tests)
deal_ii_pickup_tests(fd)
dlmfd_reserve_mpi_processors()
