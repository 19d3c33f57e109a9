#include "calibrate/stiffness_parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tpn::calibrate {
namespace {

const char* GroupName(ShellGroup g) {
  return g == ShellGroup::kTread ? "tread" : "sidewall";
}

core::GroupMaterialSpec& GroupOf(core::TireSpec& tire, ShellGroup g) {
  return g == ShellGroup::kTread ? tire.tread : tire.sidewall;
}
const core::GroupMaterialSpec& GroupOf(const core::TireSpec& tire, ShellGroup g) {
  return g == ShellGroup::kTread ? tire.tread : tire.sidewall;
}

double& ThicknessOf(core::TireSpec& tire, ShellGroup g) {
  return g == ShellGroup::kTread ? tire.geometry.tread_thickness_m
                                 : tire.geometry.sidewall_thickness_m;
}

// The SI value of constant `c` of group `g` in `tire` (density: the tread's).
double ValueIn(const core::TireSpec& tire, ShellGroup g, Constant c) {
  const core::GroupMaterialSpec& m = GroupOf(tire, g);
  switch (c) {
    case Constant::kECircumferential:
      return m.E_circumferential_Pa;
    case Constant::kECross:
      return m.E_cross_Pa;
    case Constant::kShear:
      return m.G_Pa;
    case Constant::kPoisson:
      return m.nu;
    case Constant::kThickness:
      return g == ShellGroup::kTread ? tire.geometry.tread_thickness_m
                                     : tire.geometry.sidewall_thickness_m;
    case Constant::kDensity:
      return m.density_kg_m3;
    case Constant::kCrownRadius:
      return tire.geometry.crown_radius_m;
    case Constant::kTreadWidth:
      return tire.geometry.tread_width_m;
  }
  return 0.0;
}

// Index of (group, constant) in `parameters`, or -1.
int IndexOf(const std::vector<StiffnessParameter>& parameters, ShellGroup g, Constant c) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].group == g && parameters[i].constant == c) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::string StiffnessParameter::Name() const {
  switch (constant) {
    case Constant::kECircumferential:
      return fmt::format("{}.E_circumferential_MPa", GroupName(group));
    case Constant::kECross:
      return fmt::format("{}.E_cross_MPa", GroupName(group));
    case Constant::kShear:
      return fmt::format("{}.G_MPa", GroupName(group));
    case Constant::kPoisson:
      return fmt::format("{}.nu", GroupName(group));
    case Constant::kThickness:
      return fmt::format("{}_thickness_mm", GroupName(group));
    case Constant::kDensity:
      return "density_kg_m3";
    case Constant::kCrownRadius:
      return "crown_radius_mm";
    case Constant::kTreadWidth:
      return "tread_width_mm";
  }
  return {};
}

double StiffnessParameter::FileValue(double scaled) const {
  const double si = scaled * expected;
  switch (constant) {
    case Constant::kECircumferential:
    case Constant::kECross:
    case Constant::kShear:
      return si * 1e-6;
    case Constant::kThickness:
    case Constant::kCrownRadius:
    case Constant::kTreadWidth:
      return si * 1e3;
    case Constant::kPoisson:
    case Constant::kDensity:
      return si;
  }
  return si;
}

std::vector<StiffnessParameter> StiffnessParameters(const core::TireSpec& expected,
                                                    const ParameterChoice& choice) {
  assert(choice.bound_ratio > 0.0 && choice.bound_ratio < 1.0);
  assert(choice.profile_bound_ratio > 0.0 && choice.profile_bound_ratio < 1.0);
  std::vector<StiffnessParameter> out;
  auto add = [&](ShellGroup g, Constant c, double bound_ratio) {
    StiffnessParameter p;
    p.group = g;
    p.constant = c;
    p.expected = ValueIn(expected, g, c);
    p.lower = 1.0 - bound_ratio;
    p.upper = 1.0 + bound_ratio;
    out.push_back(p);
  };
  for (ShellGroup g : {ShellGroup::kTread, ShellGroup::kSidewall}) {
    for (Constant c :
         {Constant::kECircumferential, Constant::kECross, Constant::kShear, Constant::kPoisson}) {
      add(g, c, choice.bound_ratio);
    }
  }
  if (choice.thicknesses) {
    add(ShellGroup::kTread, Constant::kThickness, choice.bound_ratio);
    add(ShellGroup::kSidewall, Constant::kThickness, choice.bound_ratio);
  }
  if (choice.density) add(ShellGroup::kTread, Constant::kDensity, choice.bound_ratio);
  if (choice.profile) {
    add(ShellGroup::kTread, Constant::kCrownRadius, choice.profile_bound_ratio);
    add(ShellGroup::kTread, Constant::kTreadWidth, choice.profile_bound_ratio);
  }
  return out;
}

std::vector<double> ScaledValues(const std::vector<StiffnessParameter>& parameters,
                                 const core::TireSpec& tire) {
  std::vector<double> x;
  x.reserve(parameters.size());
  for (const StiffnessParameter& p : parameters) {
    x.push_back(ValueIn(tire, p.group, p.constant) / p.expected);
  }
  return x;
}

core::TireSpec WithParameters(core::TireSpec tire,
                              const std::vector<StiffnessParameter>& parameters,
                              const std::vector<double>& x) {
  assert(x.size() == parameters.size());
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const StiffnessParameter& p = parameters[i];
    const double v = x[i] * p.expected;
    // The sidewall's constants go to the shoulder fillet too (header).
    std::vector<core::GroupMaterialSpec*> groups{&GroupOf(tire, p.group)};
    if (p.group == ShellGroup::kSidewall) groups.push_back(&tire.shoulder);
    switch (p.constant) {
      case Constant::kECircumferential:
        for (auto* m : groups) m->E_circumferential_Pa = v;
        break;
      case Constant::kECross:
        for (auto* m : groups) m->E_cross_Pa = v;
        break;
      case Constant::kShear:
        for (auto* m : groups) m->G_Pa = v;
        break;
      case Constant::kPoisson:
        for (auto* m : groups) m->nu = v;
        break;
      case Constant::kThickness:
        ThicknessOf(tire, p.group) = v;
        break;
      case Constant::kDensity:
        tire.tread.density_kg_m3 = tire.sidewall.density_kg_m3 = tire.shoulder.density_kg_m3 = v;
        break;
      case Constant::kCrownRadius:
        tire.geometry.crown_radius_m = v;
        break;
      case Constant::kTreadWidth:
        tire.geometry.tread_width_m = v;
        break;
    }
  }
  return tire;
}

std::vector<double> PoissonConstraints(const std::vector<StiffnessParameter>& parameters,
                                       const std::vector<double>& x,
                                       std::vector<std::vector<double>>* gradient) {
  std::vector<double> g;
  if (gradient != nullptr) gradient->clear();
  for (ShellGroup group : {ShellGroup::kTread, ShellGroup::kSidewall}) {
    const int i1 = IndexOf(parameters, group, Constant::kECircumferential);
    const int i2 = IndexOf(parameters, group, Constant::kECross);
    const int in = IndexOf(parameters, group, Constant::kPoisson);
    assert(i1 >= 0 && i2 >= 0 && in >= 0);
    const double e1 = x[i1] * parameters[i1].expected;
    const double e2 = x[i2] * parameters[i2].expected;
    const double nu = x[in] * parameters[in].expected;
    g.push_back(nu * nu * e2 / e1);  // Eq 3.4: ν12² < E1/E2 ⇔ ν12²·E2/E1 < 1
    if (gradient != nullptr) {
      std::vector<double> row(x.size(), 0.0);
      row[in] = 2.0 * nu * e2 / e1 * parameters[in].expected;
      row[i2] = nu * nu / e1 * parameters[i2].expected;
      row[i1] = -nu * nu * e2 / (e1 * e1) * parameters[i1].expected;
      gradient->push_back(std::move(row));
    }
  }
  return g;
}

std::vector<double> ProjectAdmissible(const std::vector<StiffnessParameter>& parameters,
                                      std::vector<double> x, double margin) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    x[i] = std::clamp(x[i], parameters[i].lower, parameters[i].upper);
  }
  for (ShellGroup group : {ShellGroup::kTread, ShellGroup::kSidewall}) {
    const int i1 = IndexOf(parameters, group, Constant::kECircumferential);
    const int i2 = IndexOf(parameters, group, Constant::kECross);
    const int in = IndexOf(parameters, group, Constant::kPoisson);
    const double e1 = x[i1] * parameters[i1].expected;
    const double e2 = x[i2] * parameters[i2].expected;
    const double nu_max = margin * std::sqrt(e1 / e2);
    if (x[in] * parameters[in].expected > nu_max) x[in] = nu_max / parameters[in].expected;
  }
  return x;
}

}  // namespace tpn::calibrate
