#pragma once
// The golden scorecard: every check of golden/thesis_claims.json measured on the thesis's runs
// and compared with the thesis value. Used by the golden tests and by the validation report.
#include <functional>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace f15::golden {

// Another reading of the thesis's experiment tried for a check (golden/thesis_claims.json
// "alternatives_tried"): its value and the status it would give against the same thesis value
// and tolerance. With a measure, the value is measured afresh; else the recorded one is shown.
struct AlternativeResult {
    std::string reading, measure, note, status;
    double recorded = std::numeric_limits<double>::quiet_NaN();
    double measured = std::numeric_limits<double>::quiet_NaN();
};

struct CheckResult {
    std::string measure, quantity, expect, status, tolerance_reason, cause;
    double thesis = 0.0, precision = 0.0;
    double tolerance = 0.0;  // as used: the file's, plus the REAL-literal change where asked
    double measured = std::numeric_limits<double>::quiet_NaN();
    double recorded = std::numeric_limits<double>::quiet_NaN();  // the file's "measured", if any
    std::vector<AlternativeResult> alternatives;
};

struct ClaimResult {
    std::string id, statement, where, pending, notes;
    std::vector<std::string> runs;
    std::vector<CheckResult> checks;
    std::string status;  // the worst of its checks', or "pending"
};

// golden/thesis_claims.json of the repository, parsed; throws std::runtime_error naming the file
// and the field when it is malformed.
nlohmann::json load_claims();

// Measures every check (runs the thesis's run files and simulations on first use). A run that
// fails (a start that does not converge) throws, unless tolerate_failures: then the checks that
// need it measure NaN and carry the error as their cause (for sensitivity studies).
// With skip_cycle_families the checks that need periodic orbits are not measured (status
// "skipped", measured NaN) and do not count in their claim's status.
// Every measurement (a check's, its REAL-literal twin's, an alternative's) is taken through
// `measure` where given: measure(name, compute) returns the value, by calling compute() or
// otherwise (the transcription sensitivity records what each evaluated, and takes the values a
// candidate cannot change from the model as written: baselines.hpp).
using MeasureThrough = std::function<double(const std::string& name, const std::function<double()>& compute)>;
std::vector<ClaimResult> evaluate_claims(const nlohmann::json& claims, bool tolerate_failures = false,
                                         bool skip_cycle_families = false, const MeasureThrough& measure = {});

}  // namespace f15::golden
