# The report's TMA (Eele & Maciejowski, section "Simulation Setup"): a 30 km circle with a
# single east-to-west runway at the origin; aircraft land and depart towards the west.
name: report-tma
reference: {lat_deg: 0.0, lon_deg: 0.0, elevation_m: 0.0}
tma_radius_m: 30000
runways:
  - name: "27"                # landing threshold at the east end, runway centred on the ARP
    threshold_x_m: 1500
    threshold_y_m: 0
    landing_heading_deg: 270
    length_m: 3000
arrival_runway: "27"
departure_runway: "27"
