# The Python package: the pybind11 extension uuvtrack._uuvtrack plus the pure-Python files
# of python/uuvtrack/, assembled in ${CMAKE_BINARY_DIR}/python/uuvtrack/ so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import uuvtrack"
# works straight after `cmake --build build`. Nothing is written into the source tree.
# `cmake --install build --component python` copies the same package to
# ${CMAKE_INSTALL_PREFIX}/${UUVTRACK_PYTHON_INSTALL_DIR} (see README.md, section "Python").

# Debian's interpreter by default: it is the one with numpy, pytest and matplotlib, and a
# pyenv `python3` that comes first on PATH has none of them. -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the extension is built for")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR
    "The Python extension needs Python 3 development files and pybind11 "
    "(Debian: apt-get install python3-dev pybind11-dev python3-numpy). "
    "Or configure with -DUUVTRACK_BUILD_PYTHON=OFF to build without it.")
endif()

set(UUVTRACK_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/uuvtrack)

# One source per block of the library (src/bindings.h) and module.cpp, which calls them.
file(GLOB uuvtrack_binding_sources LIST_DIRECTORIES false CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (the core library is not built with it, so it would only slow the link).
pybind11_add_module(_uuvtrack NO_EXTRAS ${uuvtrack_binding_sources})
target_link_libraries(_uuvtrack PRIVATE uuvtrack::uuvtrack)
target_compile_options(_uuvtrack PRIVATE ${UUVTRACK_WARNINGS})
# A unity build from scratch (UUVTRACK_UNITY_BUILD): pybind11 is instantiated once per group of files.
set_target_properties(_uuvtrack PROPERTIES UNITY_BUILD ${UUVTRACK_UNITY_BUILD})
set_target_properties(_uuvtrack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${UUVTRACK_PYTHON_PACKAGE_DIR})

# The pure-Python modules, copied beside the extension whenever they change. (A file deleted
# from the source stays in the build copy until the build folder is cleaned.)
file(GLOB uuvtrack_python_sources LIST_DIRECTORIES false CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/uuvtrack/*.py)
set(uuvtrack_python_copies "")
foreach(source IN LISTS uuvtrack_python_sources)
  get_filename_component(name ${source} NAME)
  set(copy ${UUVTRACK_PYTHON_PACKAGE_DIR}/${name})
  add_custom_command(OUTPUT ${copy}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${copy}
                     DEPENDS ${source} VERBATIM)
  list(APPEND uuvtrack_python_copies ${copy})
endforeach()
add_custom_target(uuvtrack_python_package ALL DEPENDS ${uuvtrack_python_copies}
                  COMMENT "Python package uuvtrack -> ${UUVTRACK_PYTHON_PACKAGE_DIR}")
add_dependencies(_uuvtrack uuvtrack_python_package)

# Where the install puts the package: relative to the install prefix (or absolute). On
# Debian, <prefix>/lib/python3.X/dist-packages, which /usr/bin/python3 searches for the
# default prefix /usr/local; elsewhere site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE uuvtrack_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
if(uuvtrack_python_platlib MATCHES "dist-packages$")
  set(uuvtrack_python_site dist-packages)
else()
  set(uuvtrack_python_site site-packages)
endif()
set(UUVTRACK_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${uuvtrack_python_site}
    CACHE STRING "Where `cmake --install --component python` puts the uuvtrack package (relative to the prefix, or absolute)")
install(TARGETS _uuvtrack LIBRARY DESTINATION ${UUVTRACK_PYTHON_INSTALL_DIR}/uuvtrack COMPONENT python)
install(FILES ${uuvtrack_python_sources} DESTINATION ${UUVTRACK_PYTHON_INSTALL_DIR}/uuvtrack COMPONENT python)
