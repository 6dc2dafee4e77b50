#pragma once
// Number formatting for demo reports.

#include <string>

namespace ira::cli {

// "26,719"
std::string withThousands(std::size_t value);
// value with `digits` decimals and a unit: fixed(3.14159, 2, "ms") = "3.14 ms".
std::string fixed(double value, int digits, const std::string& unit = "");

}  // namespace ira::cli
