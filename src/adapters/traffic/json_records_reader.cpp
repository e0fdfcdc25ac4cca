#include "json_records_reader.hpp"

#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "file_text.hpp"
#include "json_record_scanner.hpp"
#include "number_text.hpp"
#include "track_builder.hpp"
#include "utc_time.hpp"

namespace tma::traffic {
namespace {

using nlohmann::json;

// One record being read: its location for messages and the log to count in.
struct RecordContext {
  const json& record;
  std::string where;
  RejectionLog& log;
};

// A numeric value: true with `value` set (kUnknown when the key is unset, absent or null and
// not required); false when the record must be rejected (counted). Numbers written as
// strings are accepted, as some exporters quote them.
bool read_value(const RecordContext& r, const std::string& key, bool required, double& value) {
  value = kUnknown;
  if (key.empty()) return true;
  const auto it = r.record.find(key);
  if (it == r.record.end() || it->is_null()) {
    if (!required) return true;
    r.log.add(Reject::MissingField, r.where + ": no '" + key + "'");
    return false;
  }
  if (it->is_number()) {
    value = it->get<double>();
    return true;
  }
  const ParsedNumber n = it->is_string() ? parse_number(it->get<std::string>()) : ParsedNumber{NumberStatus::Bad, 0};
  if (n.status == NumberStatus::Ok) {
    value = n.value;
    return true;
  }
  if (n.status == NumberStatus::Missing && !required) return true;
  if (n.status == NumberStatus::NonFinite && !required) {
    r.log.add(Reject::NonFiniteOptional, r.where + ": '" + key + "' is " + it->dump());
    return true;
  }
  const Reject reason = n.status == NumberStatus::NonFinite ? Reject::NonFiniteValue
                        : n.status == NumberStatus::Missing ? Reject::MissingField
                                                            : Reject::BadNumber;
  r.log.add(reason, r.where + ": '" + key + "' is " + it->dump());
  return false;
}

std::string read_string(const json& record, const std::string& key) {
  if (key.empty()) return {};
  const auto it = record.find(key);
  if (it == record.end()) return {};
  if (it->is_string()) return std::string(trim_blanks(it->get<std::string>()));
  if (it->is_number_integer()) return std::to_string(it->get<long long>());
  return {};
}

bool read_time(const RecordContext& r, const JsonRecordFormat& f, double& time_s) {
  if (f.time_encoding != TimeEncoding::Iso8601) {
    if (!read_value(r, f.time_key, true, time_s)) return false;
    if (f.time_encoding == TimeEncoding::EpochMilliseconds) time_s /= 1000.0;
    if (!is_plausible_utc(time_s)) {
      r.log.add(Reject::BadTime, r.where + ": '" + f.time_key + "' is not a time from 1970 to 2100 (wrong encoding?)");
      return false;
    }
    return true;
  }
  const std::optional<double> t = parse_iso8601_utc(read_string(r.record, f.time_key));
  if (!t || !is_plausible_utc(*t)) {
    r.log.add(Reject::BadTime, r.where + ": '" + f.time_key + "' is not YYYY-MM-DDTHH:MM:SSZ");
    return false;
  }
  time_s = *t;
  return true;
}

// Reads one parsed record into `builder`; false when it was rejected.
bool read_record(const RecordContext& r, const JsonRecordFormat& f, const std::string& source,
                 TrackBuilder& builder) {
  if (!r.record.is_object()) {
    r.log.add(Reject::MalformedRecord, r.where + ": not an object");
    return false;
  }
  const std::string id = read_string(r.record, f.flight_id_key);
  if (id.empty()) {
    r.log.add(Reject::MissingField, r.where + ": no '" + f.flight_id_key + "'");
    return false;
  }
  TrackPoint p;
  double alt = kUnknown, gs = kUnknown, trk = kUnknown, vr = kUnknown;
  if (!read_time(r, f, p.time_s) || !read_value(r, f.lat_key, true, p.lat_deg) ||
      !read_value(r, f.lon_key, true, p.lon_deg) || !read_value(r, f.altitude_key, false, alt) ||
      !read_value(r, f.ground_speed_key, false, gs) || !read_value(r, f.track_key, false, trk) ||
      !read_value(r, f.vertical_rate_key, false, vr)) {
    return false;
  }
  if (p.lat_deg < -90 || p.lat_deg > 90 || p.lon_deg < -180 || p.lon_deg > 180) {
    r.log.add(Reject::CoordinateOutOfRange,
              r.where + ": lat " + std::to_string(p.lat_deg) + ", lon " + std::to_string(p.lon_deg));
    return false;
  }
  p.altitude_msl_m = to_metres(alt, f.altitude_unit);
  p.ground_speed_mps = to_mps(gs, f.speed_unit);
  p.track_true_deg = is_known(trk) ? wrap_degrees_360(trk) : kUnknown;
  p.vertical_rate_mps = to_mps(vr, f.vertical_rate_unit);
  Track& t = builder.track(id, source);
  if (t.callsign.empty()) t.callsign = read_string(r.record, f.callsign_key);
  if (t.icao_type.empty()) t.icao_type = read_string(r.record, f.icao_type_key);
  t.points.push_back(p);
  return true;
}

} // namespace

JsonRecordFormat egkk_calibration_format() {
  JsonRecordFormat f;
  f.track_key.clear();
  return f;
}

ReadResult read_json_records(const std::filesystem::path& file, const JsonRecordFormat& f) {
  const FileText content = read_file_text(file);
  const std::string source = file.string();
  ReadResult result;
  const JsonRecordScan scan = scan_json_records(content.text);
  for (std::size_t off : scan.stray_offsets) {
    result.rejections.add(Reject::MalformedRecord, source + ":" + std::to_string(line_of_offset(content.text, off)) +
                                                       ": text outside any record");
  }
  TrackBuilder builder;
  for (std::size_t i = 0; i < scan.records.size(); ++i) {
    const JsonRecordSpan& span = scan.records[i];
    const std::string where =
        source + ": record " + std::to_string(i) + " (line " + std::to_string(line_of_offset(content.text, span.begin)) + ")";
    ++result.records;
    if (!span.complete) {
      result.rejections.add(Reject::MalformedRecord,
                            where + ": cut off at the end of the file" + (content.damage.empty() ? "" : " (" + content.damage + ")"));
      continue;
    }
    const std::string_view text(content.text.data() + span.begin, span.end - span.begin);
    json record = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (record.is_discarded()) {
      result.rejections.add(Reject::MalformedRecord, where + ": not valid JSON");
      continue;
    }
    if (read_record({record, where, result.rejections}, f, source, builder)) ++result.points;
  }
  if (!content.damage.empty() && (scan.records.empty() || scan.records.back().complete)) {
    result.rejections.add(Reject::MalformedRecord, source + ": file ends early: " + content.damage);
  }
  result.tracks = std::move(builder).finish(f.split_gap_s);
  return result;
}

} // namespace tma::traffic
