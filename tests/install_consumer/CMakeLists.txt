# A project outside uuvtrack's tree that uses an installed uuvtrack, as a user's would; built by
# tests/io/install_test.cpp against a temporary install (docs/cmake-package.md).
cmake_minimum_required(VERSION 3.25)
project(uuvtrack_install_consumer LANGUAGES CXX)

# The version asked for: tests/io/install_test.cpp passes the library's major.minor (and, to
# see it refused, an older one); a user would write e.g. find_package(uuvtrack 0.3 REQUIRED).
set(UUVTRACK_WANTED_VERSION "" CACHE STRING "the uuvtrack version to ask find_package for")
find_package(uuvtrack ${UUVTRACK_WANTED_VERSION} REQUIRED)

add_executable(uuvtrack_consumer main.cpp)
# C++20, the include directory and Eigen all come with the imported target.
target_link_libraries(uuvtrack_consumer PRIVATE uuvtrack::uuvtrack)
