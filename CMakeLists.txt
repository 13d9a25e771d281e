cmake_minimum_required(VERSION 3.22)
project(ricecal VERSION 0.1.0 LANGUAGES CXX)

# ricecal: calibration of DEM crop-plant models (see ../shared/DESIGN.md).
# One library per top-level folder; dependencies point one way:
#   calibration -> sims -> core,  calibration -> doe.
# Target lists are explicit (no globbing): a file is part of the build only if
# a CMakeLists.txt names it.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RICECAL_WERROR "Treat warnings in ricecal's own code as errors" ON)
option(RICECAL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(RICECAL_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies the sanitizers)" OFF)
option(RICECAL_NATIVE "Tune for the build machine (-march=native); off for portable binaries" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(OpenMP REQUIRED)
# The run store of calibration/runner: SQLite files keyed by xxHash content hashes.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(SQLite3 REQUIRED)
find_package(xxHash REQUIRED)
# MPI mode (`mpirun -n K ricecal run STUDY`): on by default when an MPI is
# installed (Debian: libopenmpi-dev openmpi-bin). The C API only.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(RICECAL_MPI "Distribute a study's runs over MPI ranks" ${MPI_CXX_FOUND})
if(RICECAL_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "RICECAL_MPI is on but no MPI was found: install libopenmpi-dev openmpi-bin, or -DRICECAL_MPI=OFF")
endif()
include(CTest)
include(Catch)

include(cmake/ricecal_warnings.cmake)

add_subdirectory(base)
add_subdirectory(core)
add_subdirectory(doe)
add_subdirectory(sims)
add_subdirectory(calibration)
add_subdirectory(tests)
if(RICECAL_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/ricecal_install.cmake)
