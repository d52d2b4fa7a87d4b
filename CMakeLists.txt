cmake_minimum_required(VERSION 3.25)
project(isphbs VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "ISPH with SFDI solid boundaries (ISPH_BS) coupled to Bullet rigid bodies")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ISPHBS_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(ISPHBS_BUILD_TESTS "Build the test suite" ON)
option(ISPHBS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ISPHBS_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; instruments everything)" OFF)

add_compile_options(-Wall -Wextra -Werror)
# GCC 12's -Wrestrict misfires on std::string concatenation at -O2/-O3 (GCC bug 105329);
# every other warning stays an error.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(ISPHBS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # The sanitizers' instrumentation makes GCC's -Wmaybe-uninitialized misfire inside the
  # standard library (std::regex's std::function states); the release build keeps it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

if(ISPHBS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISPHBS_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every library, and the sanitizers that turn bugs into findings.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- dependencies: Debian 12 packages only (README.md lists the apt line) ---
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# SuiteSparse 5.12 ships no CMake config.
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(isphbs_umfpack INTERFACE)
target_include_directories(isphbs_umfpack SYSTEM INTERFACE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(isphbs_umfpack INTERFACE ${UMFPACK_LIBRARY})
# Optional: hypre's BoomerAMG as a PPE preconditioner (Debian: libhypre-dev, which brings
# OpenMPI). On by default when found; the build without it is complete.
find_library(HYPRE_LIBRARY HYPRE)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
# The project is C++ only: MPI's C API through the CXX component, without the C++ bindings.
# MPI is looked for only with hypre present: OpenFOAM's Debian package (which the dam
# break's side-by-side script installs) brings Open MPI's runtime without its headers, and
# FindMPI then fails the whole configuration on its try_compile.
if(HYPRE_LIBRARY AND HYPRE_INCLUDE_DIR)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI QUIET COMPONENTS CXX)
endif()
if(HYPRE_LIBRARY AND HYPRE_INCLUDE_DIR AND MPI_CXX_FOUND)
  set(ISPHBS_HYPRE_FOUND ON)
else()
  set(ISPHBS_HYPRE_FOUND OFF)
endif()
# Not by default under the sanitizers: LeakSanitizer reports Open MPI's MPI_Init (~120 kB in
# ~3400 allocations never freed), which would fail the PPE tests of the asan preset.
set(ISPHBS_HYPRE_DEFAULT ${ISPHBS_HYPRE_FOUND})
if(ISPHBS_SANITIZE OR ISPHBS_BUILD_FUZZERS)
  set(ISPHBS_HYPRE_DEFAULT OFF)
endif()
option(ISPHBS_WITH_HYPRE "PPE preconditioner boomeramg (hypre's algebraic multigrid)" ${ISPHBS_HYPRE_DEFAULT})
if(ISPHBS_WITH_HYPRE)
  if(NOT ISPHBS_HYPRE_FOUND)
    message(FATAL_ERROR "ISPHBS_WITH_HYPRE=ON but hypre or MPI was not found (apt-get install -y libhypre-dev)")
  endif()
  add_library(isphbs_hypre INTERFACE)
  target_include_directories(isphbs_hypre SYSTEM INTERFACE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(isphbs_hypre INTERFACE ${HYPRE_LIBRARY} MPI::MPI_CXX)
  message(STATUS "hypre: ${HYPRE_LIBRARY} (PPE preconditioner boomeramg available)")
else()
  message(STATUS "hypre: not used (PPE preconditioner boomeramg unavailable)")
endif()

add_subdirectory(fluid)
add_subdirectory(bodies)
add_subdirectory(coupling)

if(ISPHBS_BUILD_TESTS OR ISPHBS_BUILD_FUZZERS)
  enable_testing()
endif()
if(ISPHBS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ISPHBS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
