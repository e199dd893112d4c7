#pragma once
// Shared set-up of the train tests: the crh380a car, the crh380a-intercar connection set, one
// linearised conical contact object per car (rigid track), and a single-period sine defect.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "model/coupling/intercar_parameters.hpp"
#include "model/system/train.hpp"
#include "model/vehicle/linear_conical_contact.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"
#include "tools/harness/params/intercar_params.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::system::ttest {

inline coupling::InterCarParameters crh380a_intercar() {
  // Built by appending: gcc 12 warns falsely (-Warray-bounds in char_traits::copy) on
  // std::string(macro) + literal once the unity build inlines it, depending on the path's length.
  std::string path = TTDYN_SOURCE_DIR;
  path.append("/reference/data/params/crh380a-intercar.toml");
  return harness::load_intercar_parameters(harness::ParamTree::from_file(path, "intercar"));
}

// The same set with every stiffness and damping set to zero (geometry kept).
inline coupling::InterCarParameters inert_intercar() {
  auto p = crh380a_intercar();
  p.coupler.stiffness_stage1 = p.coupler.stiffness_stage2 = 0.0;
  p.damper.damping_low = p.damper.damping_high = p.damper.stop_stiffness = 0.0;
  p.diaphragm.translational_stiffness = p.diaphragm.rotational_stiffness = 0.0;
  return p;
}

// One period of a sine, z or y = A·sin(2π(s − s0)/L) on [s0, s0 + L], on both rails (docs/model.md §8).
class SineDefect final : public vehicle::RailIrregularity {
 public:
  SineDefect(double s0, double length, double vertical, double lateral)
      : s0_(s0), L_(length), az_(vertical), ay_(lateral) {}
  void at(double s, Rails& r) const override {
    r = Rails{};
    if (s < s0_ || s > s0_ + L_) return;
    const double w = 2.0 * M_PI / L_, ph = w * (s - s0_);
    for (int j = 0; j < 2; ++j) {
      r.z[j] = az_ * std::sin(ph);
      r.dz_ds[j] = az_ * w * std::cos(ph);
      r.y[j] = ay_ * std::sin(ph);
      r.dy_ds[j] = ay_ * w * std::cos(ph);
    }
  }

 private:
  double s0_, L_, az_, ay_;
};

// A formation of n identical crh380a cars with one contact object each.
struct Formation {
  vehicle::VehicleParameters car = vehicle::vtest::crh380a();
  std::vector<std::unique_ptr<vehicle::LinearConicalContact>> contacts;
  std::vector<vehicle::WheelsetContact*> pointers;
  Formation(int n, const vehicle::RailIrregularity* rails = nullptr) {
    for (int k = 0; k < n; ++k) {
      contacts.push_back(
          std::make_unique<vehicle::LinearConicalContact>(vehicle::vtest::conical_contact(car), rails));
      pointers.push_back(contacts.back().get());
    }
  }
  std::vector<vehicle::VehicleParameters> cars() const {
    return std::vector<vehicle::VehicleParameters>(contacts.size(), car);
  }
};

}  // namespace ttdyn::system::ttest
