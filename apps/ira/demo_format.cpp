#include "demo_format.h"

#include <cstdio>

namespace ira::cli {

std::string withThousands(std::size_t value) {
  std::string digits = std::to_string(value);
  std::string out;
  const int n = static_cast<int>(digits.size());
  for (int i = 0; i < n; ++i) {
    out += digits[i];
    if ((n - i - 1) % 3 == 0 && i != n - 1) out += ',';
  }
  return out;
}

std::string fixed(double value, int digits, const std::string& unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return unit.empty() ? std::string(buffer) : std::string(buffer) + " " + unit;
}

}  // namespace ira::cli
