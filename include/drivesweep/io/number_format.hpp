#pragma once
// Numbers as text: the shortest form that reads back to the same double ("0.1", "19", "1e-05").

#include <string>
#include <string_view>

namespace drivesweep {

// Shortest round-trip representation; "nan", "inf", "-inf" for non-finite values.
[[nodiscard]] std::string format_value(double x);

// x to as many decimals as `step` is written with ("0.06" for an x that accumulated to
// 0.06000000000000001 in steps of 0.02; "5" for 4.999999999999998), in its shortest form. For
// the times of a fixed time step.
[[nodiscard]] std::string format_at_step(double x, double step);

// Fixed number of significant digits for console and Markdown tables ("1.0998", "15.51").
[[nodiscard]] std::string format_significant(double x, int digits);

// format_significant for a table cell: "-" for a value that cannot be computed (NaN or
// infinity), never "nan" or "inf".
[[nodiscard]] std::string format_cell(double x, int digits);

// A count and its noun: "1 design", "3979612 designs" (the count as format_value writes it).
[[nodiscard]] std::string format_count(double n, std::string_view noun);

}  // namespace drivesweep
