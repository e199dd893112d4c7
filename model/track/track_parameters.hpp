#pragma once
// Typed parameters of the three-layer ballast track (docs/model.md §6, paper §2.3). Plain data, SI units;
// the loader (tools/harness/params/track_params.cpp) fills it from the `track_structure` slot of a
// case, and validate() checks the rows of track_parameter_fields.hpp, which declares every key.
//
// Axes per docs/model.md §3: x forward, y lateral to the right, z downward; rail roll φ about x.

namespace ttdyn::track {

// CHN60 rail, per rail (paper §2.3; docs/model.md §6).
struct RailParameters {
  double E = 2.059e11;                // Young's modulus [Pa]
  double G = 7.9e10;                  // shear modulus [Pa]
  double rho = 7830.0;                // density [kg/m³]
  double A = 7.745e-3;                // cross-section area [m²] (60.64 kg/m)
  double I_vertical = 3.217e-5;       // I_y, second moment for vertical bending [m⁴]
  double I_lateral = 5.24e-6;         // I_z, second moment for lateral bending [m⁴]
  double I_polar = 3.741e-5;          // I_0, polar moment of area (rotary inertia of roll) [m⁴]
  double K_torsion = 2.473346e-6;     // St-Venant torsion constant K_r [m⁴]
  double kappa_vertical = 0.5329;     // shear coefficient, vertical bending
  double kappa_lateral = 0.4057;      // shear coefficient, lateral bending
  double cant = 1.0 / 40.0;           // rail inclination (tan of the cant angle); used by contact
  double torsion_centre_to_top = 0.09453;  // [m] (used by the contact geometry)
};

// Fastener (rail pad) at each rail seat (docs/model.md §6).
struct FastenerParameters {
  double K_vertical = 60e6;     // total vertical pad stiffness [N/m] (two springs of K/2)
  double C_vertical = 50e3;     // total vertical pad damping [N·s/m]
  double K_lateral = 30e6;      // lateral [N/m]
  double C_lateral = 50e3;      // lateral [N·s/m]
  double pad_half_spacing = 0.075;  // lateral offset of each vertical spring from the rail centre [m]
  double lateral_lever = 0.082;     // lateral force acts this far below the torsion centre [m]
};

// Concrete sleeper (docs/model.md §6; mixed provenance, see the parameter file).
struct SleeperParameters {
  double mass = 237.0;            // total mass M_s [kg]
  double length = 2.5;            // l_s [m]
  double spacing = 0.6;           // d [m]
  double E = 3.75e10;             // E_s [Pa]
  double I = 2.24e-4;             // I_s [m⁴]
  double mass_per_length = 94.8;  // μ_s [kg/m]; μ_s·l_s must equal M_s (mass-normalized modes)
  double rail_seat_offset = 0.755;  // rail seats at ±this from the sleeper centre [m]
  double K_lateral_ballast = 50e6;  // K_by [N/m]
  double C_lateral_ballast = 40e3;  // C_by [N·s/m]
};

// Ballast blocks, two per sleeper (paper Eqs. (19)–(20); docs/model.md §6).
struct BallastParameters {
  double block_mass = 341.3;    // M_bs [kg]
  double K_sleeper = 240e6;     // sleeper–ballast, per block [N/m]
  double C_sleeper = 58.8e3;    // [N·s/m]
  double K_shear = 78e6;        // shear coupling to each neighbouring block [N/m]
  double C_shear = 80e3;        // [N·s/m]
  double K_subgrade = 65e6;     // [N/m]
  double C_subgrade = 31e3;     // [N·s/m]
};

struct TrackParameters {
  RailParameters rail;
  FastenerParameters fastener;
  SleeperParameters sleeper;
  BallastParameters ballast;

  // Checks every row of track_parameter_fields() and the cross-field conditions; throws
  // parameters::ParameterError carrying the key of the first offending field.
  void validate() const;
};

// How the track is discretized for one run: case parameters, not properties of the structure.
struct TrackDiscretization {
  double window_length = 420.0;  // l_r [m]; must be a whole number of sleeper spacings
  int modes_lateral = 1000;      // NMY, per rail
  int modes_vertical = 1000;     // NMZ, per rail
  int modes_torsion = 1000;      // NMT, per rail
  int sleeper_modes = 6;         // NMS: rigid heave, rigid roll, then NMS−2 elastic modes
  bool ballast_shear = true;     // shear coupling K_w, C_w on (off only for the Winkler check)

  void validate(const TrackParameters& p) const;
  // Number of sleepers in the window (= l_r / d; validate() checks it is whole).
  int sleeper_count(const TrackParameters& p) const;
};

}  // namespace ttdyn::track
