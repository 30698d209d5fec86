# The reference form: header-only templates (long double by default, any Boost.Multiprecision type).
add_library(f15_reference INTERFACE)
target_include_directories(f15_reference INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(f15_reference INTERFACE Boost::headers)
