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

# Where the program looks for cases/ when no --cases option is given.
set(TRIBO_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(cases)
add_subdirectory(dem)
add_subdirectory(bench)
add_subdirectory(verify)
add_subdirectory(reduced)
add_subdirectory(plots)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
