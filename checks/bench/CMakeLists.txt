# f15_bench: ns per right-hand-side evaluation of the reference form (long double FUNX) and the
# fast form, and of the fast form's full Jacobian, all in one run; prints the ratios against the
# issue's targets afterwards. Not a test (timings depend on the machine): run it by hand.
add_executable(f15_bench bench_model.cpp)
target_link_libraries(f15_bench PRIVATE f15_model f15_reference benchmark::benchmark)
target_include_directories(f15_bench PRIVATE ${CMAKE_SOURCE_DIR}/model/src)  # AlphaPolynomials' instruction set

# f15_bench_runs: wall time of every equilibrium run file of the thesis (the continuation's speed).
add_executable(f15_bench_runs bench_runs.cpp)
target_link_libraries(f15_bench_runs PRIVATE f15_aircraft)
target_compile_definitions(f15_bench_runs PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
