#include "f15/golden/scorecard.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "f15/golden/claim_measurements.hpp"
#include "f15/golden/run_kinds.hpp"
#include "f15/golden/thesis_runs.hpp"

namespace f15::golden {

using nlohmann::json;

json load_claims() {
    const json doc = read_golden_file("thesis_claims.json", "f15check-thesis-claims/1");
    const std::string path = repository_root() + "/golden/thesis_claims.json";
    if (!doc.contains("claims") || !doc["claims"].is_array()) throw std::runtime_error(path + ": claims: must be an array");
    for (std::size_t i = 0; i < doc["claims"].size(); ++i) {
        const json& c = doc["claims"][i];
        const std::string w = path + ": claims[" + std::to_string(i) + "]";
        for (const char* k : {"id", "statement", "checks"})
            if (!c.contains(k)) throw std::runtime_error(w + "." + k + ": missing");
        for (std::size_t j = 0; j < c["checks"].size(); ++j) {
            const json& k = c["checks"][j];
            const std::string wk = w + ".checks[" + std::to_string(j) + "]";
            for (const char* f : {"measure", "thesis", "precision", "tolerance", "expect"})
                if (!k.contains(f)) throw std::runtime_error(wk + "." + f + ": missing");
            const std::string e = k["expect"];
            if (e != "reproduced" && e != "reproduced-within-tolerance" && e != "discrepant")
                throw std::runtime_error(wk + ".expect: \"" + e + "\" (allowed: reproduced, reproduced-within-tolerance, discrepant)");
        }
    }
    return doc;
}

namespace {
// A measurement's value; where it throws and failures are tolerated, NaN with the error in `why`.
double measure_or_nan(const std::function<double()>& measure, bool tolerate_failures, std::string& why) {
    try {
        return measure();
    } catch (const std::exception& e) {
        if (!tolerate_failures) throw;
        why = std::string("the run failed: ") + e.what();
        return std::numeric_limits<double>::quiet_NaN();
    }
}
int rank(const std::string& status) {
    return status == "reproduced" ? 0 : status == "reproduced-within-tolerance" ? 1 : 2;
}
}  // namespace

std::vector<ClaimResult> evaluate_claims(const json& claims, bool tolerate_failures, bool skip_cycle_families,
                                         const MeasureThrough& through) {
    const auto& measures = claim_measurements();
    // A measurement of the table, taken through `through` where given.
    using Entry = std::map<std::string, std::function<double()>>::const_iterator;
    auto measure_of = [&](Entry it) -> std::function<double()> {
        return [&through, it] { return through ? through(it->first, it->second) : it->second(); };
    };
    // The runs the checks read, computed first on the machine's cores (golden/run_kinds.hpp); on
    // one thread (a job of run_jobs) each when a check first reads it: the runs no check reads
    // are not computed.
    if (const int jobs = default_jobs(); jobs > 1) {
        std::vector<std::string> kinds;
        for (const auto* k : run_kinds())
            if (!skip_cycle_families || k->name() != "periodic") kinds.push_back(k->name());
        compute_thesis_runs(jobs, kinds);
    }
    std::vector<ClaimResult> out;
    for (const auto& c : claims.at("claims")) {
        ClaimResult cr;
        cr.id = c.at("id");
        cr.statement = c.at("statement");
        cr.where = c.value("where", "");
        cr.pending = c.value("pending", "");
        cr.notes = c.value("notes", "");
        for (const auto& r : c.value("runs", json::array())) cr.runs.push_back(r);
        int worst = -1;
        for (const auto& k : c.at("checks")) {
            CheckResult r;
            r.measure = k.at("measure");
            r.quantity = k.value("quantity", "");
            r.expect = k.at("expect");
            r.tolerance_reason = k.value("tolerance_reason", "");
            r.cause = k.value("cause", "");
            r.thesis = k.at("thesis");
            r.precision = k.at("precision");
            r.tolerance = k.at("tolerance");
            if (k.contains("measured") && k["measured"].is_number()) r.recorded = k["measured"];
            const auto it = measures.find(r.measure);
            if (it == measures.end()) throw std::runtime_error("golden/thesis_claims.json: " + cr.id + ": no measurement named '" + r.measure + "'");
            if (skip_cycle_families && needs_cycle_families(r.measure)) {
                r.status = "skipped";
                cr.checks.push_back(std::move(r));
                continue;
            }
            r.measured = measure_or_nan(measure_of(it), tolerate_failures, r.cause);
            if (k.value("tolerance_from", "") == "real_literals" && std::isfinite(r.measured)) {
                const auto lit = measures.find(r.measure + "@real_literals");
                if (lit == measures.end()) throw std::runtime_error("golden/thesis_claims.json: " + cr.id + ": no measurement '" + r.measure + "@real_literals'");
                try {
                    r.tolerance += std::abs(r.measured - measure_of(lit)());
                } catch (const std::exception& e) {
                    if (!tolerate_failures) throw;
                    r.cause = std::string("the REAL-literal run failed: ") + e.what();
                }
            }
            auto status_of = [&](double value) {
                const double dev = std::abs(value - r.thesis);
                return !std::isfinite(value) || !(dev <= r.tolerance) ? "discrepant"
                       : dev <= 0.5 * r.precision                     ? "reproduced"
                                                                      : "reproduced-within-tolerance";
            };
            r.status = status_of(r.measured);
            for (const auto& a : k.value("alternatives_tried", json::array())) {
                AlternativeResult ar;
                ar.reading = a.at("reading");
                ar.measure = a.value("measure", "");
                ar.note = a.value("note", "");
                if (a.contains("measured") && a["measured"].is_number()) ar.recorded = a["measured"];
                ar.measured = ar.recorded;
                if (!ar.measure.empty()) {
                    const auto am = measures.find(ar.measure);
                    if (am == measures.end())
                        throw std::runtime_error("golden/thesis_claims.json: " + cr.id + ": no measurement named '" + ar.measure + "'");
                    if (skip_cycle_families && needs_cycle_families(ar.measure)) {
                        ar.status = "skipped";
                        r.alternatives.push_back(std::move(ar));
                        continue;
                    }
                    ar.measured = measure_or_nan(measure_of(am), tolerate_failures, ar.note);
                }
                ar.status = a.value("context", false) ? "context" : status_of(ar.measured);
                r.alternatives.push_back(std::move(ar));
            }
            worst = std::max(worst, rank(r.status));
            cr.checks.push_back(std::move(r));
        }
        cr.status = !cr.pending.empty() && cr.checks.empty() ? "pending"
                    : worst <= 0                             ? "reproduced"
                    : worst == 1                             ? "reproduced-within-tolerance"
                                                             : "discrepant";
        out.push_back(std::move(cr));
    }
    return out;
}

}  // namespace f15::golden
