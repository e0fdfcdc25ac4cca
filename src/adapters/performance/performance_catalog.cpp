#include "performance_catalog.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "adapters/performance/openap_loader.hpp"
#include "core/performance.hpp"

namespace tma::performance {
namespace {

constexpr const char* kFallbackType = "A320";

std::string tonnes(double kg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f t", kg / 1000.0);
  return buf;
}

} // namespace

PerformanceCatalog::PerformanceCatalog(const std::string& openap_dir) {
  if (!openap_dir.empty()) {
    const OpenapFolder folder(openap_dir);
    // Every type is loaded here, once, so that a bad file fails at start-up and resolve()
    // never throws; the nearest-MTOW rule needs every candidate's MTOW anyway.
    for (const std::string& type : folder.aircraft_types()) {
      OpenapType t = load_openap_type(folder, type);
      if (t.complete) {
        complete_.emplace(type, t.params);
        TypeModel m;
        m.type = type;
        m.mtow_kg = t.mtow_kg;
        m.fuel_model = describe_fuel_model(t);
        m.drag_polar = describe_drag_polar(t);
        m.default_fuel_row = t.fuel_source == FuelModelSource::DefaultRow;
        m.borrowed_drag = t.drag_source == DragPolarSource::Borrowed;
        models_.emplace(type, m);
      } else {
        incomplete_mtow_.emplace(type, t.mtow_kg);
        incomplete_why_.emplace(type, t.missing);
      }
    }
    synonyms_ = folder.synonyms();
  }
  if (complete_.find(kFallbackType) == complete_.end()) {
    complete_.emplace(kFallbackType, a320_performance());
    TypeModel m;
    m.type = kFallbackType;
    m.mtow_kg = static_cast<double>(a320_performance().mtow_kg);
    m.fuel_model = "own (built-in A320 record)";
    m.drag_polar = "own (built-in A320 record)";
    models_[kFallbackType] = m;
  }
}

std::string TypeModel::summary() const {
  if (surrogate) return "full surrogate of " + surrogate_of + (reason.empty() ? "" : ": " + reason);
  return "fuel model " + fuel_model + "; drag polar " + drag_polar;
}

std::vector<TypeModel> PerformanceCatalog::type_models() const {
  std::vector<TypeModel> out;
  // Sorted, once each (an incomplete folder A320 is listed as the built-in that stands in).
  std::set<std::string> types;
  for (const auto& [type, m] : models_) types.insert(type);
  for (const auto& [type, mtow] : incomplete_mtow_) types.insert(type);
  for (const std::string& t : types) out.push_back(model_of(t));
  return out;
}

TypeModel PerformanceCatalog::model_of(const std::string& icao_type, std::optional<double> mtow_hint_kg) const {
  const std::string type = normalise_type(icao_type);
  const auto it = type.empty() ? models_.end() : models_.find(type);
  if (it != models_.end()) return it->second;
  const TypeResolution r = surrogate_for(type, mtow_hint_kg);
  TypeModel m;
  m.type = type;
  const auto known = incomplete_mtow_.find(type);
  m.mtow_kg = known != incomplete_mtow_.end() ? known->second : 0.0;
  m.surrogate = true;
  m.surrogate_of = r.model_type;
  m.fuel_model = "surrogate of " + r.model_type;
  m.drag_polar = "surrogate of " + r.model_type;
  m.reason = r.reason;
  return m;
}

std::vector<std::string> PerformanceCatalog::types_with_data() const {
  std::vector<std::string> out;
  for (const auto& [type, p] : complete_) out.push_back(type);
  return out;
}

const PerformanceParams* PerformanceCatalog::find(const std::string& icao_type) const {
  const auto it = complete_.find(normalise_type(icao_type));
  return it == complete_.end() ? nullptr : &it->second;
}

int PerformanceCatalog::row(const std::string& model_type, bool surrogate) {
  const auto key = std::make_pair(model_type, surrogate);
  const auto it = rows_.find(key);
  if (it != rows_.end()) return it->second;
  PerformanceParams p = complete_.at(model_type);
  p.surrogate = surrogate;
  const int index = static_cast<int>(table_.size());
  table_.push_back(p);
  table_types_.push_back(model_type);
  rows_.emplace(key, index);
  return index;
}

TypeResolution PerformanceCatalog::surrogate_for(const std::string& type,
                                                 std::optional<double> mtow_hint_kg) const {
  TypeResolution r;
  r.surrogate = true;
  std::string why;
  if (type.empty()) {
    why = "no aircraft type given";
  } else {
    const auto inc = incomplete_why_.find(type);
    why = inc != incomplete_why_.end() ? inc->second : "no performance data for " + type;
  }

  // 1. OpenAP's synonym table.
  const auto syn = synonyms_.find(type);
  if (syn != synonyms_.end()) {
    if (complete_.count(syn->second) != 0) {
      r.model_type = syn->second;
      r.reason = why + "; OpenAP synonym " + syn->second;
      return r;
    }
    why += "; its synonym " + syn->second + " has no data either";
  }

  // 2. The nearest type with data by MTOW, when the MTOW is known: from the type's own
  // aircraft file, else from the caller's hint.
  double mtow = 0;
  std::string mtow_from;
  const auto known = incomplete_mtow_.find(type);
  if (known != incomplete_mtow_.end()) {
    mtow = known->second;
    mtow_from = "aircraft file";
  } else if (mtow_hint_kg && std::isfinite(*mtow_hint_kg) && *mtow_hint_kg > 0) {
    mtow = *mtow_hint_kg;
    mtow_from = "hint";
  }
  if (mtow > 0) {
    std::string best;
    double best_diff = 0;
    for (const auto& [candidate, p] : complete_) {  // sorted: ties go to the first name
      const double diff = std::fabs(static_cast<double>(p.mtow_kg) - mtow);
      if (best.empty() || diff < best_diff) {
        best = candidate;
        best_diff = diff;
      }
    }
    r.model_type = best;
    r.reason = why + "; nearest type by MTOW (" + tonnes(mtow) + " from " + mtow_from + "): " + best + " (" +
               tonnes(complete_.at(best).mtow_kg) + ")";
    return r;
  }

  // 3. The A320.
  r.model_type = kFallbackType;
  r.reason = why + "; MTOW unknown, the A320 stands in";
  return r;
}

std::string type_models_markdown(const PerformanceCatalog& catalog) {
  std::string out = "| type | MTOW | fuel model | drag polar |\n|---|---|---|---|\n";
  for (const TypeModel& m : catalog.type_models()) {
    const std::string mtow = m.mtow_kg > 0 ? tonnes(m.mtow_kg) : "-";
    if (m.surrogate) {
      out += "| " + m.type + " | " + mtow + " | full surrogate of " + m.surrogate_of + " | (" + m.reason + ") |\n";
    } else {
      out += "| " + m.type + " | " + mtow + " | " + m.fuel_model + " | " + m.drag_polar + " |\n";
    }
  }
  return out;
}

TypeResolution PerformanceCatalog::resolve(const std::string& icao_type, std::optional<double> mtow_hint_kg) {
  const std::string type = normalise_type(icao_type);
  TypeResolution r;
  if (!type.empty() && complete_.count(type) != 0) {
    r.model_type = type;
    r.surrogate = false;
  } else {
    r = surrogate_for(type, mtow_hint_kg);
  }
  r.requested_type = icao_type;
  r.index = row(r.model_type, r.surrogate);
  const TypeModel& m = models_.at(r.model_type);
  r.model = m.summary();
  r.partial_data = !r.surrogate && (m.default_fuel_row || m.borrowed_drag);
  return r;
}

std::string TypeResolution::note() const {
  if (surrogate) return "type " + requested_type + ": flown on a surrogate (" + model_type + "): " + reason;
  if (partial_data) return "type " + requested_type + ": " + model;
  return {};
}

} // namespace tma::performance
