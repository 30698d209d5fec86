// libFuzzer target: `f15check eval` on arbitrary stdin. It must answer 0 with JSON or 2 with an
// error line, never crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    std::ostringstream out, err;
    const int rc = f15::cli::run_eval(in, out, err);
    if (rc != 0 && rc != 2) __builtin_trap();
    if (rc == 2 && !out.str().empty()) __builtin_trap();  // nothing half-written on stdout
    return 0;
}
