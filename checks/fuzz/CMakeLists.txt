# libFuzzer targets (clang only: configure with CXX=clang++ -DF15_FUZZ=ON). .ci/run runs each for
# a bounded time when clang is present.
foreach(target fuzz_run_file fuzz_model)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE f15_aircraft f15_reference)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_executable(fuzz_eval fuzz_eval.cpp ${CMAKE_SOURCE_DIR}/cli/eval_command.cpp)
target_include_directories(fuzz_eval PRIVATE ${CMAKE_SOURCE_DIR}/cli)
target_link_libraries(fuzz_eval PRIVATE f15_aircraft nlohmann_json::nlohmann_json)
target_compile_options(fuzz_eval PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_eval PRIVATE -fsanitize=fuzzer,address,undefined)
