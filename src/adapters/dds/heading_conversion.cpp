#include "heading_conversion.hpp"

#include <cmath>
#include <limits>

namespace tma::dds {

namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kRadToDegD = 180.0 / kPiD;
constexpr double kDegToRadD = kPiD / 180.0;
/// Lower end of the wrap interval of chi in degrees. Config headings come from the model's
/// compass_deg_to_chi, in [-kPi, kPi] with the float kPi = 180.0000050 deg; 270 deg gives
/// -kPi. [-180.000007, 179.999993) holds -kPi and every float below kPi with margins (2e-6
/// deg) far above the double rounding of the conversion (1e-13 deg), so none changes side.
/// (+kPi itself comes back as -kPi's neighbour kPi - 2 pi: the same direction.)
constexpr double kWrapLowDeg = -180.000007;

}  // namespace

double chi_to_compass_deg(real chi_rad) {
  const double psi = std::fmod(90.0 - static_cast<double>(chi_rad) * kRadToDegD, 360.0);
  return psi < 0.0 ? psi + 360.0 : psi;
}

real compass_deg_to_chi(double heading_deg) {
  if (!std::isfinite(heading_deg)) return std::numeric_limits<real>::quiet_NaN();
  double chi_deg = std::fmod(90.0 - heading_deg - kWrapLowDeg, 360.0);
  if (chi_deg < 0.0) chi_deg += 360.0;
  chi_deg += kWrapLowDeg;
  return static_cast<real>(chi_deg * kDegToRadD);
}

} // namespace tma::dds
