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

// Every field equal, the floating ones bit for bit: the same model, named alike (an edit that
// leaves a run's variant so changes nothing the run computes).
bool same_variant(const ModelVariant& a, const ModelVariant& b);

// A named variant: its change to the default model (mcdonnell_1990). The table in variant.cpp is
// the one list of them; help texts, error messages and the report read it.
struct NamedVariant {
    const char* name;
    const char* description;
    void (*apply)(ModelVariant&);  // the change, applied on top of any variant
    bool in_report;                // compared with the baseline model in the report's variants section
};
const std::vector<NamedVariant>& named_variants();
// Throws std::invalid_argument listing the known names for an unknown one.
const NamedVariant& named_variant(std::string_view name);
ModelVariant variant_by_name(std::string_view name);
std::vector<std::string> variant_names();
// The names joined by separator, e.g. "mcdonnell_1990, baumann_old_cmq, ...".
std::string variant_names_text(std::string_view separator);

}  // namespace f15::model
