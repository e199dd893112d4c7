#pragma once
// How a wheel profile and a rail profile are placed in the track (docs/model.md §7.1). The profile shape and
// the mounting are separate inputs: the benchmark set-up of the Manchester files and the vehicle cases
// (back-to-back 1353 mm, r0 0.43 m) mount the same profiles differently.
namespace ttdyn::contact {

enum class Side { left, right };

struct Mounting {
  // Wheelset: distance between the two flange backs [m], the flange back's y in the wheel profile
  // frame [m] (S1002: −0.070, the taping line is y = 0), and the wheel radius at the profile's z = 0
  // (the taping line) [m].
  double flange_back_distance = 1.360;
  double flange_back_position = -0.070;
  double nominal_radius = 0.460;
  // Track: gauge [m] measured `gauge_height` [m] below the top of the rail, on the gauge face (the
  // innermost rail point within that band); an extra rail inclination [rad] turning the rail head
  // toward the track centre (0 for the shipped UIC60 file, which is already canted 1:40); the depth
  // of the rail's torsion centre below its top [m] (CHN60 value, docs/model.md §6/§7.1).
  double gauge = 1.435;
  double gauge_height = 0.014;
  double rail_inclination = 0.0;
  double torsion_centre_depth = 0.09453;

  // Checks the rows of mounting_fields() (contact_parameter_fields.hpp) and that the gauge exceeds
  // the flange-back distance; throws parameters::ParameterError naming the field.
  void validate() const;
};

}  // namespace ttdyn::contact
