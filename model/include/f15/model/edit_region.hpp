#pragma once
// Where a literal's rejected candidate (ModelVariant::use_candidate) can change the fast form:
// the alpha ranges on which some value or derivative it computes differs from the model as
// written, and the pitch-damping fits under which the edited family is read at all. Outside them
// the edited model gives the as-written model's bits, value and Jacobian alike.
//
// Derived from the tables the fast form is built from, not written by hand: the expanded
// literals the candidate changes (generated::expand_literals), and for each the block that reads
// it. A block of a family piecewise in alpha alone (generated::kAlphaPieces) is read only on the
// alpha intervals that select that piece (kAlphaIntervalPieces); CFX2's polynomials only from 20
// deg (the CFX blend); the CYRB bump only from its alpha guard. Anything else changed is read at
// every alpha: everywhere.
#include <string>
#include <string_view>
#include <vector>

#include "f15/model/evaluation_record.hpp"

namespace f15::model {

struct EditRegion {
    struct Range {
        double ral_lo, ral_hi;  // lo <= RAL < hi (rad, RAL = alpha deg / DEGRAD as the model forms it)
    };
    bool everywhere = false;
    std::vector<Range> ranges;  // where not everywhere
    unsigned fits = ~0u;        // bit 1 << PitchDampingFit of the fits under which the change is read
    std::string describe() const;  // e.g. "RAL in [0, 0.523599) rad (0 to 30 deg)"
};

// The region of the candidate (as use_candidate names it); std::invalid_argument as there.
EditRegion candidate_region(std::string_view ambiguity, std::string_view source);

// Whether a computation that evaluated the model as `record` says can see the edit: false only
// where every evaluation lies outside the region (or read none of its fits).
bool may_differ(const EditRegion& region, const EvaluationRecord& record);

}  // namespace f15::model
