#pragma once
/// @file local_frame.hpp
/// @brief WGS-84 geodetic coordinates to and from the local frame about an airport reference
/// point (SPEC C1), with GeographicLib's LocalCartesian: no flat-earth formula.
#include <array>

#include <GeographicLib/LocalCartesian.hpp>

#include "core/airport.hpp"

namespace tma::geodesy {

/// A point on or above the WGS-84 ellipsoid.
struct Geodetic {
  double lat_deg = 0;
  double lon_deg = 0;
  double height_m = 0;  ///< treated as height above the ellipsoid (see LocalFrame)
};

/// A point in a local east-north-up frame, metres.
struct LocalPoint {
  double x_m = 0;  ///< east
  double y_m = 0;  ///< north
  double z_m = 0;  ///< up
};

/// The local frame of one airport.
///
/// Two views of the same frame:
/// - ENU (`to_enu`/`from_enu`): GeographicLib's Cartesian tangent-plane frame. Its z falls
///   below the surface with distance (about -196 m at 50 km), so it is not a height.
/// - Model (`to_model`/`from_model`): what the core model flies in (AircraftState::z_m is height
///   above field elevation). x/y are the ENU x/y of the point's foot at field elevation, so they
///   do not depend on altitude, and z is height above the field.
///
/// Heights in the data are above mean sea level; they are passed to GeographicLib as
/// ellipsoidal heights. The geoid offset (about -32 m at SFO) is common to the origin and the
/// point, so it cancels up to its variation over a TMA (well under a metre).
class LocalFrame {
 public:
  /// Throws std::invalid_argument naming the value when lat/lon/height is out of range.
  LocalFrame(double ref_lat_deg, double ref_lon_deg, double field_elevation_m);

  LocalPoint to_enu(const Geodetic& p) const;
  Geodetic from_enu(const LocalPoint& p) const;

  LocalPoint to_model(const Geodetic& p) const;
  Geodetic from_model(const LocalPoint& p) const;

  /// Model heading chi (rad CCW from the frame's +x, SPEC C2) of a course given in degrees
  /// clockwise from true north at (lat, lon). True north away from the origin is rotated
  /// against the frame's +y (meridian convergence, about 0.45 deg at 50 km from SFO).
  double true_course_to_chi_rad(double lat_deg, double lon_deg, double course_true_deg) const;
  /// The inverse: true course in [0, 360) degrees at (lat, lon) of a model heading.
  double chi_to_true_course_deg(double lat_deg, double lon_deg, double chi_rad) const;

  double ref_lat_deg() const { return cartesian_.LatitudeOrigin(); }
  double ref_lon_deg() const { return cartesian_.LongitudeOrigin(); }
  double field_elevation_m() const { return cartesian_.HeightOrigin(); }

 private:
  /// Rows (x, y) by columns (east, north) of the rotation from the point's axes to the frame's.
  std::array<double, 4> horizontal_rotation(double lat_deg, double lon_deg) const;

  GeographicLib::LocalCartesian cartesian_;
};

/// The frame of an airport: its reference point at field elevation.
LocalFrame make_local_frame(const Airport& airport);

} // namespace tma::geodesy
