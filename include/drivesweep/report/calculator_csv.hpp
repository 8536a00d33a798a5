#pragma once
// The spec calculator's CSV: its configuration header block, a blank line, then the columns
// Time(s),Speed(mph),Accel(g),Force(N),Torque(Nm),Status one row per time step, and
// drivesweep's extra column Distance(m) after Status. The plain layout is the same rows under
// one header of drivesweep's names (time_s,speed_mph,...,distance_m), nothing else, for tools
// that read a CSV with no options. Speeds use the exact 1 mph = 0.44704 m/s (the calculator
// rounded to 2.237 mph per m/s); times are written to the decimals of the time step (0.02, not
// the accumulated 0.019999999999999997). A
// physical design's file lists its motor, ESC and pack in place of the speed factor, and its rows
// end with PhaseCurrent(A), PackCurrent(A) and PackVoltage(V) (phase_current_a, pack_current_a,
// pack_voltage_v).

#include <ostream>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

enum class CsvLayout { calculator, plain };

// Streams every row of the design's motion (front axle K_sys) to `out`.
void write_calculator_csv(std::ostream& out, const Design& d, const SimulationSettings& s,
                          CsvLayout layout = CsvLayout::calculator);

}  // namespace drivesweep
