#pragma once
// One wheel on its rail, evaluated per time step without allocation (docs/model.md §7): geometry (trace
// line on displaced rails), Hertz normal force (paper Eq. (21)), creepages, Kalker + Shen–Hedrick–
// Elkins creep forces, and their resolution into the track frame for the wheelset and, with
// opposite sign, for the rail (incl. the torsion moment about the rail's torsion centre).
//
// Sign conventions (inputs and track-frame outputs are in the REAL track frame, docs/model.md §3):
//  * x forward, y right, z down; roll about x (positive lowers the right side), yaw about z
//    (positive turns the nose to the right).
//  * Wheelset: y, z of the axle centre (z = 0 puts it `nominal_radius` above the rail crown plane,
//    not at static equilibrium: the system adds its static offset), roll, yaw, and their rates.
//    rolling_speed Ω [rad/s] > 0 when rolling forward: the axle's angular velocity is −Ω along +y
//    (≈ v/r0 for free rolling).
//  * Rail at the wheel: lateral y, vertical z of its cross-section, roll about its torsion centre,
//    and their rates. The track irregularity at the wheel (lateral alignment y, vertical z, positive
//    = rail moved right / down) is added to the rail position and its rate (v·dη/dx) to the rail's
//    velocity.
//  * Curves: frame_yaw_rate = v·κ and frame_roll_rate = dφ_se/dt of the moving track frame; the
//    wheelset's rates are relative to that frame.
// Side-local outputs (geometry, creepages, contact-frame forces) use the mirrored frame of
// contact_geometry.hpp for the left wheel: lateral positive toward the field side on both sides.
// The contact frame is (t1 = x, t2 lateral in the contact plane toward the field side, t3 normal
// into the rail), right-handed in the side-local frame; forces in it act ON THE WHEEL.
// Multi-point contact: every penetrating local minimum of the wheel–rail distance (tread and flange
// are separate minima) is a patch with its own curvatures, contact angle, Hertz normal force and
// creep forces; the wheelset and the rail take the sum (action = reaction), the rail's torsion
// moment with each patch's own lever arm about the torsion centre.
// Normal approach of a patch δ_n = (−Δz − shared)·cos δ_rail (paper Eq. (21) with the approach
// along the normal), δ_rail the contact angle in the rail's frame; `shared` is 0 for separate
// patches and splits the common depth of two minima in one interpenetration region
// (contact_geometry.cpp, "Merged minima").
#include <array>
#include <cstddef>

#include "model/contact/contact_geometry.hpp"
#include "model/contact/creep.hpp"
#include "model/contact/hertz.hpp"
#include "model/kinematics/motion.hpp"

namespace ttdyn::contact {

// hertz: one Hertz ellipse per penetrating minimum (paper Eq. (21)); zhai_*: the same with Zhai's
// empirical G; kik_piotrowski: one non-Hertzian patch per connected interpenetration region
// (kik_piotrowski.hpp), which follows conformal regions continuously.
enum class NormalModel { hertz, zhai_conical, zhai_worn, kik_piotrowski };

struct ContactMaterial {
  double youngs_modulus = 2.1e11;  // [Pa]
  double poisson_ratio = 0.28;
  double shear_modulus = 8.2e10;   // G_m for Kalker [Pa]
  double friction = 0.3;
  NormalModel normal_model = NormalModel::hertz;
  // Creepages divide by max(v, min_creep_speed) [m/s], so a standing wheel does not divide by zero.
  double min_creep_speed = 0.1;
  // A conformal contact (B ≤ 0 from a concave wheel over a flatter rail) is not Hertzian; B is raised
  // to min_curvature_ratio·A and the result counts it (clamped_patches). Why 0.01: see hertz.hpp
  // ("Conformal clamp").
  double min_curvature_ratio = 0.01;
  // Kik–Piotrowski's virtual penetration factor ε (Piotrowski & Kik 2008: 0.55, chosen so that the
  // virtual region approximates Hertz's contact ellipse) and the strips per region.
  double virtual_penetration = 0.55;
  std::size_t region_strips = 48;
  // Checks the rows of contact_material_fields() (contact_parameter_fields.hpp) and that G_m is the
  // shear modulus of E and nu; throws parameters::ParameterError naming the field.
  void validate() const;
};

// Motions in the vocabulary of model/kinematics/motion.hpp: the wheelset's y, z, roll, yaw (its x
// is not used), the rail's y, z, roll, the irregularity's y, z.
struct WheelOnRailKinematics {
  kinematics::Motion wheelset;
  double rolling_speed = 0;                        // Ω [rad/s]
  double speed = 0;                                // v [m/s]
  double frame_yaw_rate = 0, frame_roll_rate = 0;  // [rad/s]
  kinematics::Motion rail;
  kinematics::Motion irregularity;
};

// One contact patch: a penetrating local minimum of the wheel–rail distance with its own Hertz
// normal force, creep forces and their resolution.
struct ContactPatch {
  ContactPoint point;           // side-local geometry of this minimum
  bool hertz_clamped = false;   // B was raised to min_curvature_ratio·A (conformal contact)
  double curvature_ratio = 0;   // B/A before the clamp
  double normal_approach = 0;   // δ_n [m]
  double normal_force = 0;      // N ≥ 0 [N]
  HertzContact hertz;           // a (rolling), b, approach, p_max, G
  Creepages creepages;          // side-local contact frame
  CreepForces creep;            // side-local contact frame, on the wheel
  // Real track frame:
  std::array<double, 3> contact_point{};       // [m]
  std::array<double, 3> force_on_wheelset{};   // [N], applied at contact_point
  std::array<double, 3> moment_on_wheelset{};  // [N·m] about the axle centre (incl. spin moment)
  std::array<double, 3> force_on_rail{};       // = −force_on_wheelset
  double rail_torsion_moment = 0;              // [N·m] about +x at the rail's torsion centre
  double Q = 0;  // lateral force of the wheel on the rail, + toward that rail's field side (docs/model.md §3)
  double P = 0;  // vertical force of the wheel on the rail, + down
};

// The wheel's contact: its patches (the loaded minima, deepest first) and their sums.
struct WheelRailContactResult {
  // Hertz: one per minimum; Kik–Piotrowski: up to three per pair of minima (wheel_rail_pair.cpp).
  static constexpr std::size_t max_patches = 2 * ContactGeometry::max_candidates;
  ContactGeometry geometry;     // side-local; all minima, deepest first
  std::array<ContactPatch, max_patches> patches{};
  std::size_t patch_count = 0;  // patches carrying a normal force
  bool in_contact = false;      // patch_count > 0
  std::size_t clamped_patches = 0;  // patches whose B was raised (conformal contact)
  double min_curvature_ratio = 0;   // smallest B/A before the clamp over the clamped patches
  double normal_force = 0;      // Σ N [N]
  // Normal force of the flange patch [N]: the patch with the largest contact angle, when that
  // angle exceeds 45° (it then carries the wheel more laterally than vertically, which only the
  // flange can); else 0.
  double flange_force = 0;
  // Real track frame, sums over the patches:
  // Contact point: the normal-force weighted mean of the patches' points (the deepest minimum's
  // point without contact), continuous as a patch comes or goes.
  std::array<double, 3> contact_point{};       // [m]
  std::array<double, 3> force_on_wheelset{};   // [N]
  std::array<double, 3> moment_on_wheelset{};  // [N·m] about the axle centre
  std::array<double, 3> force_on_rail{};       // = −force_on_wheelset
  double rail_torsion_moment = 0;              // [N·m], each patch with its own lever arm
  double Q = 0, P = 0;                         // as in ContactPatch
  double creep_y = 0;   // Σ lateral creep force on the wheel, track y (real frame) [N]
  double spin_moment = 0;  // Σ spin creep moments about each patch's normal [N·m]
};

class WheelRailPair {
 public:
  WheelRailPair(const Profile& wheel, const Profile& rail, const Mounting& mounting, Side side,
                const ContactMaterial& material, const GeometrySearchOptions& search = {});

  // No allocation; `out` is overwritten.
  void evaluate(const WheelOnRailKinematics& k, WheelRailContactResult& out) const;

  const WheelRailGeometry& geometry() const { return geometry_; }
  const ContactMaterial& material() const { return material_; }
  Side side() const { return geometry_.side(); }

 private:
  // Hertz (or Zhai) normal force of one minimum, then resolve().
  void evaluate_patch(const WheelOnRailKinematics& k, const LocalPose& pose, const ContactPoint& g,
                      ContactPatch& out) const;
  // One Kik–Piotrowski region: grown from the minimum at `seed` within `bounds`, its separations
  // raised by `shared` (the depth another part of the region takes, [m] vertical), its loads times
  // `weight`.
  struct RegionRequest {
    double seed;
    std::array<double, 2> bounds;
    double shared;
    double weight;
  };
  bool region_patch(const WheelOnRailKinematics& k, const LocalPose& pose,
                    const RegionRequest& request, ContactPatch& patch) const;
  // Kik–Piotrowski patches, one per connected interpenetration region (two blended treatments
  // where a region holds two minima, see wheel_rail_pair.cpp); returns the patch count.
  std::size_t evaluate_regions(const WheelOnRailKinematics& k, const LocalPose& pose,
                               const ContactGeometry& g, WheelRailContactResult& out) const;
  // Creepages, creep forces and their resolution for a patch whose point, normal force and
  // ellipse (out.point, out.normal_force, out.hertz.a/b) are set.
  void resolve(const WheelOnRailKinematics& k, const LocalPose& pose, ContactPatch& out) const;

  WheelRailGeometry geometry_;
  ContactMaterial material_;
  double e_star_;
};

}  // namespace ttdyn::contact
