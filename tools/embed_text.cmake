# Writes OUTPUT, a C++ source defining `extern const char* const f15::model::SYMBOL` as the bytes
# of INPUT. Chunks of raw string keep each literal under compilers' length limits.
file(READ ${INPUT} content)
string(LENGTH "${content}" n)
set(out "// GENERATED from ${INPUT} by tools/embed_text.cmake\n#include <string_view>\nnamespace f15::model {\nextern const std::string_view ${SYMBOL};\nstatic const char data_[] =\n")
set(pos 0)
while(pos LESS n)
  string(SUBSTRING "${content}" ${pos} 4000 chunk)
  string(APPEND out "R\"f15json(${chunk})f15json\"\n")
  math(EXPR pos "${pos} + 4000")
endwhile()
string(APPEND out ";\nconst std::string_view ${SYMBOL}(data_, sizeof(data_) - 1);\n}\n")
file(WRITE ${OUTPUT} "${out}")
