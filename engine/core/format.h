#pragma once

#include <string>
#include <vector>

namespace dyret {

/// Shortest decimal text that reads back to exactly the same double ("0.275", "1e-05", "nan").
std::string formatNumber(double value);

/// Fixed-point text with `decimals` digits after the point, for tables people read.
std::string formatFixed(double value, int decimals);

/// "a,b,,c" as its fields, empty ones kept ("a," is "a" and ""), so a stray comma is seen.
std::vector<std::string> splitOnCommas(const std::string& text);

/// A name that is safe as a file name: 1..100 letters, digits, '.', '-', '+' or '_', not
/// starting with '.'.
bool isFileName(const std::string& name);

}  // namespace dyret
