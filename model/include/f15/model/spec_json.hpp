#pragma once
// The text of model/spec/coefficients.json (the reconciled model specification), embedded at build
// time. The checks evaluate it independently of both model forms.
#include <string_view>

namespace f15::model {
extern const std::string_view kSpecJson;
std::string_view spec_json();
}  // namespace f15::model
