# Golden data handling: the thesis's runs executed on demand, the measurement of every claim
# check, and the scorecard (used by the golden tests and by the validation report).
add_library(f15_golden STATIC src/thesis_runs.cpp src/claim_measurements.cpp src/scorecard.cpp src/baselines.cpp src/transcription_sensitivity.cpp src/baseline_comparison.cpp
                              src/calibration.cpp src/special_point_truth.cpp
                              src/run_kinds.cpp src/kinds/equilibrium_kind.cpp src/kinds/periodic_kind.cpp
                              src/kinds/two_parameter_kind.cpp src/kinds/simulation_kind.cpp)
target_include_directories(f15_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(f15_golden PUBLIC f15_aircraft f15_reference nlohmann_json::nlohmann_json)
target_compile_definitions(f15_golden PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The golden files' schemas (golden/schema/), embedded: every read of golden/thesis_claims.json and
# golden/baselines.json is checked against the build's own copy.
foreach(pair thesis_claims:kThesisClaimsSchema baselines:kBaselinesSchema)
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 file)
  list(GET parts 1 symbol)
  set(in ${CMAKE_SOURCE_DIR}/golden/schema/${file}.schema.json)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${file}_schema_data.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${in} -DOUTPUT=${out} -DSYMBOL=${symbol} -DNAMESPACE=f15::golden
            -P ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
    DEPENDS ${in} ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
    COMMENT "Embedding golden/schema/${file}.schema.json")
  target_sources(f15_golden PRIVATE ${out})
endforeach()
