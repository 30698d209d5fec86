# Golden data handling: the thesis's runs executed on demand, the measurement of every claim
# check, and the scorecard (used by the golden tests and by the validation report).
add_library(f15_golden STATIC src/thesis_runs.cpp src/claim_measurements.cpp src/scorecard.cpp src/baselines.cpp)
target_include_directories(f15_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(f15_golden PUBLIC f15_aircraft f15_reference nlohmann_json::nlohmann_json)
target_compile_definitions(f15_golden PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
