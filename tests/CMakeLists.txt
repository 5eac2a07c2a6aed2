find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file; every <block>/*_test.cpp here is a GoogleTest under ctest
# (cli/ holds the command line's).
function(uuvtrack_test name source)
  add_executable(${name} ${source})
  # Tests may reach the implementation headers (src/<block>/) and the shared support (support/).
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE uuvtrack::uuvtrack GTest::gtest GTest::gtest_main fmt::fmt)
  target_compile_options(${name} PRIVATE ${UUVTRACK_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    UUVTRACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    UUVTRACK_CLI="$<TARGET_FILE:uuvtrack_cli>"
    UUVTRACK_SANITIZED=$<BOOL:${UUVTRACK_SANITIZE}>)  # 1 in the ASan + UBSan build
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS test_sources)
  get_filename_component(name ${source} NAME_WE)
  # The sanitizers replace operator new themselves: the counting allocator cannot run there.
  if(UUVTRACK_SANITIZE AND (name STREQUAL "allocation_test" OR name STREQUAL "plant_no_heap_test"))
    continue()
  endif()
  uuvtrack_test(${name} ${source})
endforeach()
# GCC 12 misreads malloc/free inside a replaced operator new/delete as a mismatch.
foreach(counting allocation_test plant_no_heap_test)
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
