// Field-level parsers: SWIM altitudes, UTC times, CSV lines, numbers, JSON record spans.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "adapters/traffic/csv_format_spec.hpp"
#include "adapters/traffic/csv_line.hpp"
#include "adapters/traffic/json_record_scanner.hpp"
#include "adapters/traffic/number_text.hpp"
#include "adapters/traffic/swim_altitude.hpp"
#include "adapters/traffic/utc_time.hpp"

namespace tma::traffic {
namespace {

TEST(TrafficParsing, SwimAltitudeForms) {
  EXPECT_EQ(parse_swim_altitude("260").status, SwimAltitudeStatus::Ok);
  EXPECT_DOUBLE_EQ(parse_swim_altitude("260").altitude_ft, 26000);
  EXPECT_DOUBLE_EQ(parse_swim_altitude("260C").altitude_ft, 26000);
  EXPECT_EQ(parse_swim_altitude("260C").flag, 'C');
  EXPECT_DOUBLE_EQ(parse_swim_altitude("260T").altitude_ft, 26000);
  EXPECT_DOUBLE_EQ(parse_swim_altitude("005").altitude_ft, 500);
  EXPECT_EQ(parse_swim_altitude("").status, SwimAltitudeStatus::Missing);
  EXPECT_EQ(parse_swim_altitude("  ").status, SwimAltitudeStatus::Missing);
  EXPECT_EQ(parse_swim_altitude("260X").status, SwimAltitudeStatus::UnknownSuffix);
  EXPECT_EQ(parse_swim_altitude("260X").flag, 'X');
  EXPECT_EQ(parse_swim_altitude("C").status, SwimAltitudeStatus::BadNumber);
  EXPECT_EQ(parse_swim_altitude("2a0").status, SwimAltitudeStatus::BadNumber);
  EXPECT_EQ(parse_swim_altitude("1234").status, SwimAltitudeStatus::BadNumber);
}

TEST(TrafficParsing, Iso8601Utc) {
  // 2020-03-02T00:00:00Z is 1583107200 (the SFO day's first second).
  EXPECT_EQ(parse_iso8601_utc("2020-03-02T00:00:00Z"), 1583107200.0);
  EXPECT_EQ(parse_iso8601_utc("2017-08-02T11:44:08Z"), 1501674248.0);
  EXPECT_EQ(parse_iso8601_utc("2017-08-02 11:44:08"), 1501674248.0);
  EXPECT_EQ(parse_iso8601_utc("2017-08-02T11:44:08+00:00"), 1501674248.0);
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc("2017-08-02T11:44:08.25Z"), 1501674248.25);
  EXPECT_EQ(parse_iso8601_utc("2016-02-29T12:00:00Z"), 1456747200.0);
  EXPECT_FALSE(parse_iso8601_utc("2017-02-29T12:00:00Z"));  // not a leap year
  EXPECT_FALSE(parse_iso8601_utc("2017-08-02T11:44:08+01:00"));
  EXPECT_FALSE(parse_iso8601_utc("2017-08-02"));
  EXPECT_FALSE(parse_iso8601_utc("nan"));
  EXPECT_EQ(format_iso8601_utc(1583107200.0), "2020-03-02T00:00:00Z");
  EXPECT_EQ(format_iso8601_utc(1501674248.9), "2017-08-02T11:44:08Z");
  EXPECT_EQ(format_iso8601_utc(951782400.0), "2000-02-29T00:00:00Z");
  EXPECT_EQ(format_iso8601_utc(-1.0), "1969-12-31T23:59:59Z");
  EXPECT_EQ(format_iso8601_utc(std::nan("")), "(invalid time)");
}

TEST(TrafficParsing, CsvLineQuotes) {
  std::vector<std::string> f;
  ASSERT_TRUE(split_csv_line("a,\"b,c\",\"say \"\"hi\"\"\",\r", ',', f));
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[1], "b,c");
  EXPECT_EQ(f[2], "say \"hi\"");
  EXPECT_EQ(f[3], "");
  EXPECT_FALSE(split_csv_line("a,\"open", ',', f));
}

TEST(TrafficParsing, NumbersAreStrict) {
  EXPECT_EQ(parse_number(" 12.5 ").status, NumberStatus::Ok);
  EXPECT_DOUBLE_EQ(parse_number("+2.212846084148623e-8").value, 2.212846084148623e-8);
  EXPECT_EQ(parse_number("").status, NumberStatus::Missing);
  EXPECT_EQ(parse_number("12a").status, NumberStatus::Bad);
  EXPECT_EQ(parse_number("1,5").status, NumberStatus::Bad);
  EXPECT_EQ(parse_number("nan").status, NumberStatus::NonFinite);
  EXPECT_EQ(parse_number("NaN").status, NumberStatus::NonFinite);
  EXPECT_EQ(parse_number("-inf").status, NumberStatus::NonFinite);
}

TEST(TrafficParsing, JsonRecordSpans) {
  const std::string text = R"([{"a":"}{"},{"b":[1,{"c":2}]} , x {"d":1)";
  const JsonRecordScan scan = scan_json_records(text);
  ASSERT_EQ(scan.records.size(), 3u);
  EXPECT_TRUE(scan.records[0].complete);
  EXPECT_EQ(text.substr(scan.records[0].begin, scan.records[0].end - scan.records[0].begin), R"({"a":"}{"})");
  EXPECT_TRUE(scan.records[1].complete);
  EXPECT_FALSE(scan.records[2].complete);  // cut off
  EXPECT_EQ(scan.stray_offsets.size(), 1u);  // the "x"

  const JsonRecordScan lines = scan_json_records("{\"a\":1}\n{\"a\":2}\n");
  EXPECT_EQ(lines.records.size(), 2u);
  EXPECT_TRUE(lines.stray_offsets.empty());
}

TEST(TrafficParsing, CsvFormatFromText) {
  CsvTrackFormat f = trrrj_positions_format();
  apply_csv_columns("id=icao24, time=ts,alt=baroaltitude,track=", f);
  EXPECT_EQ(f.flight_id_column, "icao24");
  EXPECT_EQ(f.time_column, "ts");
  EXPECT_EQ(f.altitude_column, "baroaltitude");
  EXPECT_EQ(f.track_column, "");
  EXPECT_EQ(f.ground_speed_column, "speed_gnd");  // untouched
  EXPECT_THROW(apply_csv_columns("height=alt", f), std::invalid_argument);
  EXPECT_THROW(apply_csv_columns("lat=", f), std::invalid_argument);
  EXPECT_EQ(parse_altitude_unit("FL"), AltitudeUnit::HundredsOfFeet);
  EXPECT_EQ(parse_time_encoding("ms"), TimeEncoding::EpochMilliseconds);
  EXPECT_THROW(parse_speed_unit("knots"), std::invalid_argument);
  EXPECT_FALSE(is_plausible_utc(1.55e12));  // milliseconds read as seconds
  EXPECT_TRUE(is_plausible_utc(1.55e9));
}

} // namespace
} // namespace tma::traffic
