// Drift against the pinned baselines (label `drift`): the unchanged model reproduces
// golden/baselines.json exactly (the suite is deterministic); a model edit moves what it should
// and nothing else.
#include <catch2/catch.hpp>
#include <iostream>
#include <algorithm>
#include <functional>
#include <set>

#include "f15/golden/baselines.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"

namespace {

std::set<std::string> claims_touched(const std::vector<f15::golden::DriftItem>& items) {
    std::set<std::string> claims;
    for (const auto& d : items) claims.insert(d.claims.begin(), d.claims.end());
    return claims;
}

std::set<std::string> runs_moved(const std::vector<f15::golden::DriftItem>& items) {
    std::set<std::string> runs;
    for (const auto& d : items) runs.insert(d.what.substr(0, d.what.find(':')));
    return runs;
}

// The first entry of a section that has a non-empty array `key` (the baselines' own data).
std::string first_with(const nlohmann::json& section, const char* key) {
    for (const auto& [name, entry] : section.items())
        if (entry.contains(key) && entry[key].is_array() && !entry[key].empty()) return name;
    FAIL("no entry with " << key);
    return "";
}

// compare_with_baselines(edited, pinned): the structural items and the moves it reports, fragile or not.
std::vector<f15::golden::DriftItem> moves_after(const std::function<void(nlohmann::json&)>& edit) {
    static const nlohmann::json pinned = f15::golden::load_baselines();
    static const nlohmann::json claims = f15::golden::load_claims();
    nlohmann::json edited = pinned;
    edit(edited);
    // The moves and the fragile items (a change to a point marked fragile is listed as fragile).
    auto c = f15::golden::compare_with_baselines(edited, pinned, claims);
    c.moves.insert(c.moves.end(), c.fragile.begin(), c.fragile.end());
    return c.moves;
}

const nlohmann::json& claims_for_test() {
    static const nlohmann::json c = f15::golden::load_claims();
    return c;
}

bool names(const std::vector<f15::golden::DriftItem>& items, const std::string& text) {
    for (const auto& d : items)
        if (d.what.find(text) != std::string::npos || d.note.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("the unchanged model has no drift against golden/baselines.json", "[drift]") {
    f15::golden::set_model_edit({}, "");
    const auto baselines = f15::golden::load_baselines();
    const auto c = f15::golden::compare_with_baselines(baselines, f15::golden::compute_baselines(), f15::golden::load_claims());
    for (const auto& d : c.moves) std::cout << "[drift] moved: " << d.what << " " << d.old_value << " -> " << d.new_value << " " << d.note << "\n";
    for (const auto& d : c.fragile) std::cout << "[drift] fragile: " << d.what << " " << d.note << " (" << d.fragile_reason << ")\n";
    // The tolerances are calibrated against last-bit noise (issue #20): no move on any machine,
    // whatever its sine and cosine kernel (drift_calibration.cpp tests the other kernel and
    // literal noise). On the blessing machine the computation is bit-identical: nothing fragile
    // changes either.
    CHECK(c.moves.empty());
    if (f15::golden::trigonometry_mismatch(baselines).empty()) CHECK(c.fragile.empty());
}

TEST_CASE("the Cn-delta-r correction moves the rudder runs and nothing else", "[drift]") {
    // CNDRD multiplies the rudder deflection: every run and simulation with the rudder at 0 must
    // stay bit for bit; the rudder sweeps and the rudder recoveries must move (claim M1).
    f15::golden::set_model_edit([](f15::model::ModelVariant& v) { v.cndr_corrected = true; }, "cndr_corrected");
    const auto items = f15::golden::compare_baselines(f15::golden::load_baselines(), f15::golden::compute_baselines(),
                                                      f15::golden::load_claims());
    f15::golden::set_model_edit({}, "");
    const auto moved = runs_moved(items);
    for (const auto& r : moved) std::cout << "[drift] cndr_corrected moves " << r << "\n";
    CHECK(moved == std::set<std::string>{"spin_rudder", "spin_rudder_old_cmq", "spin_rudder_full_elevator", "spin_rudder_full_elevator_old_cmq",
                                         "spin_rudder_antispin", "spin_rudder_prospin"});
    // The claims a reviewer is told it touches (drift's "[claims ...]"), pinned: the rudder
    // sweeps (C2), the correction's own claim (M1) and the rudder recoveries (S2).
    CHECK(claims_touched(items) == std::set<std::string>{"C2", "M1", "S2"});
}

TEST_CASE("the old Cmq fit touches every claim read from a run with pitch rate", "[drift]") {
    // Pitch damping multiplies q, which is non-zero in every steady spin and turn: every claim
    // with runs moves, except C3 and M2 (claims without runs of their own). Pinned as measured.
    f15::golden::set_model_edit([](f15::model::ModelVariant& v) { v.cmq = f15::model::PitchDampingFit::baumann_old; }, "baumann_old_cmq");
    const auto items = f15::golden::compare_baselines(f15::golden::load_baselines(), f15::golden::compute_baselines(),
                                                      f15::golden::load_claims());
    f15::golden::set_model_edit({}, "");
    CHECK(claims_touched(items) == std::set<std::string>{"A1", "A2", "A3", "A4", "A5", "A6", "A7", "A8", "C1", "C2", "E1", "E2",
                                                         "E3", "E4", "E5", "E6", "E7", "E8", "M1", "M3", "S1", "S2", "S3", "T1",
                                                         "T2", "T3", "V1", "V2", "V3", "V4", "V5", "V6"});
}

TEST_CASE("a literal's rejected candidate moves the claims it should", "[drift]") {
    // A-27 (CMLR piece 1, RAL^4: the seed's -15.8 for -45.8) changes the rolling moment due to yaw
    // rate below 45 deg, so the low-alpha branch and its wing-rock Hopf point move.
    f15::golden::set_model_edit([](f15::model::ModelVariant& v) { v.use_candidate("A-27", "seed"); }, "A-27:seed");
    const auto items = f15::golden::compare_baselines(f15::golden::load_baselines(), f15::golden::compute_baselines(),
                                                      f15::golden::load_claims());
    f15::golden::set_model_edit({}, "");
    CHECK(runs_moved(items).count("low_alpha_elevator") == 1);
    bool touches_e1 = false;
    for (const auto& d : items)
        for (const auto& c : d.claims) touches_e1 = touches_e1 || c == "E1";
    CHECK(touches_e1);
}

TEST_CASE("compare_baselines reads every pinned quantity, run and section", "[drift]") {
    // Fast (no run is computed): the pinned file against itself edited in one place each. An
    // unread field, an unreported new run or a silently skipped section leaves a case empty.
    using nlohmann::json;
    CHECK(moves_after([](json&) {}).empty());
    const json b = f15::golden::load_baselines();
    const std::string run = first_with(b["equilibria"], "special_points");
    const std::string curve = first_with(b["curves"], "special_points");
    const std::string cycle = first_with(b["cycles"], "special_points");
    const std::string sim = first_with(b["simulations"], "events");
    CHECK(names(moves_after([&](json& e) { e["equilibria"][run]["branches"] = e["equilibria"][run]["branches"].get<int>() + 1; }),
                run + ": branches"));
    CHECK(names(moves_after([&](json& e) { e["curves"][curve]["curves"] = e["curves"][curve]["curves"].get<int>() + 1; }), curve + ": curves"));
    CHECK(names(moves_after([&](json& e) { e["cycles"][cycle]["orbits"] = e["cycles"][cycle]["orbits"].get<int>() + 1; }), cycle + ": orbits"));
    CHECK(names(moves_after([&](json& e) {
                    auto& u = e["cycles"][cycle]["special_points"][0]["unstable_before"];
                    u = u.get<int>() + 1;
                }),
                "unstable_before"));
    CHECK(names(moves_after([&](json& e) {
                    auto& u = e["cycles"][cycle]["special_points"][0]["unstable_after"];
                    u = u.get<int>() + 1;
                }),
                "unstable_after"));
    CHECK(names(moves_after([&](json& e) {
                    auto& x = e["simulations"][sim]["events"][0]["state"][3];
                    x = x.get<double>() + 0.5;
                }),
                ": state[3]"));
    CHECK(names(moves_after([&](json& e) { e.erase("cycles"); }), "'cycles' is missing from the baselines"));
    CHECK(names(moves_after([&](json& e) { e.erase("curves"); }), "'curves' is missing from the baselines"));
    CHECK(names(moves_after([&](json& e) { e["equilibria"].erase(run); }), "run not in the baselines"));
    CHECK(names(moves_after([&](json& e) { e["cycles"].erase(cycle); }), "cycle run not in the baselines"));
    CHECK(names(moves_after([&](json& e) { e["simulations"].erase(sim); }), "simulation not in the baselines"));
    // One line per point: a special point moved in its parameter and its state is one DriftPoint,
    // with its parameter, the claims of its run and the largest relative state move.
    const auto items = moves_after([&](json& e) {
        auto& p = e["equilibria"][run]["special_points"][0];
        p["parameter"] = p["parameter"].get<double>() + 1e-3;
        p["state"][2] = p["state"][2].get<double>() + 1e-2;
    });
    CHECK(items.size() == 2);
    const auto points = f15::golden::drift_points(items);
    REQUIRE(points.size() == 1);
    CHECK(points[0].location_name == "parameter");
    CHECK(points[0].times_tolerance > 1);
    CHECK(points[0].state_move > 0);
    CHECK(points[0].components == 2);
}

TEST_CASE("special points are paired by type and nearest parameter, not by index", "[drift]") {
    // One point removed from the middle of a run: one structural item (it vanished), every later
    // point still paired with its own.
    using nlohmann::json;
    const json b = f15::golden::load_baselines();
    std::string run;
    for (const auto& [name, r] : b["equilibria"].items())
        if (r.contains("special_points") && r["special_points"].size() >= 6 && !r.contains("fragile") &&
            std::none_of(r["special_points"].begin(), r["special_points"].end(), [](const json& p) { return p.contains("fragile"); })) {
            run = name;
            break;
        }
    REQUIRE(!run.empty());
    const auto items = moves_after([&](json& e) {
        auto& pts = e["equilibria"][run]["special_points"];
        pts.erase(pts.begin() + 2);
    });
    for (const auto& d : items) std::cout << "[drift] " << d.what << ": " << d.note << "\n";
    REQUIRE(items.size() == 1);
    CHECK(items[0].note.find("appeared") != std::string::npos);  // the pinned file lacks it: the new run has it
    // And the other way: the new results lack one point of the pinned.
    static const json claims = f15::golden::load_claims();
    json fewer = b;
    auto& pts = fewer["equilibria"][run]["special_points"];
    pts.erase(pts.begin() + 2);
    const auto back = f15::golden::compare_baselines(b, fewer, claims);
    REQUIRE(back.size() == 1);
    CHECK(back[0].note.find("vanished") != std::string::npos);
}

TEST_CASE("fragile points and counts are listed apart, compared by the looser rule", "[drift]") {
    using nlohmann::json;
    const json b = f15::golden::load_baselines();
    static const json claims = f15::golden::load_claims();
    // The fragile points bless found: reasons given, and among them low_alpha_elevator's.
    int fragile = 0;
    bool low_alpha = false;
    std::string run;
    std::size_t index = 0;
    for (const auto& [name, r] : b["equilibria"].items())
        for (std::size_t i = 0; i < r.value("special_points", json::array()).size(); ++i)
            if (r["special_points"][i].contains("fragile")) {
                ++fragile;
                low_alpha = low_alpha || name == "low_alpha_elevator";
                run = name;
                index = i;
            }
    for (const auto& [name, r] : b["cycles"].items())
        for (const auto& p : r.value("special_points", json::array())) fragile += p.contains("fragile");
    std::cout << "[drift] fragile points in the baselines: " << fragile << "\n";
    REQUIRE(!run.empty());
    CHECK(low_alpha);
    // A fragile point vanishing: a fragile item, not a move.
    json without = b;
    auto& pts = without["equilibria"][run]["special_points"];
    pts.erase(pts.begin() + long(index));
    const auto c = f15::golden::compare_with_baselines(b, without, claims);
    CHECK(c.moves.empty());
    REQUIRE(c.fragile.size() == 1);
    CHECK(c.fragile[0].fragile_reason == b["equilibria"][run]["special_points"][index]["fragile"].get<std::string>());
    // Present and moved beyond the looser rule (kFragileFactor x its tolerance): listed as a
    // fragile item with the size of its move, not a move; within it: nothing.
    json moved = b;
    auto& p = moved["equilibria"][run]["special_points"][index];
    const double tol = p["tolerances"]["parameter"].get<double>();
    p["parameter"] = p["parameter"].get<double>() + 2 * f15::golden::kFragileFactor * tol;
    const auto far = f15::golden::compare_with_baselines(b, moved, claims);
    CHECK(far.moves.empty());
    REQUIRE(!far.fragile.empty());  // its parameter (and, where it has a truth, its distance from the truth)
    for (const auto& d : far.fragile) CHECK(d.point == far.fragile[0].point);
    CHECK(far.fragile[0].component.find("parameter") == 0);
    json near = b;
    auto& q = near["equilibria"][run]["special_points"][index];
    q["parameter"] = q["parameter"].get<double>() + 0.5 * f15::golden::kFragileFactor * tol;
    const auto close = f15::golden::compare_with_baselines(b, near, claims);
    CHECK(close.moves.empty());
    for (const auto& d : close.fragile) CHECK(d.kind == "truth");  // only its distance from a truth, if it has one
}

TEST_CASE("malformed calibration fields are rejected naming the field", "[drift]") {
    using nlohmann::json;
    json b = f15::golden::load_baselines();
    std::string run;
    for (const auto& [name, r] : b["equilibria"].items())
        if (!r.value("special_points", json::array()).empty()) {
            run = name;
            break;
        }
    b["equilibria"][run]["special_points"][0]["tolerances"]["parameter"] = -1.0;
    const std::string v = f15::golden::golden_schema_violation(b, "f15check-baselines/1");
    INFO(v);
    CHECK(v.find("tolerances") != std::string::npos);
    CHECK(v.find("parameter") != std::string::npos);
    json c = f15::golden::load_baselines();
    c["equilibria"][run]["special_points"][0]["truth"] = {{"parameter", "x"}};
    const std::string w = f15::golden::golden_schema_violation(c, "f15check-baselines/1");
    INFO(w);
    CHECK(w.find("truth") != std::string::npos);
    // A baselines file of before the calibration (no tolerances) still reads: the floors apply.
    json old = f15::golden::load_baselines();
    old.erase("calibration");
    for (auto& [name, r] : old["equilibria"].items())
        for (auto& p : r["special_points"]) {
            p.erase("tolerances");
            p.erase("noise_spread");
            p.erase("truth");
        }
    CHECK(f15::golden::golden_schema_violation(old, "f15check-baselines/1").empty());
    CHECK(f15::golden::compare_baselines(old, old, claims_for_test()).empty());
}
