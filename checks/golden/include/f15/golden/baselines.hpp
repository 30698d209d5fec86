#pragma once
// Pinned baselines of the suite's own computed results (golden/baselines.json): every special
// point of every thesis run (type, parameter, state, eigenvalues, Hopf frequency and Lyapunov
// coefficient), every special point of every cycle family (type, parameter, period, extent),
// every codimension-2 point and end of every two-parameter curve, and every event of every
// simulation. Written only by `f15check bless` from a
// computed run; `f15check drift` recomputes and says what moved, by how much, and which claims
// each moved quantity touches.
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "f15/golden/scorecard.hpp"
#include "f15/golden/transcription_sensitivity.hpp"

namespace f15::aircraft {
struct RunResult;
struct CurveRunResult;
struct SimulationResult;
struct CycleRunResult;
}  // namespace f15::aircraft

namespace f15::golden {

// What one run of each kind pins: its section's entry for that run.
nlohmann::json equilibrium_baseline(const aircraft::RunResult& r);
nlohmann::json curve_baseline(const aircraft::CurveRunResult& r);
nlohmann::json simulation_baseline(const aircraft::SimulationResult& r);
nlohmann::json cycle_baseline(const aircraft::CycleRunResult& r);

// The baselines of the current model (with the current model edit, if any).
// kinds: only the sections of these run kinds (golden/run_kinds.hpp); empty: every section.
nlohmann::json compute_baselines(const std::vector<std::string>& kinds = {});
nlohmann::json load_baselines();  // golden/baselines.json; throws naming the file and field
void write_baselines(const nlohmann::json& b);  // atomically

// One pinned quantity that moved beyond its tolerance, or one structural change.
struct DriftItem {
    std::string what;          // e.g. "spin_elevator: HB 1 (branch 1): parameter"
    double old_value = 0.0, new_value = 0.0, tolerance = 0.0;
    std::vector<std::string> claims;  // the claims whose runs this quantity belongs to
    std::string note;          // for structural changes (points appearing or vanishing)
    std::string section;       // equilibria, cycles, curves or simulations
    std::string run;           // the run, cycle run, curve run or simulation ("" for a whole section)
    std::string point;         // the special point or event, e.g. "spin_elevator: HB 1 (branch 1)"
    std::string component;     // e.g. "state[3]", "eigenvalue 2 imag", "time"
    // parameter, state, eigenvalue, frequency, lyapunov1, period, time; structure for a change
    // of type, count, presence or error
    std::string kind;
    double location = 0.0;     // the point's parameter (a curve's first), or the event's time
    std::string location_name = "parameter";  // or "t"
    double relative_move = 0.0;  // |new - old| / (1 + |old|)
    // The largest relative moves of the point's state and eigenvalues, within tolerance or not.
    double point_state_move = 0.0, point_eigenvalue_move = 0.0;
    // A fragile item (a point or count marked fragile at bless, whose type or existence changed
    // under last-bit noise there): listed apart from the moves, never counted as one.
    bool fragile = false;
    std::string fragile_reason;  // the reason bless recorded
};

// The moves of one special point or event (or one structural change): drift's one line.
struct DriftPoint {
    std::string section, run, point;
    double location = 0.0;
    std::string location_name;          // "parameter" or "t" ("" for a structural change alone)
    std::vector<std::string> claims;
    int components = 0;                 // DriftItems behind it
    double times_tolerance = 0.0;       // max |change| / tolerance over its numbers
    std::string worst_component;
    // Largest relative moves (|change| / (1 + |old|)): of the state (a cycle's extents), and of the
    // eigenvalues (pinned at the equilibria's points only).
    double state_move = 0.0, eigenvalue_move = 0.0;
    std::vector<std::string> notes;     // its structural changes
    bool fragile = false;               // every item behind it is fragile
    std::string fragile_reason;
};
// One DriftPoint per point or event, those touching claims first, then structural changes, then
// by times_tolerance.
std::vector<DriftPoint> drift_points(const std::vector<DriftItem>& items);

// "" where the baselines were blessed on a machine with this machine's sine and cosine kernel
// (model::trigonometry_kernel); else a sentence saying which differ.
std::string trigonometry_mismatch(const nlohmann::json& baselines);

// Every pinned quantity (see compute_baselines) and every run, section and count: a run, section
// or point missing on either side is a structural item. Tolerances from the numerics' own
// precision (see baseline_comparison.cpp).
// Only the moves (fragile items left out: compare_with_baselines has both).
std::vector<DriftItem> compare_baselines(const nlohmann::json& old_b, const nlohmann::json& new_b,
                                         const nlohmann::json& claims);

// The moves, and apart from them the fragile items: points and counts marked fragile at bless
// (their type or existence changed under last-bit noise, or they come after such a point on its
// branch or family) that vanished, changed type, or moved beyond kFragileFactor times their
// tolerances (the looser rule: compared and listed, never a move).
struct DriftComparison {
    std::vector<DriftItem> moves, fragile;
};
DriftComparison compare_with_baselines(const nlohmann::json& old_b, const nlohmann::json& new_b, const nlohmann::json& claims);

// A move under noise beyond kSamePointLimit x the floor is not the same point moved by last-bit
// noise but another point taken for it (a branch that went elsewhere: low_alpha_elevator's ends
// moved by 30 in the elevator): the point is marked fragile, and the move does not enter its
// tolerance. Drift
// compares a fragile point so paired as vanished (a fragile item).
inline constexpr double kSamePointLimit = 1e3;
// The largest move of one pinned field between two points (absolute, or relative to 1 + |old|;
// over every component of an array); NaN where it is defined (not null) in one only.
double pinned_field_move(const nlohmann::json& a, const nlohmann::json& b, const std::string& key, bool relative);
// Whether a paired fragile point is another point taken for it (a field moved beyond
// kSamePointLimit x its floor): compared as vanished.
bool another_point(const std::string& section, const nlohmann::json& old_point, const nlohmann::json& new_point);
// The looser rule's factor for matched fragile points.
inline constexpr double kFragileFactor = 10.0;
// The double pipeline against the 50-digit truth of an LP or HB: |double - truth| within
// kTruthFactor x (the pinned error of the double against the truth + the noise spread seen at
// bless), and at least the numerics' floor of the quantity divided by kTruthFloorDivisor.
inline constexpr double kTruthFactor = 10.0;

// The numerics' own tolerance of a pinned quantity (the floor of every calibrated tolerance):
// section "equilibria", "cycles", "curves", "simulations"; key the pinned field ("parameter",
// "state", "eigenvalues", "frequency", "lyapunov1", "period", "min", "max", "parameters", "t",
// "hopf"). Absolute for parameters and times, else relative to 1 + |old value|.
double floor_tolerance(const std::string& section, const std::string& key);
bool relative_tolerance(const std::string& key);

// Pairs the pinned special points (or events) `op` with the new ones `np`: same type (and the
// same `within` field, "branch" or "curve", where given), mutual nearest in `where` ("parameter",
// "parameters" or "t"); a group left with as many old as new points is paired in order. Returns,
// per old point, the index of its new point or -1 (vanished, or its type changed).
std::vector<int> pair_points(const nlohmann::json& op, const nlohmann::json& np, const char* within, const char* where);

// The transcription-sensitivity study (SensitivityRow, TranscriptionSensitivity) is in
// f15/golden/transcription_sensitivity.hpp, included above.

}  // namespace f15::golden
