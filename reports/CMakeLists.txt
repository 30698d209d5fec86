# reports/: turns runs and golden results into the validation report; no numerics of its own.
add_library(f15_reports STATIC src/report.cpp src/figures.cpp src/region_maps.cpp
                               src/figure_config.cpp src/composite_figure.cpp src/axis_labels.cpp)
target_include_directories(f15_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(f15_reports PUBLIC f15_golden f15_aircraft nlohmann_json::nlohmann_json)
# The report's metadata names the flags this build used.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _f15_bt)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_f15_bt}} [${CMAKE_BUILD_TYPE}]" _f15_flags)
target_compile_definitions(f15_reports PRIVATE "F15_CXX_FLAGS=\"${_f15_flags}\"")

# The schema of reports/figures.json (what the report draws), embedded like the other schemas.
set(F15_FIGURES_SCHEMA ${CMAKE_CURRENT_SOURCE_DIR}/schema/figures.schema.json)
set(F15_FIGURES_SCHEMA_CPP ${CMAKE_CURRENT_BINARY_DIR}/figures_schema_data.cpp)
add_custom_command(
  OUTPUT ${F15_FIGURES_SCHEMA_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${F15_FIGURES_SCHEMA} -DOUTPUT=${F15_FIGURES_SCHEMA_CPP} -DSYMBOL=kFiguresSchema
          -DNAMESPACE=f15::reports -P ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
  DEPENDS ${F15_FIGURES_SCHEMA} ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
  COMMENT "Embedding reports/schema/figures.schema.json")
target_sources(f15_reports PRIVATE ${F15_FIGURES_SCHEMA_CPP})
