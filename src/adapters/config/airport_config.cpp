#include "airport_config.hpp"

#include "core/angles.hpp"

namespace tma::config {

Airport read_airport_config(ConfigNode& node) {
  Airport a;
  a.name = node.required_text("name");
  ConfigNode ref = node.child("reference");
  a.ref_lat_deg = ref.number("lat_deg", 0, -90, 90);
  a.ref_lon_deg = ref.number("lon_deg", 0, -180, 180);
  a.elevation_m = ref.number("elevation_m", 0, -500, 5000);
  ref.finish();
  a.tma_radius_m = static_cast<real>(node.number("tma_radius_m", a.tma_radius_m, 5000, 200000));
  for (ConfigNode& r : node.sequence("runways")) {
    Runway rw;
    rw.name = r.required_text("name");
    rw.threshold_x_m = static_cast<real>(r.required_number("threshold_x_m", -50000, 50000));
    rw.threshold_y_m = static_cast<real>(r.required_number("threshold_y_m", -50000, 50000));
    rw.landing_chi_rad = compass_deg_to_chi(static_cast<real>(r.required_number("landing_heading_deg", 0, 360)));
    rw.length_m = static_cast<real>(r.number("length_m", rw.length_m, 500, 6000));
    r.finish();
    for (const Runway& other : a.runways) {
      if (other.name == rw.name) throw ConfigError(node.file(), r.path(), "duplicate runway name '" + rw.name + "'");
    }
    a.runways.push_back(rw);
  }
  if (a.runways.empty()) throw ConfigError(node.file(), "runways", "at least one runway is required");
  a.arrival_runway = node.text("arrival_runway", a.runways.front().name);
  a.departure_runway = node.text("departure_runway", a.arrival_runway);
  for (const std::string* role : {&a.arrival_runway, &a.departure_runway}) {
    bool found = false;
    std::string names;
    for (const Runway& rw : a.runways) {
      found = found || rw.name == *role;
      names += (names.empty() ? "" : ", ") + rw.name;
    }
    if (!found) {
      throw ConfigError(node.file(), role == &a.arrival_runway ? "arrival_runway" : "departure_runway",
                        "'" + *role + "' is not one of the runways: " + names);
    }
  }
  node.finish();
  return a;
}

Airport load_airport_config(const std::string& path) {
  ConfigNode root = ConfigNode::load_file(path);
  return read_airport_config(root);
}

} // namespace tma::config
