# libFuzzer harnesses (clang only): -DUUVTRACK_FUZZ=ON, built and run by scripts/fuzz.
# The library is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt); each harness links libFuzzer's main.
foreach(name scenario_loader_fuzz vehicle_loader_fuzz signal_expression_fuzz study_file_fuzz
             runs_csv_fuzz)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE uuvtrack::uuvtrack)
  target_compile_options(${name} PRIVATE ${UUVTRACK_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
