#include "openap_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>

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

/// An OpenAP synonym table (orig,new), upper case; empty when the file is absent.
std::map<std::string, std::string> load_synonyms(const fs::path& syn) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!fs::exists(syn, ec)) return out;
  const CsvTable t = CsvTable::load(syn.string());
  const std::size_t orig = t.column("orig");
  const std::size_t repl = t.column("new");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.blank(r, orig) || t.blank(r, repl)) {
      throw PerformanceDataError(syn.string(), "line " + std::to_string(t.line(r)), "blank type in a synonym row");
    }
    out.emplace(normalise_type(t.text(r, orig)), normalise_type(t.text(r, repl)));
  }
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

  synonyms_ = load_synonyms(aircraft / "_synonym.csv");
  drag_synonyms_ = load_synonyms(root / "dragpolar" / "_synonym.csv");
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
  std::size_t r = 0;
  const std::string want = upper(name);
  const auto it = engine_rows_.find(want);
  if (it != engine_rows_.end()) {
    r = it->second;
  } else {
    // OpenAP's prop.engine: the first row, in file order, whose name starts with the name.
    const std::size_t col = engines_.column("name");
    bool found = false;
    for (std::size_t k = 0; k < engines_.rows() && !found && !want.empty(); ++k) {
      if (upper(engines_.text(k, col)).rfind(want, 0) == 0) {
        r = k;
        found = true;
      }
    }
    if (!found) return std::nullopt;
  }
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

namespace {

/// A drag polar and the flap parameters of the non-clean configuration (OpenAP drag.py).
struct Polar {
  double cd0 = 0, k = 0, cd0_gear = 0;
  double flap_lambda_f = 0, flap_cf_c = 0, flap_sf_s = 0;
};

void read_flaps(const YamlFields& f, Polar& p) {
  p.flap_lambda_f = f.number("flaps.lambda_f", 0.0, 5.0);
  p.flap_cf_c = f.number("flaps.cf/c", 0.0, 1.0);
  p.flap_sf_s = f.number("flaps.Sf/S", 0.0, 1.0);
}

/// A type's own polar: `dragpolar/<type>.yml` (flaps from it when it has them, else from
/// `flaps_fallback`), else the drag block of its aircraft file `ac` (may be null); nothing
/// when it has neither. `source` says which.
std::optional<Polar> own_polar(const OpenapFolder& folder, const std::string& type, const YamlFields* ac,
                               const YamlFields& flaps_fallback, DragPolarSource& source, std::string& file) {
  Polar p;
  const std::string dp_path = folder.dragpolar_file(type);
  if (!dp_path.empty()) {
    const YamlFields dp = YamlFields::load(dp_path);
    p.cd0 = dp.number("clean.cd0", 1e-3, 0.2);
    p.k = dp.number("clean.k", 1e-3, 0.5);
    p.cd0_gear = dp.number("gears", 0.0, 0.2);
    read_flaps(dp.has("flaps") ? dp : flaps_fallback, p);
    source = DragPolarSource::DragpolarFile;
    file = dp_path;
    return p;
  }
  if (ac == nullptr || !ac->has("drag")) return std::nullopt;
  p.cd0 = ac->number("drag.cd0", 1e-3, 0.2);
  p.k = ac->number("drag.k", 1e-3, 0.5);
  p.cd0_gear = ac->number("drag.gears", 0.0, 0.2);
  read_flaps(*ac, p);
  source = DragPolarSource::AircraftFile;
  file = ac->file();
  return p;
}

/// The own polar of another type (a donor), with its flaps from its own files where they
/// have them, else from the borrower's aircraft file.
std::optional<Polar> donor_polar(const OpenapFolder& folder, const std::string& donor, const YamlFields& borrower_ac,
                                 std::string& file) {
  const std::string ac_path = folder.aircraft_file(donor);
  std::optional<YamlFields> ac;
  if (!ac_path.empty()) ac = YamlFields::load(ac_path);
  const YamlFields& flaps = ac && ac->has("flaps") ? *ac : borrower_ac;
  DragPolarSource ignored = DragPolarSource::DragpolarFile;
  return own_polar(folder, donor, ac ? &*ac : nullptr, flaps, ignored, file);
}

std::string tonnes(double kg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f t", kg / 1000.0);
  return buf;
}

/// Issue 16: the polar of a type that has none. Its synonym's (dragpolar/_synonym.csv, then
/// aircraft/_synonym.csv) when that type has a polar of its own, else that of the type with
/// an aircraft file and a polar of its own nearest by MTOW (ties to the first name).
std::optional<Polar> borrowed_polar(const OpenapFolder& folder, OpenapType& out, const YamlFields& ac) {
  const std::pair<const std::map<std::string, std::string>*, const char*> tables[] = {
      {&folder.drag_synonyms(), "dragpolar/_synonym.csv"}, {&folder.synonyms(), "aircraft/_synonym.csv"}};
  for (const auto& [table, name] : tables) {
    const auto it = table->find(out.type);
    if (it == table->end() || it->second == out.type) continue;
    if (std::optional<Polar> p = donor_polar(folder, it->second, ac, out.drag_file)) {
      out.drag_from = it->second;
      out.drag_rule = std::string("synonym in ") + name;
      return p;
    }
  }
  std::string best;
  double best_mtow = 0;
  for (const std::string& candidate : folder.aircraft_types()) {  // sorted
    if (candidate == out.type) continue;
    const YamlFields cand = YamlFields::load(folder.aircraft_file(candidate));
    if (folder.dragpolar_file(candidate).empty() && !cand.has("drag")) continue;
    const double mtow = cand.number("mtow", 500.0, 1.0e6);
    if (best.empty() || std::fabs(mtow - out.mtow_kg) < std::fabs(best_mtow - out.mtow_kg)) {
      best = candidate;
      best_mtow = mtow;
    }
  }
  if (best.empty()) return std::nullopt;
  out.drag_from = best;
  out.drag_rule = "nearest MTOW: " + tonnes(best_mtow) + " against " + tonnes(out.mtow_kg);
  return donor_polar(folder, best, ac, out.drag_file);
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

} // namespace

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
  // both; the dragpolar file is the newer fit), else borrowed. Flaps from the drag-polar
  // file when it has them, else from the aircraft file. The polar's coefficients apply to
  // this type's own wing area, as OpenAP's drag.py does with a synonym's polar.
  std::optional<Polar> polar = own_polar(folder, out.type, &ac, ac, out.drag_source, out.drag_file);
  if (!polar) {
    polar = borrowed_polar(folder, out, ac);
    out.drag_source = DragPolarSource::Borrowed;
    if (!polar) {
      out.missing = "no drag polar (neither dragpolar/ file nor a drag block in " + ac_path +
                    ") and no other type to borrow one from";
      return out;
    }
  }
  p.cd0 = static_cast<real>(polar->cd0);
  p.k = static_cast<real>(polar->k);
  p.cd0_gear = static_cast<real>(polar->cd0_gear);
  p.flap_lambda_f = static_cast<real>(polar->flap_lambda_f);
  p.flap_cf_c = static_cast<real>(polar->flap_cf_c);
  p.flap_sf_s = static_cast<real>(polar->flap_sf_s);

  // Fuel model: the type's own row, else OpenAP's `default` row (fuel.py).
  std::optional<FuelModel> fuel = folder.fuel_model(out.type);
  out.fuel_source = FuelModelSource::Own;
  if (!fuel) {
    fuel = folder.fuel_model("default");
    out.fuel_source = FuelModelSource::DefaultRow;
    if (!fuel) {
      out.missing = "no fuel model for " + out.type + " in fuel/fuel_models.csv, and no default row there";
      return out;
    }
  }
  out.fuel_engine = fuel->engine_type;
  // Engines: their absence makes the type a surrogate, not an error.
  out.engine_asked = default_engine;
  const std::optional<EngineRecord> eng = folder.engine(default_engine);
  if (!eng) {
    out.missing = "default engine " + default_engine + " of " + out.type +
                  " not in engine/engines.csv (no row's name starts with it either)";
    return out;
  }
  out.engine = eng->name;
  double fuel_scale = 1.0;
  if (out.fuel_source == FuelModelSource::Own) {
    const std::optional<EngineRecord> fit_eng = folder.engine(fuel->engine_type);
    if (!fit_eng) {
      out.missing = "fuel-model engine " + fuel->engine_type + " of " + out.type + " not in engine/engines.csv";
      return out;
    }
    // The fit is for the fuel model's engine; scale by take-off fuel flow to the default one.
    fuel_scale = eng->ff_to_kgps / fit_eng->ff_to_kgps;
  } else {
    // OpenAP fuel.py: the default row is a fit of fuel flow over take-off fuel flow (its
    // engine_type is `default`, no engine), so its scale is the engine's ff_to in kg/s.
    fuel_scale = eng->ff_to_kgps;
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
  p.fuel_scale = static_cast<real>(fuel_scale);
  p.surrogate = false;

  finalise_performance(p);
  const std::string why = validate_performance(p);
  if (!why.empty()) throw PerformanceDataError(ac_path, "", "implausible performance data: " + why);
  out.complete = true;
  return out;
}

std::string describe_fuel_model(const OpenapType& t) {
  std::string engine = t.engine;
  if (!t.engine_asked.empty() && upper(t.engine_asked) != upper(t.engine)) {
    engine += " (first engines.csv row for " + t.engine_asked + ")";
  }
  if (t.fuel_source == FuelModelSource::DefaultRow) {
    return "default row x " + fixed(t.params.fuel_scale, 3) + " (ff_to of " + engine + ")";
  }
  std::string s = "own (" + t.fuel_engine;
  if (upper(t.fuel_engine) != upper(t.engine)) s += " x " + fixed(t.params.fuel_scale, 3) + " for " + engine;
  return s + ")";
}

std::string describe_drag_polar(const OpenapType& t) {
  // The file as `<folder>/<file>`, e.g. "dragpolar/a320.yml", "aircraft/a19n.yml".
  const fs::path f(t.drag_file);
  const std::string file = (f.parent_path().filename() / f.filename()).generic_string();
  switch (t.drag_source) {
    case DragPolarSource::DragpolarFile:
      return "own (" + file + ")";
    case DragPolarSource::AircraftFile:
      return "own (" + file + " drag block)";
    case DragPolarSource::Borrowed:
      break;
  }
  return "borrowed from " + t.drag_from + " (" + t.drag_rule + "; " + file + ")";
}

} // namespace tma::performance
