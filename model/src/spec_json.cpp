#include "f15/model/spec_json.hpp"

namespace f15::model {
std::string_view spec_json() { return kSpecJson; }
}  // namespace f15::model
