// The thesis's claims on equilibria (label `golden`): every check of golden/thesis_claims.json is
// measured on the thesis's runs (checks/f15/runs) and compared with the thesis value. A check
// recorded as discrepant must still be discrepant, with the measured value it records.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "golden_measurements.hpp"

using nlohmann::json;

namespace {

const json& claims_file() {
    static const json doc = [] {
        std::ifstream in(std::string(F15_SOURCE_DIR) + "/golden/thesis_claims.json");
        REQUIRE(in.good());
        return json::parse(in);
    }();
    return doc;
}

// A recorded measured value carries 6 significant digits: it must match the fresh one to half a
// unit of the 6th digit (relative 5e-6), far below any tolerance, so a stale record fails loudly.
constexpr double kRecordAgreement = 5e-6;

}  // namespace

TEST_CASE("every claim of THESIS-CLAIMS.md is in golden/thesis_claims.json", "[golden][claims]") {
    std::ifstream md(std::string(F15_SOURCE_DIR) + "/golden/THESIS-CLAIMS.md");
    std::set<std::string> ids;
    for (std::string line; std::getline(md, line);) {
        if (line.size() > 5 && line.rfind("| ", 0) == 0 && std::isupper(line[2]) && std::isdigit(line[3]) && line[4] == ' ') {
            ids.insert(line.substr(2, 2));
        }
    }
    REQUIRE(ids.size() == 34);
    std::set<std::string> in_golden;
    for (const auto& c : claims_file().at("claims")) in_golden.insert(c.at("id").get<std::string>());
    CHECK(in_golden == ids);
    CHECK(claims_file().at("schema") == "f15check-thesis-claims/1");
}

TEST_CASE("thesis claims on equilibria: measured against the thesis", "[golden][equilibria]") {
    const auto& measures = f15::checks::claim_measurements();
    std::cout << std::setprecision(6);
    std::cout << "\n[golden] claim check                                      thesis    measured   tol      status\n";
    for (const auto& claim : claims_file().at("claims")) {
        for (const auto& c : claim.at("checks")) {
            const std::string key = c.at("measure");
            INFO(claim.at("id").get<std::string>() << " " << key);
            REQUIRE(measures.count(key) == 1);
            const double measured = measures.at(key)();
            const double thesis = c.at("thesis");
            double tol = c.at("tolerance");
            if (c.value("tolerance_from", "") == "real_literals") {
                REQUIRE(measures.count(key + "@real_literals") == 1);
                tol += std::abs(measured - measures.at(key + "@real_literals")());
            }
            const bool within = std::isfinite(measured) && std::abs(measured - thesis) <= tol;
            const std::string expect = c.at("expect");
            std::cout << "[golden] " << std::left << std::setw(48) << key << std::right << std::setw(10) << thesis
                      << std::setw(12) << measured << std::setw(9) << tol << "  "
                      << (within ? (std::abs(measured - thesis) <= 0.5 * c.at("precision").get<double>() ? "reproduced" : "reproduced-within-tolerance") : "discrepant")
                      << "\n";
            if (expect == "discrepant") {
                CHECK_FALSE(within);
                REQUIRE(c.contains("measured"));
                REQUIRE(c.contains("cause"));
                const double recorded = c.at("measured");
                CHECK(std::abs(measured - recorded) <= kRecordAgreement * std::max(1e-3, std::abs(recorded)));
            } else {
                CHECK(within);
                if (expect == "reproduced") CHECK(std::abs(measured - thesis) <= 0.5 * c.at("precision").get<double>());
            }
        }
    }
}
