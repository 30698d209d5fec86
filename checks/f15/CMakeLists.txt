# The F-15 binding of the engine: the model as a continuation problem, run files, trim,
# run execution and the run outputs.
add_library(f15_aircraft STATIC
  src/equilibrium_problem.cpp src/run_file.cpp src/trim.cpp src/equilibrium_run.cpp
  src/run_output.cpp src/atomic_file.cpp src/simulation.cpp src/json_schema.cpp
  src/cycle_run_file.cpp src/cycle_run.cpp src/cycle_output.cpp
  src/two_parameter_problem.cpp src/curve_run_file.cpp src/curve_run.cpp src/curve_output.cpp
  src/output_folder.cpp src/interrupt_cleanup.cpp src/auto_format.cpp src/settled_orbit.cpp src/physical_range.cpp src/work_limits.cpp)
target_include_directories(f15_aircraft PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(f15_aircraft PUBLIC f15_engine f15_model f15_reference nlohmann_json::nlohmann_json Boost::headers
                                   PRIVATE valijson)

# The run-file schema (checks/f15/schema/run.schema.json), embedded like the model's spec so that
# nothing reads a path outside the build at run time.
set(F15_RUN_SCHEMA ${CMAKE_CURRENT_SOURCE_DIR}/schema/run.schema.json)
set(F15_RUN_SCHEMA_CPP ${CMAKE_CURRENT_BINARY_DIR}/run_schema_data.cpp)
add_custom_command(
  OUTPUT ${F15_RUN_SCHEMA_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${F15_RUN_SCHEMA} -DOUTPUT=${F15_RUN_SCHEMA_CPP} -DSYMBOL=kRunFileSchema
          -DNAMESPACE=f15::aircraft -P ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
  DEPENDS ${F15_RUN_SCHEMA} ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
  COMMENT "Embedding checks/f15/schema/run.schema.json")
target_sources(f15_aircraft PRIVATE ${F15_RUN_SCHEMA_CPP})
# GCC 12 reports a -Wrestrict false positive inside valijson's JSON-pointer helper (std::string
# replace inlined at -O3); the warning is off for this one file.
set_source_files_properties(src/json_schema.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>")
