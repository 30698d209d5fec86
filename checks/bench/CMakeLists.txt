# f15_bench: ns per right-hand-side evaluation of the reference form (long double FUNX) and the
# fast form, and of the fast form's full Jacobian, all in one run; prints the ratios against the
# issue's targets afterwards. Not a test (timings depend on the machine): run it by hand.
add_executable(f15_bench bench_model.cpp)
target_link_libraries(f15_bench PRIVATE f15_model f15_reference benchmark::benchmark)
