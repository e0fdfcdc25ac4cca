#include "openap_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "core/performance.hpp"
#include "yaml_fields.hpp"

namespace tma::performance {
namespace fs = std::filesystem;

std::string normalise_type(const std::string& type) {
  std::string out;
  for (const char c : type) {
    if (!std::isspace(static_cast<unsigned char>(c))) {
      out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
  }
  return out;
}

namespace {

/// Upper-case stem -> path of every `<dir>/*.yml` not starting with '_'.
std::map<std::string, std::string> list_yml(const fs::path& dir) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec) || e.path().extension() != ".yml") continue;
    const std::string stem = e.path().stem().string();
    if (stem.empty() || stem[0] == '_') continue;
    out.emplace(normalise_type(stem), e.path().string());
  }
  return out;
}

std::string lookup(const std::map<std::string, std::string>& m, const std::string& type) {
  const auto it = m.find(normalise_type(type));
  return it == m.end() ? std::string() : it->second;
}

std::string upper(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

} // namespace

OpenapFolder::OpenapFolder(std::string dir) : dir_(std::move(dir)) {
  const fs::path root(dir_);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw PerformanceDataError(dir_, "", "not a folder (an OpenAP data folder is needed)");
  const fs::path aircraft = root / "aircraft";
  if (!fs::is_directory(aircraft, ec)) throw PerformanceDataError(aircraft.string(), "", "missing folder of aircraft files");
  aircraft_files_ = list_yml(aircraft);
  dragpolar_files_ = list_yml(root / "dragpolar");

  fuel_ = CsvTable::load((root / "fuel" / "fuel_models.csv").string());
  const std::size_t fuel_type = fuel_.column("typecode");
  for (const char* c : {"engine_type", "c1", "c2", "c3"}) fuel_.column(c);
  for (std::size_t r = 0; r < fuel_.rows(); ++r) fuel_rows_.emplace(upper(fuel_.text(r, fuel_type)), r);

  engines_ = CsvTable::load((root / "engine" / "engines.csv").string());
  const std::size_t eng_name = engines_.column("name");
  for (const char* c : {"bpr", "max_thrust", "ff_to", "cruise_thrust", "cruise_mach"}) engines_.column(c);
  for (std::size_t r = 0; r < engines_.rows(); ++r) engine_rows_.emplace(upper(engines_.text(r, eng_name)), r);

  const fs::path syn = aircraft / "_synonym.csv";
  if (fs::exists(syn, ec)) {
    const CsvTable t = CsvTable::load(syn.string());
    const std::size_t orig = t.column("orig");
    const std::size_t repl = t.column("new");
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (t.blank(r, orig) || t.blank(r, repl)) {
        throw PerformanceDataError(syn.string(), "line " + std::to_string(t.line(r)), "blank type in a synonym row");
      }
      synonyms_.emplace(normalise_type(t.text(r, orig)), normalise_type(t.text(r, repl)));
    }
  }
}

std::vector<std::string> OpenapFolder::aircraft_types() const {
  std::vector<std::string> out;
  for (const auto& [type, path] : aircraft_files_) out.push_back(type);
  return out;
}

std::string OpenapFolder::aircraft_file(const std::string& type) const { return lookup(aircraft_files_, type); }

std::string OpenapFolder::dragpolar_file(const std::string& type) const { return lookup(dragpolar_files_, type); }

std::optional<std::string> OpenapFolder::synonym(const std::string& type) const {
  const auto it = synonyms_.find(normalise_type(type));
  if (it == synonyms_.end()) return std::nullopt;
  return it->second;
}

std::optional<FuelModel> OpenapFolder::fuel_model(const std::string& type) const {
  const auto it = fuel_rows_.find(normalise_type(type));
  if (it == fuel_rows_.end()) return std::nullopt;
  const std::size_t r = it->second;
  FuelModel f;
  f.engine_type = fuel_.text(r, fuel_.column("engine_type"));
  f.c1 = fuel_.number(r, fuel_.column("c1"));
  f.c2 = fuel_.number(r, fuel_.column("c2"));
  f.c3 = fuel_.number(r, fuel_.column("c3"));
  if (f.engine_type.empty()) {
    throw PerformanceDataError(fuel_.file(), "line " + std::to_string(fuel_.line(r)) + ", column engine_type", "is blank");
  }
  if (f.c1 <= 0 || f.c2 <= 0) {
    throw PerformanceDataError(fuel_.file(), "line " + std::to_string(fuel_.line(r)) + ", columns c1, c2",
                               "must be positive (the fit is c1 - exp(-c2 (...)))");
  }
  return f;
}

std::optional<EngineRecord> OpenapFolder::engine(const std::string& name) const {
  const auto it = engine_rows_.find(upper(name));
  if (it == engine_rows_.end()) return std::nullopt;
  const std::size_t r = it->second;
  const std::string where = "line " + std::to_string(engines_.line(r)) + ", column ";
  auto positive = [&](const char* col, double max) {
    const double v = engines_.number(r, engines_.column(col));
    if (!(v > 0 && v <= max)) {
      std::ostringstream s;
      s << v << " is out of range (0, " << max << "]";
      throw PerformanceDataError(engines_.file(), where + col, s.str());
    }
    return v;
  };
  auto optional_cell = [&](const char* col) {
    const std::size_t c = engines_.column(col);
    if (engines_.blank(r, c)) return 0.0;
    const double v = engines_.number(r, c);
    if (v < 0) throw PerformanceDataError(engines_.file(), where + col, "must not be negative");
    return v;
  };
  EngineRecord e;
  e.name = engines_.text(r, engines_.column("name"));
  e.bpr = positive("bpr", 20.0);
  e.max_thrust_n = positive("max_thrust", 1.0e6);
  e.ff_to_kgps = positive("ff_to", 20.0);
  e.cruise_thrust_n = optional_cell("cruise_thrust");
  e.cruise_mach = optional_cell("cruise_mach");
  return e;
}

OpenapType load_openap_type(const OpenapFolder& folder, const std::string& type_in) {
  OpenapType out;
  out.type = normalise_type(type_in);
  const std::string ac_path = folder.aircraft_file(out.type);
  if (ac_path.empty()) {
    throw PerformanceDataError(folder.dir() + "/aircraft", out.type, "no aircraft file for this type");
  }
  const YamlFields ac = YamlFields::load(ac_path);
  PerformanceParams& p = out.params;

  // Masses and fuel capacity (litres).
  out.mtow_kg = ac.number("mtow", 500.0, 1.0e6);
  p.mtow_kg = static_cast<real>(out.mtow_kg);
  p.oew_kg = static_cast<real>(ac.number("oew", 100.0, 1.0e6));
  p.fuel_capacity_l = static_cast<real>(ac.number("mfc", 10.0, 1.0e6));
  p.wing_area_m2 = static_cast<real>(ac.number("wing.area", 1.0, 2000.0));
  p.wing_span_m = static_cast<real>(ac.number("wing.span", 1.0, 200.0));
  p.engine_count = ac.integer("engine.number", 1, 4);
  const std::string default_engine = ac.text("engine.default");
  p.rear_engines = upper(ac.text("engine.mount")) == "REAR";  // OpenAP drag.nonclean()
  p.cruise_alt_m = static_cast<real>(ac.number("cruise.height", 1000.0, 25000.0));
  const double ac_cruise_mach = ac.number("cruise.mach", 0.1, 0.99);

  // Drag polar: dragpolar/<type>.yml, else the aircraft file's drag block (OpenAP keeps
  // both; the dragpolar file is the newer fit). Flaps from the drag-polar file when it has
  // them, else from the aircraft file.
  const std::string dp_path = folder.dragpolar_file(out.type);
  if (!dp_path.empty()) {
    const YamlFields dp = YamlFields::load(dp_path);
    p.cd0 = static_cast<real>(dp.number("clean.cd0", 1e-3, 0.2));
    p.k = static_cast<real>(dp.number("clean.k", 1e-3, 0.5));
    p.cd0_gear = static_cast<real>(dp.number("gears", 0.0, 0.2));
    const YamlFields& flaps = dp.has("flaps") ? dp : ac;
    p.flap_lambda_f = static_cast<real>(flaps.number("flaps.lambda_f", 0.0, 5.0));
    p.flap_cf_c = static_cast<real>(flaps.number("flaps.cf/c", 0.0, 1.0));
    p.flap_sf_s = static_cast<real>(flaps.number("flaps.Sf/S", 0.0, 1.0));
  } else {
    if (!ac.has("drag")) {
      out.missing = "no drag polar (neither dragpolar/ file nor a drag block in " + ac_path + ")";
      return out;
    }
    p.cd0 = static_cast<real>(ac.number("drag.cd0", 1e-3, 0.2));
    p.k = static_cast<real>(ac.number("drag.k", 1e-3, 0.5));
    p.cd0_gear = static_cast<real>(ac.number("drag.gears", 0.0, 0.2));
    p.flap_lambda_f = static_cast<real>(ac.number("flaps.lambda_f", 0.0, 5.0));
    p.flap_cf_c = static_cast<real>(ac.number("flaps.cf/c", 0.0, 1.0));
    p.flap_sf_s = static_cast<real>(ac.number("flaps.Sf/S", 0.0, 1.0));
  }

  // Fuel model and engines: their absence makes the type a surrogate, not an error.
  const std::optional<FuelModel> fuel = folder.fuel_model(out.type);
  if (!fuel) {
    out.missing = "no fuel model for " + out.type + " in fuel/fuel_models.csv";
    return out;
  }
  const std::optional<EngineRecord> eng = folder.engine(default_engine);
  if (!eng) {
    out.missing = "default engine " + default_engine + " of " + out.type + " not in engine/engines.csv";
    return out;
  }
  const std::optional<EngineRecord> fit_eng = folder.engine(fuel->engine_type);
  if (!fit_eng) {
    out.missing = "fuel-model engine " + fuel->engine_type + " of " + out.type + " not in engine/engines.csv";
    return out;
  }
  p.engine_max_thrust_n = static_cast<real>(eng->max_thrust_n);
  p.bypass_ratio = static_cast<real>(eng->bpr);
  // OpenAP thrust.py: the engine's cruise point when it has one, else 0.2 Fmax + 890 N at
  // the aircraft's cruise Mach.
  if (eng->cruise_mach > 0 && eng->cruise_thrust_n > 0) {
    p.cruise_mach = static_cast<real>(eng->cruise_mach);
    p.engine_cruise_thrust_n = static_cast<real>(eng->cruise_thrust_n);
  } else {
    p.cruise_mach = static_cast<real>(ac_cruise_mach);
    p.engine_cruise_thrust_n = static_cast<real>(0.2 * eng->max_thrust_n + 890.0);
  }
  p.fuel_c1 = static_cast<real>(fuel->c1);
  p.fuel_c2 = static_cast<real>(fuel->c2);
  p.fuel_c3 = static_cast<real>(fuel->c3);
  // The fit is for the fuel model's engine; scale by take-off fuel flow to the default one.
  p.fuel_scale = static_cast<real>(eng->ff_to_kgps / fit_eng->ff_to_kgps);
  p.surrogate = false;

  finalise_performance(p);
  const std::string why = validate_performance(p);
  if (!why.empty()) throw PerformanceDataError(ac_path, "", "implausible performance data: " + why);
  out.complete = true;
  return out;
}

} // namespace tma::performance
