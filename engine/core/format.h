#pragma once

#include <string>

namespace dyret {

/// Shortest decimal text that reads back to exactly the same double ("0.275", "1e-05", "nan").
std::string formatNumber(double value);

/// Fixed-point text with `decimals` digits after the point, for tables people read.
std::string formatFixed(double value, int decimals);

}  // namespace dyret
