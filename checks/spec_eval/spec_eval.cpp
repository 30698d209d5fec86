// placeholder, replaced by the spec evaluator
#include "f15/spec_eval/spec_eval.hpp"
