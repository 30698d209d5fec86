# checks/: the independent spec evaluator used by the cross-checks (later: the analysis engine,
# the F-15 binding, golden and drift handling). Test sources live in checks/tests.
add_library(f15_spec_eval STATIC spec_eval/spec_eval.cpp)
target_include_directories(f15_spec_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/spec_eval/include)
target_link_libraries(f15_spec_eval PUBLIC f15_model Boost::headers nlohmann_json::nlohmann_json)

add_subdirectory(engine)
add_subdirectory(f15)
add_subdirectory(golden)
