cmake_minimum_required(VERSION 3.25)
project(tribo VERSION 0.1.0 LANGUAGES CXX)

if(NOT DEFINED CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 20)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian 12 packages (see README.md for why each one is here).
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS unit_test_framework iostreams filesystem)
find_package(CLI11 REQUIRED CONFIG)   # libcli11-dev: argument parsing
find_package(toml11 REQUIRED CONFIG)  # libtoml11-dev: case and material files
find_package(fmt REQUIRED CONFIG)     # libfmt-dev: number formatting in tables

add_compile_options(-Wall -Wextra)

# The sanitizer tree (tools/bootstrap.sh --sanitize configures it into build-asan/): every
# program and test under AddressSanitizer and UndefinedBehaviorSanitizer, float-to-integer
# overflow included (not part of -fsanitize=undefined in GCC), stopping at the first report.
# -O1 -g (after the build type's flags, so it wins): compiles much faster than -O3 and keeps
# stack traces exact; frame pointers for ASan's fast unwinder. None of these flags changes
# floating-point results (no contraction, no fast-math), so the digest tests hold in both trees.
option(TRIBO_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TRIBO_SANITIZE)
  set(TRIBO_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_compile_options(${TRIBO_SANITIZER_FLAGS} -fno-omit-frame-pointer -O1 -g)
  # GCC's manual: sanitizers raise the rate of false-positive warnings, most notably
  # -Wmaybe-uninitialized. Here GCC 12 flags
  # std::function inside libstdc++'s std::regex (through CLI11's validators) as maybe
  # uninitialized in five files. The release tree keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(${TRIBO_SANITIZER_FLAGS})
endif()

# The LIGGGHTS engine (issue 16): libliggghts-dev (headers in /usr/include/liggghts, no CMake or
# pkg-config file) and MPI. Optional: without them tribo builds, and `--engine liggghts` says it
# is not available. LIGGGHTS is GPL-2+, so a tribo binary linked to it is GPL-bound.
option(TRIBO_WITH_LIGGGHTS "build the LIGGGHTS engine when libliggghts-dev and MPI are found" ON)
set(TRIBO_HAVE_LIGGGHTS OFF)
# Not in the sanitizer tree: the Debian MPI and LIGGGHTS libraries are not instrumented. That
# tree checks instead that `--engine liggghts` is refused clearly when the engine is absent.
if(TRIBO_WITH_LIGGGHTS AND NOT TRIBO_SANITIZE)
  find_package(MPI COMPONENTS CXX QUIET)
  find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h library.h PATH_SUFFIXES liggghts)
  find_library(LIGGGHTS_LIBRARY NAMES liggghts)
  if(MPI_CXX_FOUND AND LIGGGHTS_INCLUDE_DIR AND LIGGGHTS_LIBRARY)
    add_library(liggghts::liggghts UNKNOWN IMPORTED)
    # Imported, so its headers are system headers (they are not -Wextra clean). LAMMPS_SMALLBIG:
    # the integer sizes the Debian library was built with; OMPI_SKIP_MPICXX: no MPI C++ bindings.
    set_target_properties(liggghts::liggghts PROPERTIES
      IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
      INTERFACE_COMPILE_DEFINITIONS "LAMMPS_SMALLBIG;OMPI_SKIP_MPICXX=1"
      INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
    set(TRIBO_HAVE_LIGGGHTS ON)
    message(STATUS "LIGGGHTS engine: ${LIGGGHTS_LIBRARY}")
  else()
    message(STATUS "LIGGGHTS engine: not built (libliggghts-dev or MPI not found)")
  endif()
endif()

# Where the program looks for cases/ when no --cases option is given.
set(TRIBO_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(numerics)
add_subdirectory(input)
add_subdirectory(dem)
add_subdirectory(verify)
add_subdirectory(reduced)
add_subdirectory(separator)
add_subdirectory(plots)
add_subdirectory(io)
add_subdirectory(study)
add_subdirectory(bench)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
