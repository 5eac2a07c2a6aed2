find_package(benchmark REQUIRED)

add_executable(uuvtrack_bench uuvtrack_bench.cpp)
target_link_libraries(uuvtrack_bench PRIVATE uuvtrack::uuvtrack benchmark::benchmark)
# The benchmarks time implementation pieces too (src/<block>/*.h: powers, lanes).
target_include_directories(uuvtrack_bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
# The BlueROV2 helix benchmark reads its scenario from the source tree.
target_compile_definitions(uuvtrack_bench PRIVATE UUVTRACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(uuvtrack_bench PRIVATE ${UUVTRACK_WARNINGS})

# Trajectory::at(t) of each geometric reference (docs/references.md).
add_executable(trajectory_bench trajectory_bench.cpp)
target_link_libraries(trajectory_bench PRIVATE uuvtrack::uuvtrack benchmark::benchmark)
target_compile_options(trajectory_bench PRIVATE ${UUVTRACK_WARNINGS})

# The real-plant blocks (thrust allocation, thruster dynamics, sensors, current), one step each.
add_executable(plant_bench plant_bench.cpp)
target_link_libraries(plant_bench PRIVATE uuvtrack::uuvtrack benchmark::benchmark)
target_compile_options(plant_bench PRIVATE ${UUVTRACK_WARNINGS})

# The estimator's cost per control period (navigation sensors + ESKF, docs/navigation.md).
add_executable(navigation_bench navigation_bench.cpp)
target_link_libraries(navigation_bench PRIVATE uuvtrack::uuvtrack benchmark::benchmark)
target_compile_options(navigation_bench PRIVATE ${UUVTRACK_WARNINGS})
# The sensor set it shares with the ESKF's tests (tests/support/navigation_sensor_set.h).
target_include_directories(navigation_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
