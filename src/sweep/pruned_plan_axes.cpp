#include "sweep/pruned_plan_axes.hpp"

#include <algorithm>

namespace drivesweep {
namespace {

// The parameters of K_front and K_rear besides the wheels (eqs. 62-64).
bool sets_gearbox_or_belt(double Design::*member) {
  return member == &Design::gearbox_reduction || member == &Design::front_pulley_teeth ||
         member == &Design::front_motor_pulley_teeth || member == &Design::rear_pulley_teeth ||
         member == &Design::rear_motor_pulley_teeth;
}

// A parameter that sets the gearbox or a belt, itself or through a same_as link.
bool is_kinematic(const ParameterInfo* p, const Grid& grid) {
  if (sets_gearbox_or_belt(p->member)) return true;
  return std::ranges::any_of(grid.links(), [&](const Grid::Link& link) {
    return link.root == p && sets_gearbox_or_belt(link.target->member);
  });
}

}  // namespace

AxisClass class_of(const ParameterInfo* p) {
  if (p->member == &Design::front_wheel_diameter_in ||
      p->member == &Design::rear_wheel_diameter_in) {
    return AxisClass::wheels;
  }
  if (p->member == &Design::rear_pulley_teeth || p->member == &Design::rear_motor_pulley_teeth) {
    return AxisClass::rear;
  }
  return AxisClass::outer;
}

std::optional<AxisClass> class_of(const Grid& grid, std::size_t k) {
  const AxisClass g = class_of(grid.varying()[k]->parameter);
  for (const ParameterAxis* f : grid.followers(k)) {
    if (class_of(f->parameter) != g) return std::nullopt;
  }
  return g;
}

bool is_varying(const Study& study, const ParameterInfo* p) {
  const ParameterAxis* a = study.axis(p);
  return a != nullptr && a->takes_several_values();
}

bool is_kinematic(std::size_t k, const Grid& grid) {
  return is_kinematic(grid.varying()[k]->parameter, grid) ||
         std::ranges::any_of(grid.followers(k), [&](const ParameterAxis* f) {
           return is_kinematic(f->parameter, grid);
         });
}

}  // namespace drivesweep
