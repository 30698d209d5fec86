# The fast form (double, Horner, exact Jacobian) and the model's domain checks.
add_library(f15_model STATIC
  src/fast_model.cpp
  src/generated_families.cpp
  src/variant.cpp
  src/domain.cpp
  src/spec_json.cpp)
target_include_directories(f15_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(f15_model PUBLIC Eigen3::Eigen)

# The spec's JSON, embedded so the tool and the tests carry their own copy of the data
# (nothing reads a path outside the build at run time).
set(F15_SPEC_JSON ${CMAKE_CURRENT_SOURCE_DIR}/spec/coefficients.json)
set(F15_SPEC_CPP ${CMAKE_CURRENT_BINARY_DIR}/spec_json_data.cpp)
add_custom_command(
  OUTPUT ${F15_SPEC_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${F15_SPEC_JSON} -DOUTPUT=${F15_SPEC_CPP} -DSYMBOL=kSpecJson
          -P ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
  DEPENDS ${F15_SPEC_JSON} ${CMAKE_SOURCE_DIR}/tools/embed_text.cmake
  COMMENT "Embedding model/spec/coefficients.json")
target_sources(f15_model PRIVATE ${F15_SPEC_CPP})
