#include "f15/model/variant.hpp"

#include <cstdlib>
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
    name += "+" + std::string(ambiguity) + ":" + std::string(source);
}

std::vector<std::string> variant_names() {
    return {"mcdonnell_1990", "baumann_old_cmq", "cndr_corrected", "mcdonnell_1990_real_literals"};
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

ModelVariant variant_by_name(std::string_view name) {
    ModelVariant v;
    if (name == "mcdonnell_1990") return v;
    if (name == "baumann_old_cmq") {
        v.name = "baumann_old_cmq";
        v.cmq = PitchDampingFit::baumann_old;
        return v;
    }
    if (name == "cndr_corrected") {
        v.name = "cndr_corrected";
        v.cndr_corrected = true;
        return v;
    }
    if (name == "mcdonnell_1990_real_literals") {
        v.name = "mcdonnell_1990_real_literals";
        v.round_literals_to_single();
        return v;
    }
    std::string known;
    for (const auto& n : variant_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("variant: unknown name '" + std::string(name) + "'; allowed: " + known);
}

}  // namespace f15::model
