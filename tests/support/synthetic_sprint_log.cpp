#include "support/synthetic_sprint_log.hpp"

#include <optional>
#include <random>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/exact_motion.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/torque_curve.hpp"

namespace drivesweep::test {

FitLog synthetic_log(const Truth& truth, double start_s, double t_end, double rate_hz,
                     const std::vector<Logged>& columns, unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  const Design& d = truth.design;
  std::optional<ExactMotion> spec;
  std::optional<PhysicalCurve> curve;
  std::optional<PhysicalMotion> physical;
  if (truth.settings.model == DriveModel::physical) {
    curve.emplace(physical_constants(d, Axle::front));
    physical.emplace(*curve);
  } else {
    const MotionConstants c = motion_constants(d, derive_constants(d), Axle::front);
    spec.emplace(
        clamped_motor_curve(c.stall_torque_nm, c.no_load_speed_rad_s, c.traction_limit_torque_nm),
        c.inertia_eq_kg_m2, c.k_sys_m_per_rad);
  }
  FitLog log;
  log.path = "synthetic.csv";
  for (const Logged& c : columns) {
    log.channels.push_back({c.column, c.quantity, 1.0, {}});
  }
  for (double t = 0.0; t <= t_end; t += jitter(engine) / rate_hz) {
    log.time_s.push_back(t);
    const double tau = t - start_s;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      double y = 0.0;
      const double omega =
          tau <= 0.0 ? 0.0 : (spec ? spec->motor_speed_at(tau) : physical->motor_speed_at(tau));
      switch (columns[k].quantity) {
        case LoggedQuantity::speed:
          y = tau <= 0.0 ? 0.0 : (spec ? spec->speed_at(tau) : physical->speed_at(tau));
          break;
        case LoggedQuantity::distance:
          y = tau <= 0.0 ? 0.0 : (spec ? spec->distance_at(tau) : physical->distance_at(tau));
          break;
        case LoggedQuantity::motor_speed:
          y = omega;
          break;
        case LoggedQuantity::battery_current:
          y = tau <= 0.0 ? 0.0 : curve->pack_draw(omega).pack_current_a;
          break;
        case LoggedQuantity::battery_voltage:
          y = tau <= 0.0 ? d.battery_voltage_v : curve->pack_draw(omega).pack_voltage_v;
          break;
        case LoggedQuantity::phase_current:
          y = tau <= 0.0 ? 0.0 : curve->phase_current(omega);
          break;
      }
      log.channels[k].values.push_back(y + columns[k].sd * noise(engine));
    }
  }
  return log;
}

std::vector<FreeParameter> free_parameters(const std::vector<std::string>& names) {
  std::vector<FreeParameter> out;
  for (const std::string& n : names) {
    const ParameterInfo* p = find_parameter(n);
    out.push_back({p, p->hard});
  }
  return out;
}

}  // namespace drivesweep::test
