#pragma once
// A model variant is a value: which pitch-damping fit, how thrust is read, and the literal table
// (every printed coefficient of the polynomial families, any of which may be overridden by a
// rejected candidate of the spec's ambiguity table for sensitivity studies).
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "f15/model/generated_slots.hpp"

namespace f15::model {

enum class PitchDampingFit { mcdonnell_new, baumann_old };
enum class ThrustInput { per_engine, total_thrust };

// Parameters of a compact-support bump (CYRB, CNRB), radians.
struct BumpParams {
    double amplitude, alpha_start, alpha_end, alpha_peak;
    double beta_start, beta_end, beta_peak;  // the shape's ends
    double guard_alpha_min, guard_beta_min, guard_beta_max;  // zero outside these (as printed)
};

struct AppliedOverride {
    std::string ambiguity;  // e.g. "A-27"
    std::string source;     // "seed", "Z" or "D"
    std::string text;       // the literal put in
};

struct ModelVariant {
    std::string name = "mcdonnell_1990";
    PitchDampingFit cmq = PitchDampingFit::mcdonnell_new;
    ThrustInput thrust = ThrustInput::per_engine;
    // The thesis's Cn-delta-r correction (f15::reference::CNDR_CORRECTION): CNDRD halved at
    // large negative elevator.
    bool cndr_corrected = false;
    // Every printed literal of the polynomial families (long double, from its decimal text), in
    // the order of generated::kSlotInfo.
    std::array<long double, generated::kSlotCount> literals = generated::kDefaultLiterals;
    BumpParams cyrb, cnrb;
    std::vector<AppliedOverride> overrides;

    ModelVariant();

    // Replace the chosen literal(s) of an ambiguity by the reading of one source. Throws
    // std::invalid_argument naming the ambiguities that have numeric candidates when none fits.
    void use_candidate(std::string_view ambiguity, std::string_view source);

    // Every literal of the fits and bumps rounded to IEEE single, as a strict Fortran 77 compiler
    // reads the listing's REAL constants (spec section 13). The difference this makes to a result
    // is the floor of any comparison with the thesis's printed numbers.
    void round_literals_to_single();
};

// The named variants: "mcdonnell_1990" (default), "baumann_old_cmq", "cndr_corrected" (the
// thesis's Cn-delta-r correction) and "mcdonnell_1990_real_literals" (round_literals_to_single).
// Throws
// std::invalid_argument listing the known names for anything else.
ModelVariant variant_by_name(std::string_view name);
std::vector<std::string> variant_names();

}  // namespace f15::model
