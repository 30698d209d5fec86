#include "f15/model/edit_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "f15/model/generated_slots.hpp"
#include "f15/model/variant.hpp"

namespace f15::model {
namespace {

namespace gen = generated;
constexpr double DEGRAD = 57.29577951;  // the fast form's (fast_model.cpp): RAL = alpha / DEGRAD
constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<double, gen::kExpandedCount> expanded(const std::array<long double, gen::kSlotCount>& literals) {
    std::array<double, gen::kExpandedCount> e{};
    gen::expand_literals(literals.data(), e.data());
    return e;
}

// The expanded literals slot `slot` feeds: those that change when it takes `value`, or when it
// changes by much (which shows every entry its piece's expansion writes, whatever the value).
std::vector<std::size_t> expanded_entries(std::size_t slot, long double value) {
    const auto base = expanded(gen::kDefaultLiterals);
    std::vector<std::size_t> out;
    for (const long double v : {value, 2.0L * gen::kDefaultLiterals[slot] + 1.0L}) {
        auto literals = gen::kDefaultLiterals;
        literals[slot] = v;
        const auto e = expanded(literals);
        for (std::size_t i = 0; i < e.size(); ++i)
            if (std::memcmp(&e[i], &base[i], sizeof(double)) != 0 && std::find(out.begin(), out.end(), i) == out.end())
                out.push_back(i);
    }
    return out;
}

bool in_block(std::size_t i, const gen::AlphaLane& lane) {
    return i >= static_cast<std::size_t>(lane.base) && i <= static_cast<std::size_t>(lane.base + lane.degree);
}

// Interval k of the alpha interval search (generated_slots.hpp): starts[k - 1] <= RAL < starts[k]
// (k = 0 is NaN, which the record counts as everywhere; the last interval is open above).
EditRegion::Range interval(std::size_t k) {
    const double hi = k < gen::kAlphaIntervalStartCount && !std::isnan(gen::kAlphaIntervalStarts[k]) ? gen::kAlphaIntervalStarts[k] : kInf;
    return {gen::kAlphaIntervalStarts[k - 1], hi};
}

unsigned all_fits() { return (1u << static_cast<int>(PitchDampingFit::mcdonnell_new)) | (1u << static_cast<int>(PitchDampingFit::baumann_old)); }

// Expanded literal i of slot `slot`'s family: where the fast form reads it.
void add_entry(EditRegion& r, std::size_t slot, std::size_t i) {
    const bool in_lane = std::any_of(gen::kAlphaLanes.begin(), gen::kAlphaLanes.end(), [&](const auto& l) { return in_block(i, l); });
    for (std::size_t g = 0; g < gen::kAlphaPieceCount && !in_lane; ++g) {
        if (!in_block(i, gen::kAlphaPieces[g])) continue;
        // A piece of a family piecewise in alpha alone: read on the intervals that select it.
        for (std::size_t k = 1; k < gen::kAlphaIntervalCount; ++k)
            for (std::size_t f = 0; f < gen::kAlphaIntervalFamilyCount; ++f) {
                if (gen::kAlphaIntervalPieces[k][f] != g) continue;
                r.ranges.push_back(interval(k));
                // The old pitch-damping fit is read only by a model with that fit.
                r.fits |= std::string_view(gen::kAlphaIntervalFamilies[f]) == "CMMQ_OLD"
                              ? 1u << static_cast<int>(PitchDampingFit::baumann_old)
                              : all_fits();
            }
        return;
    }
    if (std::string_view(gen::kSlotInfo[slot].family) == "CFX2") {
        // CFX2 enters the CFX blend only from A1 = 20 deg (fast_model.cpp: cfx_blend, and the
        // Jacobian's blend): below, its value and slope are computed or not, but never used.
        static const double A1 = 20.0 / DEGRAD;
        r.ranges.push_back({A1, kInf});
        r.fits |= all_fits();
        return;
    }
    r.everywhere = true;
    r.fits |= all_fits();
}

bool same_bump(const BumpParams& a, const BumpParams& b) { return std::memcmp(&a, &b, sizeof(BumpParams)) == 0; }

}  // namespace

EditRegion candidate_region(std::string_view ambiguity, std::string_view source) {
    const ModelVariant base;
    ModelVariant edited;
    edited.use_candidate(ambiguity, source);
    EditRegion r;
    r.fits = 0;
    for (std::size_t s = 0; s < gen::kSlotCount; ++s)
        if (edited.literals[s] != base.literals[s])
            for (const std::size_t i : expanded_entries(s, edited.literals[s])) add_entry(r, s, i);
    // A bump is zero, and so are its slopes, below its alpha guard (fast_model.cpp: bump, bump_d).
    for (const auto& [a, b] : {std::pair{&base.cyrb, &edited.cyrb}, std::pair{&base.cnrb, &edited.cnrb}})
        if (!same_bump(*a, *b)) {
            r.ranges.push_back({std::min(a->guard_alpha_min, b->guard_alpha_min), kInf});
            r.fits |= all_fits();
        }
    // What a candidate does not change today, and would make the change read everywhere.
    if (edited.cmq != base.cmq || edited.thrust != base.thrust || edited.cndr_corrected != base.cndr_corrected) {
        r.everywhere = true;
        r.fits |= all_fits();
    }
    if (r.everywhere) r.ranges.clear();
    // Adjacent intervals as one range.
    std::sort(r.ranges.begin(), r.ranges.end(), [](const auto& a, const auto& b) { return a.ral_lo < b.ral_lo; });
    std::vector<EditRegion::Range> merged;
    for (const auto& g : r.ranges) {
        if (!merged.empty() && g.ral_lo <= merged.back().ral_hi) merged.back().ral_hi = std::max(merged.back().ral_hi, g.ral_hi);
        else merged.push_back(g);
    }
    r.ranges = std::move(merged);
    return r;
}

bool may_differ(const EditRegion& region, const EvaluationRecord& record) {
    for (int f = 0; f < EvaluationRecord::kFits; ++f) {
        if ((region.fits & (1u << f)) == 0 || !record.evaluated(f)) continue;
        if (region.everywhere || !std::isfinite(record.alpha_sum[f])) return true;
        // RAL as the model forms it: division by DEGRAD keeps the order, so the hull's ends bound it.
        const double lo = record.alpha_lo[f] / DEGRAD, hi = record.alpha_hi[f] / DEGRAD;
        if (std::any_of(region.ranges.begin(), region.ranges.end(),
                        [&](const EditRegion::Range& g) { return hi >= g.ral_lo && lo < g.ral_hi; }))
            return true;
    }
    return false;
}

std::string EditRegion::describe() const {
    if (fits == 0) return "nowhere";
    std::ostringstream s;
    s.precision(6);
    if (everywhere) s << "every alpha";
    for (std::size_t i = 0; i < ranges.size(); ++i)
        s << (i ? ", " : "") << "RAL in [" << ranges[i].ral_lo << ", " << ranges[i].ral_hi << ") rad";
    if (fits == 1u << static_cast<int>(PitchDampingFit::baumann_old)) s << ", old pitch-damping fit only";
    return s.str();
}

}  // namespace f15::model
