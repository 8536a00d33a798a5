#pragma once
// Numbers as text: the shortest form that reads back to the same double ("0.1", "19", "1e-05").

#include <string>

namespace drivesweep {

// Shortest round-trip representation; "nan", "inf", "-inf" for non-finite values.
[[nodiscard]] std::string format_value(double x);

// Fixed number of significant digits for console and Markdown tables ("1.0998", "15.51").
[[nodiscard]] std::string format_significant(double x, int digits);

// format_significant for a table cell: "-" for a value that cannot be computed (NaN or
// infinity), never "nan" or "inf".
[[nodiscard]] std::string format_cell(double x, int digits);

}  // namespace drivesweep
