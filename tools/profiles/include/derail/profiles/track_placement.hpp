#pragma once
// A wheelset and its track in the frame of one side: q lateral from the track centre line, +
// outward (toward that rail's field side), z up, the plane of the rail tops at z = 0. Left and
// right are mirror images in their own frames (side 0 left at +y, side 1 right), so one set of
// formulas serves both; contact_search.hpp moves the wheelset.
//
// Rail: its profile (profile_curve.hpp) turned by the inclination toward the track centre (the
// crown's normal leans inward by atan(1/N) for 1:N), then moved so that its top is at z = 0 and
// its gauge point, the gauge-side point gauge_depth_m below the top, is at q = gauge / 2.
// Wheel: its profile hung from the axle, the flange back at q = flange-back spacing / 2, the
// taping line at the nominal rolling radius below the axle.
#include <array>
#include <memory>
#include <string>

#include "derail/profiles/profile_curve.hpp"

namespace derail::profiles {

struct TrackParams {
  double rail_inclination = 1.0 / 40.0;  // tan of the rails' cant toward the track centre (1:N: 1/N; 0 upright)
  double gauge_m = 1.435;
  double gauge_depth_m = 0.014;           // gauge measured this far below the top of the rail
  double flange_back_spacing_m = 1.360;   // between the two wheels' flange backs
  double nominal_radius_m = 0.460;        // rolling radius at the taping line
  double wheel_flange_back_y_m = -0.070;  // the flange back in the wheel profile's frame (EN 13715: -70 mm)
};

// Rail heights are sought only where the turned rail is no steeper than this (87 degrees):
// wheels touch at most at their flange angle (about 70 degrees), and a graph z(q) needs a
// finite slope.
inline constexpr double kMaxRailSlope = 20.0;

struct RailHeight {
  double z_m = 0.0;
  double slope = 0.0;                  // dz/dq
  double second_derivative_1pm = 0.0;  // d2z/dq2
  double u_m = 0.0;                    // the point on the rail profile (its own y)
};

// One rail placed in its side's frame: (q, z) = (q0 + u c - w s, z0 + u s + w c) for the profile
// point (u, w), c and s the cosine and sine of the inclination.
class PlacedRail {
 public:
  PlacedRail() = default;
  // "" on success, else the reason (the profile does not reach gauge_depth below its top, ...).
  std::string place(std::shared_ptr<const ProfileCurve> rail, const TrackParams& params);

  double q_of(double u_m) const;
  double z_of(double u_m) const;
  // The rail's height at lateral position q; false where there is no rail (outside the head).
  // u_guess_m: where to start (e.g. the last answer); any value in the domain works.
  bool height_at(double q_m, double u_guess_m, RailHeight& out) const;
  double q_min_m() const { return q_lo_; }  // the head's extent in q
  double q_max_m() const { return q_hi_; }
  double top_u_m() const { return u_top_; }
  double gauge_u_m() const { return u_gauge_; }
  const ProfileCurve& curve() const { return *curve_; }

 private:
  std::shared_ptr<const ProfileCurve> curve_;
  double c_ = 1.0, s_ = 0.0, q0_ = 0.0, z0_ = 0.0;
  double u_lo_ = 0.0, u_hi_ = 0.0, q_lo_ = 0.0, q_hi_ = 0.0;
  double u_top_ = 0.0, u_gauge_ = 0.0;
};

// One wheel in its side's frame, the wheelset centred and upright: profile point (y, F) at
// q = taping_q + y, z = axle height - (nominal radius + F).
struct PlacedWheel {
  std::shared_ptr<const ProfileCurve> curve;
  double taping_q_m = 0.0;  // the taping line's distance from the wheelset centre
};

struct WheelsetTrack {
  TrackParams params;
  std::array<PlacedWheel, 2> wheel;  // index = side: 0 left, 1 right
  std::array<PlacedRail, 2> rail;
};

struct WheelsetTrackResult {
  bool ok = false;
  WheelsetTrack track;
  std::string error;
};

// Both sides with the same wheel and rail profile (mirrored), or one each.
WheelsetTrackResult place_wheelset(std::shared_ptr<const ProfileCurve> wheel, std::shared_ptr<const ProfileCurve> rail,
                                   const TrackParams& params);
WheelsetTrackResult place_wheelset(const std::array<std::shared_ptr<const ProfileCurve>, 2>& wheels,
                                   const std::array<std::shared_ptr<const ProfileCurve>, 2>& rails,
                                   const TrackParams& params);

}  // namespace derail::profiles
