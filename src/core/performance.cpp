#include "performance.hpp"

#include <cmath>
#include <sstream>

#include "atmosphere.hpp"

namespace tma {

void finalise_performance(PerformanceParams& p) {
  // OpenAP drag.nonclean(): flaps add lambda_f (cf/c)^1.38 (Sf/S) sin^2(delta_f) to cd0 and
  // raise the Oswald factor by 0.0026 per degree (0.0046 for rear-mounted engines).
  const real flap_rad = kApproachFlapDeg * kDegToRad;
  const real s = std::sin(flap_rad);
  p.cd0_approach = p.cd0 + p.flap_lambda_f * std::pow(p.flap_cf_c, 1.38f) * p.flap_sf_s * s * s;
  const real delta_e = (p.rear_engines ? 0.0046f : 0.0026f) * kApproachFlapDeg;
  const real aspect_ratio = p.wing_span_m * p.wing_span_m / p.wing_area_m2;
  p.k_approach = 1.0f / (1.0f / p.k + kPi * aspect_ratio * delta_e);
  // Bartel & Young reference: CAS at cruise Mach and altitude, pressure at cruise altitude.
  p.p_cruise_pa = isa_pressure(p.cruise_alt_m);
  const real bpr = p.bypass_ratio;
  const real g0 = 0.0606f * bpr + 0.6337f;
  p.takeoff_mach_coef = 0.377f * (1.0f + bpr) / std::sqrt((1.0f + 0.82f * bpr) * g0);
  p.takeoff_mach2_coef = 0.23f + 0.19f * std::sqrt(bpr);
  p.vcas_ref_mps = tas_to_cas(p.cruise_mach * speed_of_sound(p.cruise_alt_m), p.cruise_alt_m);
}

PerformanceParams a320_performance() {
  PerformanceParams p;
  p.mtow_kg = 78000;  // OpenAP aircraft/a320.yml
  p.oew_kg = 42600;
  p.fuel_capacity_l = 24210;
  p.wing_area_m2 = 124;
  p.wing_span_m = 35.8f;
  p.cd0 = 0.018f;  // OpenAP dragpolar/a320.yml
  p.k = 0.039f;
  p.cd0_gear = 0.017f;
  p.flap_lambda_f = 0.9f;
  p.flap_cf_c = 0.176f;
  p.flap_sf_s = 0.170f;
  p.rear_engines = false;
  p.engine_count = 2;  // 2 x CFM56-5B4, OpenAP engine/engines.csv
  p.engine_max_thrust_n = 117900;
  p.bypass_ratio = 5.9f;
  p.engine_cruise_thrust_n = 22241;
  p.cruise_mach = 0.8f;
  p.cruise_alt_m = 11000;  // aircraft cruise height (OpenAP uses it for the thrust model)
  p.fuel_c1 = 1.0453208160586924f;  // OpenAP fuel/fuel_models.csv, A320 (CFM56-5B4/P)
  p.fuel_c2 = 2.3633720747416573f;
  p.fuel_c3 = 1.2378127479131922f;
  p.fuel_scale = 1.166f / 1.132f;  // ff_to CFM56-5B4 / CFM56-5B4/P = 1.030
  finalise_performance(p);
  return p;
}

std::string validate_performance(const PerformanceParams& p) {
  std::ostringstream why;
  auto need = [&](bool ok, const char* what) {
    if (!ok) why << what << "; ";
  };
  need(p.mtow_kg > p.oew_kg && p.oew_kg > 0, "need 0 < OEW < MTOW");
  need(p.fuel_capacity_l > 0, "need a positive fuel capacity");
  need(p.cd0_gear >= 0 && p.flap_lambda_f >= 0 && p.flap_cf_c >= 0 && p.flap_sf_s >= 0,
       "need non-negative gear and flap coefficients");
  need(p.wing_area_m2 > 0 && p.wing_span_m > 0, "need positive wing area and span");
  need(p.cd0 > 0 && p.k > 0, "need positive cd0 and k");
  need(p.engine_count >= 1 && p.engine_count <= 4, "need 1 to 4 engines");
  need(p.engine_max_thrust_n > 0 && p.engine_cruise_thrust_n > 0, "need positive engine thrusts");
  need(p.bypass_ratio > 0, "need a positive bypass ratio");
  need(p.cruise_mach > 0.3f && p.cruise_mach < 1.0f, "need a cruise Mach in (0.3, 1)");
  need(p.cruise_alt_m > 3000, "need a cruise altitude above 3,000 m");
  need(p.fuel_c1 > 0 && p.fuel_c2 > 0, "need positive fuel coefficients c1, c2");
  need(p.fuel_scale > 0, "need a positive fuel scale");
  return why.str();
}

} // namespace tma
