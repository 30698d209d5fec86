find_package(Catch2 2.13 REQUIRED)
include(Catch)  # catch_discover_tests, shipped with Catch2

# Catch2's main, compiled once for every test binary.
add_library(f15_catch_main OBJECT catch_main.cpp)
target_link_libraries(f15_catch_main PUBLIC Catch2::Catch2)

# f15_add_checks(NAME LABEL sources...): one binary, each TEST_CASE a CTest test with LABEL.
function(f15_add_checks name label)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:f15_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${F15_CHECK_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  catch_discover_tests(${name} PROPERTIES LABELS ${label})
endfunction()

set(F15_CHECK_LIBS f15_aircraft f15_spec_eval)
f15_add_checks(f15_crosscheck_tests crosscheck
  crosscheck_families.cpp
  crosscheck_rhs.cpp
  crosscheck_jacobian.cpp
  crosscheck_physics.cpp
  crosscheck_spec_values.cpp
  crosscheck_generated.cpp
  crosscheck_sin_cos_batch.cpp
  crosscheck_edit_region.cpp)
target_compile_definitions(f15_crosscheck_tests PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The cross-checks call the fast form's generated families directly (model/src is private).
target_include_directories(f15_crosscheck_tests PRIVATE ${CMAKE_SOURCE_DIR}/model/src)

# The copied sources (model/spec/, golden/THESIS-CLAIMS.md) are the unchanged copies README.md says.
add_test(NAME "model/spec and golden/THESIS-CLAIMS.md have the sha256 docs/numerics.md states"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/copies_sha256.cmake)
set_tests_properties("model/spec and golden/THESIS-CLAIMS.md have the sha256 docs/numerics.md states" PROPERTIES LABELS crosscheck)

# The command-line tool's public input and output formats.
f15_add_checks(f15_cli_tests cli cli_eval.cpp cli_auto_files.cpp)
f15_add_checks(f15_robustness_tests robustness robustness_run_files.cpp robustness_output_folders.cpp)
target_compile_definitions(f15_robustness_tests PRIVATE F15CHECK_EXE="$<TARGET_FILE:f15check>" F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  F15_REPORT_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_fixture")
add_dependencies(f15_robustness_tests f15check)
target_compile_definitions(f15_cli_tests PRIVATE F15CHECK_EXE="$<TARGET_FILE:f15check>" F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(f15_cli_tests f15check)

# The model-agnostic continuation engine on problems with known answers.
set(F15_CHECK_LIBS f15_engine)
f15_add_checks(f15_engine_tests engine engine_continuation.cpp engine_periodic.cpp engine_two_parameter.cpp
  engine_known_answers.cpp engine_finite_difference.cpp)

# The engine as a library (docs/engine.md): every public header compiles alone, with the flags an
# outside user of f15::engine gets (its include directories and C++20, nothing of this project).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/engine_header_flags.txt
  CONTENT "-std=c++20\n-Wall\n-Wextra\n-Wpedantic\n-I$<JOIN:$<TARGET_PROPERTY:f15_engine,INCLUDE_DIRECTORIES>,\n-I>\n")
string(REPLACE ";" "|" implicit_include_dirs "${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}")
add_test(NAME "engine: every public header compiles on its own"
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DHEADER_ROOT=${CMAKE_SOURCE_DIR}/checks/engine/include
    "-DIMPLICIT_DIRS=${implicit_include_dirs}"
    -DFLAGS_FILE=${CMAKE_CURRENT_BINARY_DIR}/engine_header_flags.txt -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/engine_headers
    -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_headers_alone.cmake)
set_tests_properties("engine: every public header compiles on its own" PROPERTIES LABELS engine)

# The example of docs/engine.md (examples/engine) as an outside project (engine_example.cmake):
# built against the engine installed from this build to a scratch prefix (find_package) and run;
# and configured by add_subdirectory(checks/engine), its source compiled against the target.
# The example is built with this build's compiler and, in a sanitizer build, links the sanitizers'
# runtime that the installed engine needs.
set(example_sanitize "")
if(F15_SANITIZE)
  set(example_sanitize "-fsanitize=address,undefined")
endif()
foreach(mode package subdirectory)
  if(mode STREQUAL "package")
    set(name "engine: the example builds and runs against the installed package")
  else()
    set(name "engine: the example compiles against the engine by add_subdirectory")
  endif()
  add_test(NAME "${name}"
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX=${CMAKE_CXX_COMPILER} "-DSANITIZE_FLAGS=${example_sanitize}"
      -DEXAMPLE_DIR=${CMAKE_SOURCE_DIR}/examples/engine -DENGINE_DIR=${CMAKE_SOURCE_DIR}/checks/engine
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/engine_example_${mode}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_example.cmake)
  set_tests_properties("${name}" PROPERTIES LABELS engine)
endforeach()

# The thesis's claims (golden/thesis_claims.json) measured on the thesis's runs.
set(F15_CHECK_LIBS f15_golden)
f15_add_checks(f15_golden_tests golden golden_claims.cpp golden_curves.cpp golden_cycles.cpp golden_special_points.cpp
  golden_run_kinds.cpp)
target_compile_definitions(f15_golden_tests PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The simulator against the analysis, its convergence study and determinism.
set(F15_CHECK_LIBS f15_aircraft)
f15_add_checks(f15_simulation_tests simulation simulation_consistency.cpp)
target_compile_definitions(f15_simulation_tests PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The validation report: complete, well-formed, AUTO files consistent with the JSON.
set(F15_CHECK_LIBS f15_reports)
f15_add_checks(f15_report_tests report report_checks.cpp)
# The report is built once, by the CLI, as a CTest fixture every report test case reads (a test
# case of its own would build it again, ~40 s each).
set(F15_REPORT_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/report_fixture)
target_compile_definitions(f15_report_tests PRIVATE F15_SOURCE_DIR="${CMAKE_SOURCE_DIR}" F15_REPORT_FIXTURE_DIR="${F15_REPORT_FIXTURE_DIR}")
# It is written over an equilibrium run's folder, which the robustness label checks it replaced.
add_test(NAME "report: build the validation report"
  COMMAND ${CMAKE_COMMAND} -DF15CHECK=$<TARGET_FILE:f15check> -DRUN=${CMAKE_SOURCE_DIR}/checks/f15/runs/low_alpha_elevator.json
          -DDIR=${F15_REPORT_FIXTURE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/report_fixture_build.cmake)
set_tests_properties("report: build the validation report" PROPERTIES LABELS report FIXTURES_SETUP f15_report)
# The browser test prints this line and is reported as skipped where chromium is not installed.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/report_fixture.cmake")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/report_fixture.cmake"
  "foreach(t \"the validation report is complete, its links resolve, and its AUTO files agree with the JSON\"\n"
  "          \"the report in a browser: every image loads, no horizontal overflow, claim colours are the worst status\")\n"
  "  set_tests_properties(\"\${t}\" PROPERTIES FIXTURES_REQUIRED f15_report)\n"
  "endforeach()\n"
  "set_tests_properties(\"the report in a browser: every image loads, no horizontal overflow, claim colours are the worst status\"\n"
  "  PROPERTIES SKIP_REGULAR_EXPRESSION \"browser checks SKIPPED\")\n")
# The robustness test of a report over a run's folder reads the fixture (it takes minutes under
# AddressSanitizer, where that test is skipped and needs no fixture).
if(NOT F15_SANITIZE)
  file(APPEND "${CMAKE_CURRENT_BINARY_DIR}/report_fixture.cmake"
    "set_tests_properties(\"report replaces an earlier run's folder whole through a trailing slash, its page complete\"\n"
    "  PROPERTIES FIXTURES_REQUIRED f15_report)\n")
endif()

# Drift against the pinned baselines (golden/baselines.json, written by f15check bless).
set(F15_CHECK_LIBS f15_golden)
f15_add_checks(f15_drift_tests drift drift_checks.cpp drift_sensitivity.cpp)
# The calibration of drift (issue #20): noise moves nothing, edits of substance move what is
# sensitive to them; the detection table goes to drift_calibration.json here.
f15_add_checks(f15_drift_calibration_tests drift drift_calibration.cpp)
target_compile_definitions(f15_drift_calibration_tests PRIVATE
  F15_DRIFT_CALIBRATION_JSON="${CMAKE_CURRENT_BINARY_DIR}/drift_calibration.json")
# libmvec's other kernel, chosen once per process: its own process with F15_TRIGONOMETRY=sse4.
add_test(NAME "libmvec's other kernel (SSE4) moves nothing" COMMAND f15_drift_calibration_tests "[sse4]")
set_tests_properties("libmvec's other kernel (SSE4) moves nothing" PROPERTIES LABELS "drift;edits" ENVIRONMENT F15_TRIGONOMETRY=sse4
  SKIP_REGULAR_EXPRESSION "SSE4 kernel SKIPPED")

# The drift tests that compute the thesis's runs again under an edited model (a literal, a fit, a
# family's coefficients, the other sine kernel) also carry the label `edits`: the same code as the
# unchanged model's runs, on other numbers. The sanitizer build of .ci/run leaves them out (under
# AddressSanitizer they took about 40 times their Release time, most of that stage's wall time).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/edits_label.cmake")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/edits_label.cmake"
  "foreach(t \"the Cn-delta-r correction moves the rudder runs and nothing else\"\n"
  "          \"the old Cmq fit touches every claim read from a run with pitch rate\"\n"
  "          \"a literal's rejected candidate moves the claims it should\"\n"
  "          \"last-bit literal noise with seeds other than bless's moves nothing\"\n"
  "          \"an edit of substance to each coefficient family moves exactly what is sensitive to it\"\n"
  "          \"the transcription sensitivity's reuse gives the values of measuring everything again\")\n"
  "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"drift;edits\")\n"
  "endforeach()\n")
