# San Francisco (KSFO) with its four runways from OurAirports (shared/data/airports/
# ourairports-runways.csv), as traffic::load_ourairports_airport builds them: reference point
# the mean of the runway ends, field elevation the highest end (13 ft), thresholds moved by
# the displaced-threshold distance, in GeographicLib's local frame about that point; landing
# headings are compass degrees of the frame (true north at the ARP). A 50 km TMA, arrivals on
# 28L and departures from 1R, as on the recorded day (2020-03-02: arrivals mostly 28L/28R,
# departures 1L/1R). tma-replay on the SFO data set with --airport KSFO --arrival-runway 28L
# --departure-runway 1R --radius-km 50 publishes in exactly this frame (tests/replay checks
# that the two agree).
name: KSFO
reference: {lat_deg: 37.618543875, lon_deg: -122.375478250, elevation_m: 3.962}
tma_radius_m: 50000
runways:
  - {name: "10L", threshold_x_m: -1582.898, threshold_y_m: 1132.035, landing_heading_deg: 117.802519, length_m: 3617.890}
  - {name: "28R", threshold_x_m: 1536.460, threshold_y_m: -512.791, landing_heading_deg: 297.802512, length_m: 3526.450}
  - {name: "10R", threshold_x_m: -1557.702, threshold_y_m: 860.772, landing_heading_deg: 117.802432, length_m: 3468.970}
  - {name: "28L", threshold_x_m: 1429.929, threshold_y_m: -714.589, landing_heading_deg: 297.802430, length_m: 3377.530}
  - {name: "1L", threshold_x_m: -568.013, threshold_y_m: -1007.667, landing_heading_deg: 27.812746, length_m: 2134.662}
  - {name: "19R", threshold_x_m: 427.985, threshold_y_m: 880.393, landing_heading_deg: 207.812745, length_m: 2331.258}
  - {name: "1R", threshold_x_m: -413.310, threshold_y_m: -1204.294, landing_heading_deg: 27.814993, length_m: 2466.220}
  - {name: "19L", threshold_x_m: 737.472, threshold_y_m: 976.976, landing_heading_deg: 207.814999, length_m: 2636.908}
arrival_runway: "28L"
departure_runway: "1R"
