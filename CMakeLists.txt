cmake_minimum_required(VERSION 3.25)
project(uuvtrack VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the Python extension links the library
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(UUVTRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(UUVTRACK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(UUVTRACK_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(UUVTRACK_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; see scripts/fuzz)" OFF)
option(UUVTRACK_NATIVE "Optimise for this machine's processor (-march=native): faster, not portable"
       OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# NLopt (Debian libnlopt-cxx-dev): the tuner's optimisers (src/study/tuner.cpp).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)

# Unity build: the sources of the library, the tests (tests/CMakeLists.txt) and the Python
# extension (python/CMakeLists.txt) compiled in groups of 8 (CMake's UNITY_BUILD), so that the
# templates they share (Eigen, yaml-cpp, fmt) are parsed and instantiated once per group, not once
# per file: a fresh build takes much less CPU time (README, "Quick start"), an edit recompiles its
# group. On by default for a build from scratch (scripts/setup.sh, CI); off under a compiler
# launcher such as ccache, which caches file by file.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(uuvtrack_unity_default OFF)
else()
  set(uuvtrack_unity_default ON)
endif()
option(UUVTRACK_UNITY_BUILD "Compile the library's, tests' and bindings' sources in groups (a faster build from scratch)"
       ${uuvtrack_unity_default})
set(UUVTRACK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Werror)
if(UUVTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC's flow analysis sees through the sanitizers' instrumentation poorly and reports
  # maybe-uninitialized inside libstdc++ (std::function in <regex>, seen in CI); the normal
  # build keeps the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND UUVTRACK_WARNINGS -Wno-maybe-uninitialized)
  endif()
endif()
if(UUVTRACK_NATIVE)
  # Binaries for this processor only: its AVX2 and FMA where it has them. FMA changes the last
  # bits of results, not more (the paper regression holds). AVX-512 stays off: Eigen's 8-wide
  # packets gain nothing on 6-vectors, and GCC 12 reports false out-of-bounds reads in them.
  add_compile_options(-march=native -mno-avx512f)
endif()
if(UUVTRACK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "UUVTRACK_FUZZ needs clang: CXX=clang++ (scripts/fuzz does this)")
  endif()
  # Everything instrumented for libFuzzer's coverage and checked by ASan and UBSan; a UB
  # report stops the run (it is a finding).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Built-in copies of the paper's scenarios, vehicle and tables, so that `uuvtrack paper`
# runs anywhere on its defaults.
include(cmake/EmbedFiles.cmake)
embed_files(${CMAKE_BINARY_DIR}/generated/builtin_files.cpp
  scenarios/paper/condition1.yaml
  scenarios/paper/condition2.yaml
  scenarios/paper/condition3.yaml
  vehicles/paper-auv.yaml
  data/paper-tables.csv)

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE UUVTRACK_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
configure_file(cmake/version.cpp.in ${CMAKE_BINARY_DIR}/generated/version.cpp @ONLY)

# Every src/<block>/*.cpp is part of the library: adding a piece is adding its .h/.cpp pair
# (public header in include/uuvtrack/<block>/, private ones beside the sources in src/<block>/).
file(GLOB_RECURSE uuvtrack_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(uuvtrack
  ${uuvtrack_sources}
  ${CMAKE_BINARY_DIR}/generated/builtin_files.cpp
  ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_library(uuvtrack::uuvtrack ALIAS uuvtrack)
target_include_directories(uuvtrack PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The implementation headers (src/<block>/*.h): the library's own, never installed.
target_include_directories(uuvtrack PRIVATE ${CMAKE_SOURCE_DIR}/src)
# yaml-cpp is public: key_path.h and scenario_tree.h take and give YAML trees.
target_link_libraries(uuvtrack PUBLIC Eigen3::Eigen yaml-cpp
                               PRIVATE fmt::fmt nlohmann_json::nlohmann_json PkgConfig::MUPARSER
                                       PkgConfig::NLOPT)
target_compile_features(uuvtrack PUBLIC cxx_std_20)  # the headers need C++20: consumers get it too
# glibc's vector math library (libmvec, part of libc6) for the controllers' fractional powers
# (src/core/fractional_powers.cpp), on x86-64; elsewhere they are std::pow. Public: a static
# library's consumers link it too.
find_library(UUVTRACK_LIBMVEC mvec)
if(UUVTRACK_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(uuvtrack PUBLIC mvec)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/core/fractional_powers.cpp PROPERTIES
                              COMPILE_DEFINITIONS UUVTRACK_HAVE_LIBMVEC=1)
endif()
# The observer's update takes square roots lane by lane (double_pair.h): single instructions
# when sqrt need not set errno (nothing reads errno; the values are the same).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/control/laws/fdo.cpp PROPERTIES COMPILE_OPTIONS
                            -fno-math-errno)
# Four-double vectors (plant_lanes.h): GCC warns that, built without AVX, their calling
# convention differs from an AVX build's. The file's AVX2 and SSE2 lanes call the same template
# functions (paper_plant.h), which is safe only because every one of them is always inlined:
# an out-of-line copy shared by both would read the other's registers (GCC refuses to compile
# an always-inline function it cannot inline, so the rule holds at compile time).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/simulation/plant_lanes.cpp PROPERTIES COMPILE_OPTIONS
                            -Wno-psabi)
# The same for the laws in lanes (ntsmc_law.h's functions, always inlined), whose square roots
# need not set errno either (as the observer's, above).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/control/laws/ntsmc_batch.cpp
                            ${CMAKE_SOURCE_DIR}/src/control/laws/fdo_batch.cpp PROPERTIES
                            COMPILE_OPTIONS "-Wno-psabi;-fno-math-errno")
# And for every other file that includes src/model/lane_moves.h.
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/simulation/tracking_error_lanes.cpp
                            ${CMAKE_SOURCE_DIR}/src/simulation/observer_truth_lanes.cpp
                            ${CMAKE_SOURCE_DIR}/src/simulation/oscillator_lanes.cpp
                            ${CMAKE_SOURCE_DIR}/src/simulation/simulation_lanes.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-psabi)
target_compile_options(uuvtrack PRIVATE ${UUVTRACK_WARNINGS})
# In a unity build (UUVTRACK_UNITY_BUILD, above) the files with flags of their own compile alone,
# with their flags.
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/src/core/fractional_powers.cpp ${CMAKE_SOURCE_DIR}/src/control/laws/fdo.cpp
  ${CMAKE_SOURCE_DIR}/src/simulation/plant_lanes.cpp ${CMAKE_SOURCE_DIR}/src/control/laws/ntsmc_batch.cpp
  ${CMAKE_SOURCE_DIR}/src/control/laws/fdo_batch.cpp
  ${CMAKE_SOURCE_DIR}/src/simulation/tracking_error_lanes.cpp
  ${CMAKE_SOURCE_DIR}/src/simulation/observer_truth_lanes.cpp
  ${CMAKE_SOURCE_DIR}/src/simulation/oscillator_lanes.cpp
  ${CMAKE_SOURCE_DIR}/src/simulation/simulation_lanes.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(uuvtrack PROPERTIES UNITY_BUILD ${UUVTRACK_UNITY_BUILD})

set(uuvtrack_cli_sources apps/uuvtrack.cpp apps/progress.cpp apps/figures.cpp
                         apps/study_command.cpp apps/interrupt.cpp apps/tune_command.cpp
                         apps/compare_command.cpp apps/console_messages.cpp)
add_executable(uuvtrack_cli ${uuvtrack_cli_sources})
set_target_properties(uuvtrack_cli PROPERTIES OUTPUT_NAME uuvtrack)
target_link_libraries(uuvtrack_cli PRIVATE uuvtrack fmt::fmt CLI11::CLI11)
target_compile_options(uuvtrack_cli PRIVATE ${UUVTRACK_WARNINGS})
target_compile_definitions(uuvtrack_cli PRIVATE
  UUVTRACK_PYTHON_DIR="${CMAKE_SOURCE_DIR}/python")
# `mpirun -n P uuvtrack-mpi study ...` deals a study's run indices across the ranks
# (docs/studies.md): the same program built with MPI, beside uuvtrack, on the same library (so
# that turning it on builds seven more units, not the library again).
option(UUVTRACK_MPI "Also build uuvtrack-mpi, the program with MPI (Debian: libopenmpi-dev openmpi-bin)"
       OFF)
if(UUVTRACK_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_executable(uuvtrack_mpi ${uuvtrack_cli_sources})
  set_target_properties(uuvtrack_mpi PROPERTIES OUTPUT_NAME uuvtrack-mpi)
  target_link_libraries(uuvtrack_mpi PRIVATE uuvtrack fmt::fmt CLI11::CLI11 MPI::MPI_CXX)
  target_compile_options(uuvtrack_mpi PRIVATE ${UUVTRACK_WARNINGS})
  target_compile_definitions(uuvtrack_mpi PRIVATE
    UUVTRACK_PYTHON_DIR="${CMAKE_SOURCE_DIR}/python" UUVTRACK_MPI=1)
endif()

# Installing (docs/cmake-package.md): `cmake --install build --prefix P` puts the headers, the
# library and a CMake package into P, so that another project can
#   find_package(uuvtrack REQUIRED)  +  target_link_libraries(app PRIVATE uuvtrack::uuvtrack).
# Components: `library` (headers, library, package files), `cli` (the uuvtrack program),
# `python` (python/CMakeLists.txt). The program is not in the exported package: it is a tool, and
# leaving it out lets the library component be installed and used alone.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(UUVTRACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/uuvtrack)
install(TARGETS uuvtrack EXPORT uuvtrackTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT library)
install(TARGETS uuvtrack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
if(UUVTRACK_MPI)
  install(TARGETS uuvtrack_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT library)
install(EXPORT uuvtrackTargets NAMESPACE uuvtrack:: DESTINATION ${UUVTRACK_INSTALL_CMAKEDIR}
        COMPONENT library)
# The library is static by default (the Python extension embeds it and installs alone). A static
# library's private dependencies are still needed when the consumer links, so the package config
# finds them again (yaml-cpp, fmt, nlohmann_json, muParser through pkg-config); a shared build
# (-DBUILD_SHARED_LIBS=ON) carries them itself and the config then finds Eigen only.
get_target_property(uuvtrack_library_type uuvtrack TYPE)
if(uuvtrack_library_type STREQUAL "STATIC_LIBRARY")
  set(UUVTRACK_STATIC_LIBRARY ON)
else()
  set(UUVTRACK_STATIC_LIBRARY OFF)
endif()
configure_package_config_file(cmake/uuvtrackConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/uuvtrackConfig.cmake
  INSTALL_DESTINATION ${UUVTRACK_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/uuvtrackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/uuvtrackConfig.cmake
              ${CMAKE_BINARY_DIR}/generated/uuvtrackConfigVersion.cmake
        DESTINATION ${UUVTRACK_INSTALL_CMAKEDIR} COMPONENT library)

# examples/custom_controller.cpp: a controller of one's own, registered at run time.
option(UUVTRACK_BUILD_EXAMPLES "Build the C++ examples" ON)
if(UUVTRACK_BUILD_EXAMPLES)
  add_executable(custom_controller_example examples/custom_controller.cpp)
  target_link_libraries(custom_controller_example PRIVATE uuvtrack)
  target_compile_options(custom_controller_example PRIVATE ${UUVTRACK_WARNINGS})
endif()

if(UUVTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UUVTRACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(UUVTRACK_FUZZ)
  add_subdirectory(fuzz)
endif()

# The Python package (pybind11 extension + python/uuvtrack), see README.md, section "Python".
option(UUVTRACK_BUILD_PYTHON "Build the Python extension uuvtrack._uuvtrack (needs pybind11-dev, python3-dev)" ON)
if(UUVTRACK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
