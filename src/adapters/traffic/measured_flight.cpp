#include "measured_flight.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/atmosphere.hpp"
#include "csv_table.hpp"
#include "file_text.hpp"
#include "number_text.hpp"
#include "source_units.hpp"

namespace tma::traffic {
namespace {

constexpr double kFt = kFeetToMetres;
constexpr double kKt = kKnotsToMps;
constexpr double kPerHour = 1.0 / 3600.0;

double chi_from_compass_deg(double psi_deg) {
  return static_cast<double>(compass_deg_to_chi(static_cast<real>(psi_deg)));
}

}  // namespace

MeasuredFlight read_qar_csv(const std::filesystem::path& file, int engine_count) {
  MeasuredFlight out;
  out.source = file.string();
  CsvTable csv(file, ',');
  auto need = [&](const char* name) { return *csv.column(name); };
  const std::size_t t = need("FLIGHT_TIME"), alt = need("ALTI_STD_FT"), tas = need("TRUE_AIR_SPD_KT"),
                    vs = need("VERT_SPD_FTMN"), gs = need("GRND_SPD_KT"), mass = need("MASS_KG"),
                    ff = need("FUEL_FLOW_KGH");
  while (csv.next(out.rejections)) {
    double v[7];
    const std::size_t cols[7] = {t, alt, tas, vs, gs, mass, ff};
    bool ok = true;
    for (int i = 0; i < 7 && ok; ++i) {
      const ParsedNumber n = parse_number(csv.field(cols[i]));
      ok = n.status == NumberStatus::Ok;
      v[i] = n.value;
    }
    if (!ok) {
      out.rejections.add(Reject::BadNumber, csv.where() + ": a value of the row is not a number");
      continue;
    }
    MeasuredRecord r;
    r.time_s = v[0];
    r.pressure_altitude_m = v[1] * kFt;
    r.tas_mps = v[2] * kKt;
    r.vertical_rate_mps = v[3] * kFeetPerMinuteToMps;
    r.ground_speed_mps = v[4] * kKt;
    r.mass_kg = v[5];
    r.fuel_flow_kgps = engine_count * v[6] * kPerHour;
    out.records.push_back(r);
  }
  return out;
}

MeasuredFlight read_fdr_json(const std::filesystem::path& file) {
  using nlohmann::json;
  MeasuredFlight out;
  out.source = file.string();
  const FileText text = read_file_text(file);
  json doc;
  try {
    doc = json::parse(text.text);
  } catch (const json::exception& e) {
    throw std::runtime_error(out.source + ": not a JSON document (" + e.what() + ")");
  }
  const char* columns[] = {"timestamp", "altitude", "groundspeed", "track", "CAS", "drift", "weight", "fuelflow"};
  for (const char* c : columns) {
    if (!doc.contains(c) || !doc[c].is_object())
      throw std::runtime_error(out.source + ": no column object \"" + c + "\" (needs timestamp, altitude, "
                               "groundspeed, track, CAS, drift, weight, fuelflow)");
  }
  const json& stamps = doc["timestamp"];
  for (auto it = stamps.begin(); it != stamps.end(); ++it) {
    const std::string& row = it.key();
    double v[8];
    bool ok = true;
    for (int i = 0; i < 8 && ok; ++i) {
      const json& col = doc[columns[i]];
      const auto cell = col.find(row);
      ok = cell != col.end() && cell->is_number() && std::isfinite(cell->get<double>());
      if (ok) v[i] = cell->get<double>();
    }
    if (!ok) {
      out.rejections.add(Reject::BadNumber, out.source + ": row " + row + " lacks a finite value");
      continue;
    }
    MeasuredRecord r;
    r.time_s = v[0] / 1000.0;
    r.pressure_altitude_m = v[1] * kFt;
    r.ground_speed_mps = v[2] * kKt;
    r.track_chi_rad = chi_from_compass_deg(v[3]);
    r.tas_mps = static_cast<double>(cas_to_tas(static_cast<real>(v[4] * kKt), static_cast<real>(r.pressure_altitude_m)));
    r.heading_chi_rad = chi_from_compass_deg(v[3] - v[5]);
    r.mass_kg = v[6];
    r.fuel_flow_kgps = v[7] * kPerHour;
    out.records.push_back(r);
  }
  // Object keys come in text order ("1000" before "602"): put the records in time order.
  std::sort(out.records.begin(), out.records.end(),
            [](const MeasuredRecord& a, const MeasuredRecord& b) { return a.time_s < b.time_s; });
  return out;
}

} // namespace tma::traffic
