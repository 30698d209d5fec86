// The evaluation record and the candidates' regions (model/evaluation_record.hpp,
// edit_region.hpp), on which the transcription sensitivity's reuse rests: the record sees every
// evaluation of the fast form, and outside a candidate's region the edited model gives the model
// as written's bits, right-hand side and both Jacobians.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "f15/model/edit_region.hpp"
#include "f15/model/evaluation_record.hpp"
#include "f15/model/fast_model.hpp"
#include "f15/model/generated_slots.hpp"
#include "test_points.hpp"

using namespace f15;

namespace {

std::vector<std::pair<std::string, std::string>> candidates() {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& c : model::generated::kLiteralCandidates) {
        const std::pair<std::string, std::string> key{c.ambiguity, c.source};
        if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
    }
    out.push_back({"A-22", "D"});
    return out;
}

template <class M>
bool same_bits(const M& a, const M& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// The record of one evaluation of `m` at u.
model::EvaluationRecord record_of(const model::FastModel& m, const model::StateVector& u, const model::ParamVector& p) {
    const model::ScopedEvaluationRecord r;
    m.rhs(u, p);
    return r.record();
}

}  // namespace

TEST_CASE("the evaluation record sees every evaluation of the fast form, and nests", "[crosscheck][record]") {
    const model::FastModel m;
    const model::FastModel old_cmq(model::variant_by_name("baumann_old_cmq"));
    auto pt = checks::table_one_spin();
    const model::ScopedEvaluationRecord outer;
    model::EvaluationRecord inner_record;
    {
        const model::ScopedEvaluationRecord inner;
        CHECK(inner.record().empty());
        pt.u[model::kAlphaDeg] = 10.0;
        m.rhs(pt.u, pt.p);
        model::Jacobians jac;
        pt.u[model::kAlphaDeg] = 40.0;
        m.rhs_and_jacobians(pt.u, pt.p, jac);
        pt.u[model::kAlphaDeg] = 25.0;
        m.rhs(pt.u, pt.p);
        inner_record = inner.record();
    }
    const int fresh = static_cast<int>(model::PitchDampingFit::mcdonnell_new);
    const int old = static_cast<int>(model::PitchDampingFit::baumann_old);
    CHECK(inner_record.alpha_lo[fresh] == 10.0);
    CHECK(inner_record.alpha_hi[fresh] == 40.0);
    CHECK(inner_record.alpha_sum[fresh] == 75.0);
    CHECK_FALSE(inner_record.evaluated(old));
    // The enclosing record counts what the inner one saw, and what comes after.
    pt.u[model::kAlphaDeg] = 70.0;
    old_cmq.rhs(pt.u, pt.p);
    CHECK(outer.record().alpha_lo[fresh] == 10.0);
    CHECK(outer.record().alpha_hi[fresh] == 40.0);
    CHECK(outer.record().alpha_lo[old] == 70.0);
    CHECK(outer.record().alpha_hi[old] == 70.0);

    // A NaN alpha makes the record everywhere; the old fit's region is seen only by an old-fit model.
    const auto cfyp = model::candidate_region("A-07", "seed");  // CFYP's first piece, below 30 deg
    const auto old_fit = model::candidate_region("A-32", "Z");  // CMMQ_OLD from 17 deg
    pt.u[model::kAlphaDeg] = 70.0;
    CHECK_FALSE(model::may_differ(cfyp, record_of(m, pt.u, pt.p)));
    CHECK_FALSE(model::may_differ(old_fit, record_of(m, pt.u, pt.p)));
    CHECK(model::may_differ(old_fit, record_of(old_cmq, pt.u, pt.p)));
    pt.u[model::kAlphaDeg] = 20.0;
    CHECK(model::may_differ(cfyp, record_of(m, pt.u, pt.p)));
    pt.u[model::kAlphaDeg] = std::numeric_limits<double>::quiet_NaN();
    CHECK(model::may_differ(cfyp, record_of(m, pt.u, pt.p)));
    CHECK_FALSE(model::may_differ(cfyp, model::EvaluationRecord{}));  // nothing evaluated
}

TEST_CASE("outside each candidate's region the edited model gives the as-written bits", "[crosscheck][record]") {
    checks::PointSampler sampler(20261217);
    int everywhere = 0;
    for (const auto& [ambiguity, source] : candidates()) {
        const auto region = model::candidate_region(ambiguity, source);
        everywhere += region.everywhere;
        std::cout << "[region] " << ambiguity << ":" << source << ": " << region.describe() << "\n";
        int outside = 0, inside_differs = 0, mismatches = 0;
        for (const bool old_fit : {false, true}) {
            model::ModelVariant base = old_fit ? model::variant_by_name("baumann_old_cmq") : model::ModelVariant{};
            model::ModelVariant edited = base;
            edited.use_candidate(ambiguity, source);
            const model::FastModel a(base), b(edited);
            // Random points, and the ends of every alpha interval and of the CFX blend (exactly,
            // and one ulp either side), where a piece's region starts or stops.
            std::vector<double> alphas;
            for (int k = 0; k < 3000; ++k) alphas.push_back(sampler.uniform(-20, 90));
            std::vector<double> ends(model::generated::kAlphaIntervalStarts.begin() + 1, model::generated::kAlphaIntervalStarts.end());
            ends.push_back(20.0 / 57.29577951);
            ends.push_back(0.6108652);
            for (const double e : ends) {
                if (std::isnan(e)) continue;
                const double deg = e * 57.29577951;
                for (const double d : {std::nextafter(deg, -1e9), deg, std::nextafter(deg, 1e9)}) alphas.push_back(d);
            }
            for (std::size_t i = 0; i < alphas.size(); ++i) {
                const double alpha = alphas[i];
                auto pt = sampler.next();
                pt.u[model::kAlphaDeg] = alpha;
                // Some with the controls neutral, as in most thesis runs.
                if (i % 3 == 0) pt.p[model::kAileronDeg] = pt.p[model::kRudderDeg] = 0.0;
                model::Jacobians ja, jb;
                const auto fa = a.rhs(pt.u, pt.p), fb = b.rhs(pt.u, pt.p);
                const auto ga = a.rhs_and_jacobians(pt.u, pt.p, ja), gb = b.rhs_and_jacobians(pt.u, pt.p, jb);
                const bool same = same_bits(fa, fb) && same_bits(ga, gb) && same_bits(ja.states, jb.states) &&
                                  same_bits(ja.params, jb.params);
                if (model::may_differ(region, record_of(a, pt.u, pt.p))) {
                    inside_differs += !same;
                } else {
                    ++outside;
                    if (!same) {
                        ++mismatches;
                        if (mismatches <= 3)
                            std::cout << "  differs outside the region at alpha " << alpha << " deg" << (old_fit ? " (old fit)" : "") << "\n";
                    }
                }
            }
        }
        INFO(ambiguity << ":" << source << ": " << region.describe());
        CHECK(mismatches == 0);
        CHECK(inside_differs > 0);  // the region is where the candidate changes something
        if (!region.everywhere) CHECK(outside > 0);
    }
    // Read at every alpha: CFY1, CYDRD, CYDTD (A-17, A-18, A-21 Z and D), CML1
    // CLDRD, CNDRD.
    CHECK(everywhere == 9);
}
