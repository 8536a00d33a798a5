#include "drivesweep/report/calculator_csv.hpp"

#include <cmath>
#include <string>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/model/trajectory.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

namespace {

// Each column: its header in the calculator's layout and in the plain one.
struct Column {
  const char* calculator;
  const char* plain;
};
constexpr Column kColumns[] = {{"Time(s)", "time_s"},        {"Speed(mph)", "speed_mph"},
                               {"Accel(g)", "accel_g"},      {"Force(N)", "force_n"},
                               {"Torque(Nm)", "torque_nm"},  {"Status", "status"},
                               {"Distance(m)", "distance_m"}};
// A physical design's rows end with its currents and the pack's voltage.
constexpr Column kPhysicalColumns[] = {{"PhaseCurrent(A)", "phase_current_a"},
                                       {"PackCurrent(A)", "pack_current_a"},
                                       {"PackVoltage(V)", "pack_voltage_v"}};

// A value that cannot be computed (NaN or infinity at the extremes of the inputs' ranges) is an
// empty field, as in results.csv: never "nan" or "inf" in the file.
std::string field(double x) { return std::isfinite(x) ? format_value(x) : std::string(); }

void write_configuration(std::ostream& out, const Design& d, const SimulationSettings& s) {
  const auto v = field;
  out << "--- CONFIGURATION SPECS ---\n"
      << "Total Weight (lb)," << v(d.total_weight_lb) << "\n"
      << "Battery Voltage (V)," << v(d.battery_voltage_v) << "\n"
      << "Motor KV," << v(d.motor_kv_rpm_per_volt) << "\n"
      << "Gearbox Reduction," << v(d.gearbox_reduction) << "\n"
      << "--------------------------,\n"
      << "Front Wheel Diameter (in)," << v(d.front_wheel_diameter_in) << "\n"
      << "Front Pulley (Driven)," << v(d.front_pulley_teeth) << "\n"
      << "Motor Pulley (Front Driving)," << v(d.front_motor_pulley_teeth) << "\n"
      << "--------------------------,\n"
      << "Rear Wheel Diameter (in)," << v(d.rear_wheel_diameter_in) << "\n"
      << "Rear Pulley (Driven)," << v(d.rear_pulley_teeth) << "\n"
      << "Motor Pulley (Rear Driving)," << v(d.rear_motor_pulley_teeth) << "\n"
      << "--------------------------,\n"
      << "Current Limit (A)," << v(d.current_limit_a) << "\n"
      << "Coeff of Friction (mu)," << v(d.friction_coefficient) << "\n"
      << "Drivetrain Efficiency," << v(d.drivetrain_efficiency) << "\n";
  if (s.model == DriveModel::physical) {
    // The physical model's parts in place of the speed factor it does not use; a limit or heat
    // capacity not given is an empty field.
    const auto given = [&](double x) { return x > 0.0 ? v(x) : std::string(); };
    out << "Model,physical\n"
        << "Motor Resistance (ohm)," << v(d.motor_resistance_ohm) << "\n"
        << "Motor No-Load Current (A)," << v(d.motor_no_load_current_a) << "\n"
        << "Motors Per Side," << v(d.motors_per_side) << "\n"
        << "Battery Resistance (ohm)," << v(d.battery_resistance_ohm) << "\n"
        << "ESC Battery Current Limit (A)," << given(d.esc_battery_current_limit_a) << "\n"
        << "Rolling Resistance Coefficient," << v(d.rolling_resistance_coefficient) << "\n"
        << "Motor Heat Capacity (J/K)," << given(d.motor_heat_capacity_j_per_k) << "\n";
  } else {
    out << "Speed Factor," << v(d.speed_factor) << "\n";
  }
  out << "Method," << to_string(s.method) << "\n"
      << "Time Step (s)," << v(s.time_step_s) << "\n"
      << "Total Simulation Time (s)," << v(s.total_time_s) << "\n\n";
}

}  // namespace

void write_calculator_csv(std::ostream& out, const Design& d, const SimulationSettings& s,
                          CsvLayout layout) {
  if (layout == CsvLayout::calculator) write_configuration(out, d, s);
  const bool physical = s.model == DriveModel::physical;
  const auto header = [&](const Column& c) {
    return layout == CsvLayout::plain ? c.plain : c.calculator;
  };
  for (const Column& c : kColumns) out << (&c == kColumns ? "" : ",") << header(c);
  if (physical) {
    for (const Column& c : kPhysicalColumns) out << ',' << header(c);
  }
  out << "\n";
  for_each_row(d, s, [&](const EulerRow& r) {
    out << format_at_step(r.time_s, s.time_step_s) << ','
        << field(units::mph_from_m_per_s(r.speed_m_per_s)) << ','
        << field(r.accel_m_per_s2 / units::kStandardGravity) << ',' << field(r.force_n) << ','
        << field(r.torque_nm) << ',' << (r.traction_limited ? "LIMIT" : "MOTOR") << ','
        << field(r.distance_m);
    if (physical) {
      out << ',' << field(r.phase_current_a) << ',' << field(r.pack_current_a) << ','
          << field(r.pack_voltage_v);
    }
    out << '\n';
  });
}

}  // namespace drivesweep
