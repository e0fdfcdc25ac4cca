# London Gatwick, runway 08R/26L (OurAirports: 51.145103,-0.212345 to 51.151493,-0.165992,
# 196 ft, true headings 78/258). Reference point: the runway's midpoint; thresholds in the
# local east/north frame about it (WGS-84 radii of curvature at 51.15 N). Westerly
# operations (26L) for both roles, the prevailing direction.
name: EGKK
reference: {lat_deg: 51.148298, lon_deg: -0.1891685, elevation_m: 59.7}
tma_radius_m: 30000
runways:
  - name: "26L"
    threshold_x_m: 1621.7
    threshold_y_m: 355.4
    landing_heading_deg: 257.64
    length_m: 3320
  - name: "08R"
    threshold_x_m: -1621.7
    threshold_y_m: -355.4
    landing_heading_deg: 77.64
    length_m: 3320
arrival_runway: "26L"
departure_runway: "26L"
