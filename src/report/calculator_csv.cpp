#include "drivesweep/report/calculator_csv.hpp"

#include <cmath>
#include <string>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/trajectory.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

void write_calculator_csv(std::ostream& out, const Design& d, const SimulationSettings& s) {
  // A value that cannot be computed (NaN or infinity at the extremes of the inputs' ranges) is
  // an empty field, as in results.csv: never "nan" or "inf" in the file.
  const auto v = [](double x) { return std::isfinite(x) ? format_value(x) : std::string(); };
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
      << "Drivetrain Efficiency," << v(d.drivetrain_efficiency) << "\n"
      << "Speed Factor," << v(d.speed_factor) << "\n"
      << "Method," << to_string(s.method) << "\n"
      << "Time Step (s)," << v(s.time_step_s) << "\n"
      << "Total Simulation Time (s)," << v(s.total_time_s) << "\n\n"
      << "Time(s),Speed(mph),Accel(g),Force(N),Torque(Nm),Status,Distance(m)\n";
  const DriveConstants c = derive_constants(d);
  for_each_row(motion_constants(d, c, Axle::front), s, [&](const EulerRow& r) {
    out << v(r.time_s) << ',' << v(units::mph_from_m_per_s(r.speed_m_per_s)) << ','
        << v(r.accel_m_per_s2 / units::kStandardGravity) << ',' << v(r.force_n) << ','
        << v(r.torque_nm) << ',' << (r.traction_limited ? "LIMIT" : "MOTOR") << ','
        << v(r.distance_m) << '\n';
  });
}

}  // namespace drivesweep
