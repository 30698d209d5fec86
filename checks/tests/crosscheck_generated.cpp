// The generated family sources are committed; this check fails when they no longer match what
// tools/gen_families.py makes from model/spec/coefficients.json (an edit to one without the other).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

TEST_CASE("generated family sources are up to date with the spec JSON", "[crosscheck][generated]") {
    const std::string cmd = std::string("python3 ") + F15_SOURCE_DIR + "/tools/gen_families.py --check";
    CHECK(std::system(cmd.c_str()) == 0);
}
