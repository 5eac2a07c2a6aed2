find_package(benchmark REQUIRED)

add_executable(uuvtrack_bench uuvtrack_bench.cpp)
target_link_libraries(uuvtrack_bench PRIVATE uuvtrack::uuvtrack benchmark::benchmark)
target_compile_options(uuvtrack_bench PRIVATE ${UUVTRACK_WARNINGS})
