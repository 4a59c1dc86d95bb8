// Number formatting for messages, CSV and reports: shortest text that reads back to the same double.
#pragma once

#include <string>

namespace rocket::sim {

// Shortest round-trip decimal form of v ("-3", "0.4", "1e-09"); "nan", "inf", "-inf" for non-finite values.
std::string format_double(double v);

// v with `digits` significant digits ("%.*g"), for human-readable messages ("46.15", "1.2e-05").
std::string format_short(double v, int digits = 4);

}  // namespace rocket::sim
