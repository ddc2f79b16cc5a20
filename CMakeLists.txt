# dlmfd: a DLM/FD solver for particulate flows with heat transfer, on deal.II.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

if(NOT DEAL_II_WITH_TRILINOS OR NOT DEAL_II_WITH_P4EST OR NOT DEAL_II_WITH_MPI)
  message(FATAL_ERROR "dlmfd needs deal.II configured with MPI, p4est and Trilinos.")
endif()

project(dlmfd CXX)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# The classes are templates on dim, instantiated for 2 and 3 in the one
# library; a case picks its dimension in the .prm (`set dimension`).

file(GLOB_RECURSE DLMFD_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*/*.cc)

# The method's own resolved near-contact resistance (bench/lubrication_calibration
# writes data/resolved_lubrication.csv), compiled in: the soft-contact model's
# lubrication correction subtracts it (particles/lubrication_correction.h).
set(DLMFD_RESOLVED_LUBRICATION ${CMAKE_SOURCE_DIR}/data/resolved_lubrication.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DLMFD_RESOLVED_LUBRICATION})
file(READ ${DLMFD_RESOLVED_LUBRICATION} DLMFD_RESOLVED_LUBRICATION_CSV)
configure_file(${CMAKE_SOURCE_DIR}/source/particles/resolved_lubrication_table.h.in
               ${CMAKE_BINARY_DIR}/generated/dlmfd/particles/resolved_lubrication_table.h @ONLY)

# SuiteSparse's KLU (Debian libsuitesparse-dev, which deal.II itself needs
# for UMFPACK) factorises the rank-local blocks of the multiplier Schur
# complements (coupling/local_direct_solver.h).
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)

# FFTW (Debian libfftw3-dev): the sine, cosine and Fourier transforms of the
# fast diagonalisation solves on the uniform box (mesh/fast_diagonalisation.h).
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)

# One project library, built once per build type; tests and the executable
# are thin clients of it.
if(CMAKE_BUILD_TYPE STREQUAL "DebugRelease")
  set(DLMFD_BUILD_TYPES DEBUG RELEASE)
else()
  string(TOUPPER "${CMAKE_BUILD_TYPE}" DLMFD_BUILD_TYPES)
endif()
foreach(_build ${DLMFD_BUILD_TYPES})
  string(TOLOWER ${_build} _b)
  set(_lib dlmfd_lib_${_b})
  add_library(${_lib} SHARED ${DLMFD_LIBRARY_SOURCES})
  target_include_directories(${_lib} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_include_directories(${_lib} PRIVATE ${KLU_INCLUDE_DIR} ${FFTW3_INCLUDE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${_lib} ${KLU_LIBRARY} ${FFTW3_LIBRARY})
  deal_ii_setup_target(${_lib} ${_build})
endforeach()

if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(DLMFD_LIB dlmfd_lib_debug)
else()
  set(DLMFD_LIB dlmfd_lib_release)
endif()
set(DLMFD_BUILD_TYPE_FOR_EXE RELEASE)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(DLMFD_BUILD_TYPE_FOR_EXE DEBUG)
endif()

add_executable(dlmfd ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(dlmfd ${DLMFD_LIB})
deal_ii_setup_target(dlmfd ${DLMFD_BUILD_TYPE_FOR_EXE})

enable_testing()
add_subdirectory(tests)
