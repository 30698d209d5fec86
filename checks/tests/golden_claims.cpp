// The thesis's claims (label `golden`): every check of golden/thesis_claims.json is measured on
// the thesis's runs and simulations and compared with the thesis value. A check recorded as
// discrepant must still be discrepant, with the measured value it records.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"

namespace {

// A recorded measured value carries 6 significant digits: it must match the fresh one to half a
// unit of the 6th digit (relative 5e-6), far below any tolerance, so a stale record fails loudly.
constexpr double kRecordAgreement = 5e-6;

const nlohmann::json& claims() {
    static const nlohmann::json doc = f15::golden::load_claims();
    return doc;
}

}  // namespace

TEST_CASE("every claim of THESIS-CLAIMS.md is in golden/thesis_claims.json", "[golden][claims]") {
    std::ifstream md(f15::golden::repository_root() + "/golden/THESIS-CLAIMS.md");
    std::set<std::string> ids;
    for (std::string line; std::getline(md, line);) {
        if (line.size() > 5 && line.rfind("| ", 0) == 0 && std::isupper(line[2]) && std::isdigit(line[3]) && line[4] == ' ') {
            ids.insert(line.substr(2, 2));
        }
    }
    REQUIRE(ids.size() == 34);
    std::set<std::string> in_golden;
    for (const auto& c : claims().at("claims")) in_golden.insert(c.at("id").get<std::string>());
    CHECK(in_golden == ids);
}

TEST_CASE("thesis claims: measured against the thesis, as golden/thesis_claims.json expects", "[golden][scorecard]") {
    const auto results = f15::golden::evaluate_claims(claims());
    std::cout << std::setprecision(6) << "\n[golden] claim check                                      thesis    measured   tol      status\n";
    int pending = 0;
    for (const auto& c : results) {
        if (c.status == "pending") ++pending;
        for (const auto& k : c.checks) {
            INFO(c.id << " " << k.measure);
            std::cout << "[golden] " << std::left << std::setw(48) << k.measure << std::right << std::setw(10) << k.thesis
                      << std::setw(12) << k.measured << std::setw(9) << k.tolerance << "  " << k.status << "\n";
            for (const auto& a : k.alternatives) {
                std::cout << "[golden]   alternative: " << a.reading << ": " << a.measured << " (" << a.status << ")\n";
                // A measured alternative must still give the value the file records.
                if (!a.measure.empty()) {
                    INFO("alternative " << a.measure);
                    if (std::isfinite(a.recorded))
                        CHECK(std::abs(a.measured - a.recorded) <= kRecordAgreement * std::max(1e-3, std::abs(a.recorded)));
                    else
                        CHECK_FALSE(std::isfinite(a.measured));
                }
            }
            if (k.expect == "discrepant") {
                CHECK(k.status == "discrepant");
                REQUIRE(std::isfinite(k.recorded));
                CHECK_FALSE(k.cause.empty());
                CHECK_FALSE(k.alternatives.empty());  // a discrepancy shows the other readings tried
                CHECK(std::abs(k.measured - k.recorded) <= kRecordAgreement * std::max(1e-3, std::abs(k.recorded)));
            } else if (k.expect == "reproduced") {
                CHECK(k.status == "reproduced");
            } else {
                CHECK(k.status != "discrepant");
            }
        }
    }
    std::cout << "[golden] " << results.size() << " claims, " << pending << " pending\n";
}
