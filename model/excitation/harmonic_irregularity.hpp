#pragma once
// A periodic (endless) sine irregularity z(s) = A·sin(2π·s/L), z positive downward (a dip),
// docs/model.md §3/§8. Used by the harness smoke case H0 (steady-state response); the local one-period
// defects of the paper's case V1 are separate (docs/model.md §8).
#include <cmath>
#include <stdexcept>

namespace ttdyn::excitation {

class HarmonicIrregularity {
 public:
  HarmonicIrregularity(double wavelength_m, double amplitude_m)
      : k_(2.0 * M_PI / wavelength_m), a_(amplitude_m) {
    if (!(wavelength_m > 0.0))
      throw std::invalid_argument("irregularity.wavelength must be > 0");
  }
  double z(double s) const { return a_ * std::sin(k_ * s); }
  // dz/ds; the time rate at speed v is v·dz/ds.
  double dz_ds(double s) const { return a_ * k_ * std::cos(k_ * s); }
  double wavenumber() const { return k_; }  // rad/m
  double amplitude() const { return a_; }

 private:
  double k_, a_;
};

}  // namespace ttdyn::excitation
