# The fast form (double, Horner, exact Jacobian) and the model's domain checks.
add_library(f15_model STATIC
  src/fast_model.cpp
  src/evaluation_record.cpp
  src/edit_region.cpp
  src/alpha_polynomials.cpp
  src/generated_families.cpp
  src/pitch_damping_new.cpp
  src/sin_cos_batch.cpp
  src/variant.cpp
  src/domain.cpp
  src/spec_json.cpp)
target_include_directories(f15_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(f15_model PUBLIC Eigen3::Eigen)
# Never fuse a multiply and an add: the batched alpha polynomials must give the families' bits in
# every instruction set, AVX-512 (which has fused multiply-add) included. GCC does not contract in
# ISO C++ mode anyway; Clang would.
target_compile_options(f15_model PRIVATE -ffp-contract=off)

# glibc's vector math library (libmvec, part of libc6-dev on x86-64) for the state angles'
# sines and cosines (src/sin_cos_batch.cpp); without it the model falls back to libm.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES mvec)
check_cxx_source_compiles([[
#include <immintrin.h>
extern "C" __m128d _ZGVbN2v_sin(__m128d);
extern "C" __m256d _ZGVdN4v_cos(__m256d);
int main() { return _mm_cvtsd_f64(_ZGVbN2v_sin(_mm_set1_pd(1.0))) > 0.0 && &_ZGVdN4v_cos != nullptr ? 0 : 1; }
]] F15_HAVE_LIBMVEC)
unset(CMAKE_REQUIRED_LIBRARIES)
if(F15_HAVE_LIBMVEC)
  target_compile_definitions(f15_model PRIVATE F15_HAVE_LIBMVEC=1)
  target_link_libraries(f15_model PRIVATE mvec)
else()
  message(STATUS "libmvec not found: the fast form's sines and cosines use libm")
endif()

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
