// CMMQ_NEW is defined inline in pitch_damping_new.hpp (the fast RHS inlines it); this file keeps
// the header compiling on its own.
#include "pitch_damping_new.hpp"
