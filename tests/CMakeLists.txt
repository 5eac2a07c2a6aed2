find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per block: every <block>/*_test.cpp here is a GoogleTest under ctest (cli/ holds
# the command line's). Grouping the files of a block keeps the links (and the sanitized build's)
# few: 16 executables for 72 files.
function(uuvtrack_test name)
  add_executable(${name} ${ARGN})
  # Tests may reach the implementation headers (src/<block>/) and the shared support (support/).
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE uuvtrack::uuvtrack GTest::gtest GTest::gtest_main fmt::fmt)
  # The tests' own code is glue around the library's (built optimised, as users get it): built
  # without optimisation it compiles in about half the time (controller_registry_test.cpp: 55 s
  # at -O3, 24 s at -O0 on a loaded machine), which is most of the test command's time. The
  # bit-for-bit tests compare the library's results with each other, or with header templates
  # whose IEEE operations no optimisation level changes (no fused multiply-add without -mfma).
  target_compile_options(${name} PRIVATE ${UUVTRACK_WARNINGS} -O0)
  target_compile_definitions(${name} PRIVATE
    UUVTRACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    UUVTRACK_CLI="$<TARGET_FILE:uuvtrack_cli>"
    UUVTRACK_SANITIZED=$<BOOL:${UUVTRACK_SANITIZE}>)  # 1 in the ASan + UBSan build
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${UUVTRACK_UNITY_BUILD})
endfunction()

# The headers nearly every test parses (GoogleTest, Eigen, the library's scenario and simulation),
# precompiled once and shared by the block executables (which have the same flags). Off by
# default under a compiler launcher: ccache does not cache a build that reads a precompiled
# header unless told to (its sloppiness settings), and a local build gains more from the cache.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(uuvtrack_test_pch_default OFF)
else()
  set(uuvtrack_test_pch_default ON)
endif()
option(UUVTRACK_TEST_PCH "Precompile the headers the tests share" ${uuvtrack_test_pch_default})
set(uuvtrack_test_headers_from "")
macro(uuvtrack_test_headers name)
  if(UUVTRACK_TEST_PCH)
    if(uuvtrack_test_headers_from)
      target_precompile_headers(${name} REUSE_FROM ${uuvtrack_test_headers_from})
    else()
      target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense>
        <cmath> <filesystem> <fstream> <random> <stdexcept> <string> <vector>
        <nlohmann/json.hpp> <uuvtrack/simulation/simulation.h> <uuvtrack/io/scenario_loader.h>)
      set(uuvtrack_test_headers_from ${name})
    endif()
  endif()
endmacro()

# These replace the global operator new to count allocations, which would count every other
# test's too: each stays an executable of its own. install_test installs the build (below).
set(standalone_tests allocation_test plant_no_heap_test trajectory_allocation_test install_test)
# The sanitizers replace operator new themselves: the counting allocators cannot run there.
set(counting_tests allocation_test plant_no_heap_test trajectory_allocation_test)

file(GLOB block_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(block IN LISTS block_folders)
  file(GLOB_RECURSE block_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${block}/*_test.cpp)
  set(grouped "")
  foreach(source IN LISTS block_sources)
    get_filename_component(name ${source} NAME_WE)
    if(name IN_LIST standalone_tests)
      if(NOT (UUVTRACK_SANITIZE AND name IN_LIST counting_tests))
        uuvtrack_test(${name} ${source})
      endif()
    else()
      list(APPEND grouped ${source})
    endif()
  endforeach()
  if(grouped)
    uuvtrack_test(${block}_tests ${grouped})
    uuvtrack_test_headers(${block}_tests)
  endif()
endforeach()
# GCC 12 misreads malloc/free inside a replaced operator new/delete as a mismatch.
foreach(counting IN LISTS counting_tests)
  if(TARGET ${counting})
    target_compile_options(${counting} PRIVATE -Wno-mismatched-new-delete)
  endif()
endforeach()
if(TARGET install_test)
  # install_test installs this build into a temporary prefix and builds tests/install_consumer
  # against it with the same CMake, generator and compiler.
  target_compile_definitions(install_test PRIVATE
    UUVTRACK_CMAKE_COMMAND="${CMAKE_COMMAND}"
    UUVTRACK_BINARY_DIR="${CMAKE_BINARY_DIR}"
    UUVTRACK_BUILD_CONFIG="$<CONFIG>"
    UUVTRACK_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
    UUVTRACK_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    UUVTRACK_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
endif()

# The blocks' include rules (scripts/check-layout; README.md, section Layout).
add_test(NAME layout_check COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-layout ${CMAKE_SOURCE_DIR})
