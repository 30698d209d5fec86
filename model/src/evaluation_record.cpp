#include "f15/model/evaluation_record.hpp"

namespace f15::model::detail {

constinit thread_local EvaluationRecord thread_evaluations;

}  // namespace f15::model::detail
