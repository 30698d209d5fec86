#include "f15/model/variant.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace f15::model {

ModelVariant::ModelVariant() {
    // CYRB and CNRB as printed (spec section 6 family tables; A-22: the CYRB shape's lower beta
    // end -0.0872565 differs from its guard -0.0872665, both kept).
    constexpr double alpha_90_rad = 90.0 / 57.29577951;
    cyrb = {0.1640, 0.6108652, alpha_90_rad, 0.95993, -0.0872565, 0.1745329, 0.087266,
            0.6108652, -0.0872665, 0.1745329};
    cnrb = {0.034, 0.69813, alpha_90_rad, 1.0472, -0.174532, 0.34906, 0.087266,
            0.69813, -0.174532, 0.34906};
}

void ModelVariant::use_candidate(std::string_view ambiguity, std::string_view source) {
    bool found = false;
    std::string text;
    for (const auto& cand : generated::kLiteralCandidates) {
        if (ambiguity == cand.ambiguity && source == cand.source) {
            literals[cand.slot] = std::strtold(cand.text, nullptr);
            text += (text.empty() ? "" : ", ") + std::string(cand.text);
            found = true;
        }
    }
    if (ambiguity == "A-22" && source == "D") {  // Davison uses the guard value in the shape too
        cyrb.beta_start = -0.0872665;
        text = "-0.0872665";
        found = true;
    }
    if (!found) {
        std::string known;
        for (const auto& cand : generated::kLiteralCandidates) {
            known += std::string(known.empty() ? "" : ", ") + cand.ambiguity + "/" + cand.source;
        }
        throw std::invalid_argument("literal override: no numeric candidate '" + std::string(source) +
                                    "' for ambiguity '" + std::string(ambiguity) +
                                    "'; allowed: " + known + ", A-22/D");
    }
    overrides.push_back({std::string(ambiguity), std::string(source), text});
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on the inlined
    // operator+ chain of temporaries here.
    name.append("+").append(ambiguity).append(":").append(source);
}

void ModelVariant::round_literals_to_single() {
    for (auto& l : literals) l = static_cast<float>(l);
    for (BumpParams* b : {&cyrb, &cnrb}) {
        for (double* v : {&b->amplitude, &b->alpha_start, &b->alpha_end, &b->alpha_peak, &b->beta_start, &b->beta_end,
                          &b->beta_peak, &b->guard_alpha_min, &b->guard_beta_min, &b->guard_beta_max}) {
            *v = static_cast<float>(*v);
        }
    }
}

bool same_variant(const ModelVariant& a, const ModelVariant& b) {
    auto same_bits = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof(x)) == 0; };
    if (a.name != b.name || a.cmq != b.cmq || a.thrust != b.thrust || a.cndr_corrected != b.cndr_corrected) return false;
    for (std::size_t i = 0; i < a.literals.size(); ++i)  // element by element: long double has padding bytes
        if (!(a.literals[i] == b.literals[i] && std::signbit(a.literals[i]) == std::signbit(b.literals[i]))) return false;
    if (!same_bits(a.cyrb, b.cyrb) || !same_bits(a.cnrb, b.cnrb) || a.overrides.size() != b.overrides.size()) return false;
    for (std::size_t i = 0; i < a.overrides.size(); ++i)
        if (a.overrides[i].ambiguity != b.overrides[i].ambiguity || a.overrides[i].source != b.overrides[i].source ||
            a.overrides[i].text != b.overrides[i].text)
            return false;
    return true;
}

namespace {

void no_change(ModelVariant&) {}
void old_cmq(ModelVariant& v) { v.cmq = PitchDampingFit::baumann_old; }
void corrected_cndr(ModelVariant& v) { v.cndr_corrected = true; }
void single_literals(ModelVariant& v) { v.round_literals_to_single(); }

}  // namespace

// The one list of named variants: every help text, error message and the report read it.
const std::vector<NamedVariant>& named_variants() {
    static const std::vector<NamedVariant> table = {
        {"mcdonnell_1990", "the model as listed (default)", no_change, false},
        {"baumann_old_cmq", "Baumann's old pitch-damping fit CMMQ_OLD (thesis Figs. 4-2, 5-1)", old_cmq, true},
        {"cndr_corrected", "the thesis's Cn-delta-r correction: CNDRD halved at large negative elevator", corrected_cndr, true},
        // Not in the report's variants section: its effect is the tolerance floor of the
        // scorecard's checks (tolerance_from "real_literals"), shown there.
        {"mcdonnell_1990_real_literals", "every literal rounded to IEEE single, as a strict Fortran 77 compiler reads the listing",
         single_literals, false},
    };
    return table;
}

std::vector<std::string> variant_names() {
    std::vector<std::string> names;
    for (const auto& v : named_variants()) names.emplace_back(v.name);
    return names;
}

std::string variant_names_text(std::string_view separator) {
    std::string text;
    for (const auto& v : named_variants()) {
        if (!text.empty()) text += separator;
        text += v.name;
    }
    return text;
}

const NamedVariant& named_variant(std::string_view name) {
    for (const auto& v : named_variants())
        if (name == v.name) return v;
    throw std::invalid_argument("variant: unknown name '" + std::string(name) + "'; allowed: " + variant_names_text(", "));
}

ModelVariant variant_by_name(std::string_view name) {
    const NamedVariant& named = named_variant(name);
    ModelVariant v;
    v.name = named.name;
    named.apply(v);
    return v;
}

}  // namespace f15::model
