// Corrupt inputs give clear errors or counted rejections, never a crash, and never cost the
// good records beside them.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "adapters/traffic/csv_track_reader.hpp"
#include "adapters/traffic/file_text.hpp"
#include "adapters/traffic/json_records_reader.hpp"
#include "adapters/traffic/sfo_swim_reader.hpp"
#include "temp_dir.hpp"

namespace tma::traffic {
namespace {

using test::TempDir;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

bool any_message_contains(const RejectionLog& log, const std::string& needle) {
  for (const std::string& m : log.messages()) {
    if (contains(m, needle)) return true;
  }
  return false;
}

std::string gzip(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size())) + 32;
  std::string out(size, '\0');
  z_stream z{};
  // windowBits 15 + 16: a gzip wrapper, as the data set's .json.gz has.
  deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

const char* kRecord = R"({"type":"Feature","properties":{"flysfo:event":"A","icao:aircraft":"A320",
"icao:airline":"UAL","sfomuseum:flight_number":["UAL1","UA1"],"flysfo:flight_number":"UA1"}})";

std::string path_file(const std::string& altitude_2) {
  return R"({"type":"Feature","geometry":{"type":"LineString","coordinates":[[-122.0,37.5],[-122.1,37.52],[-122.2,37.54]]},
"properties":{"swim:timestamps":[1583150000,1583150060,1583150120],"swim:altitudes":["100C",")" +
         altitude_2 + R"(","080"],"swim:speeds":[250,240,230]}})";
}

TEST(TrafficCorruptInput, TruncatedGeoJsonCostsOnlyThatFlight) {
  TempDir dir("truncated-geojson");
  dir.write("1/1.geojson", kRecord);
  dir.write("1/1-alt-swim-path.geojson", path_file("090C"));
  dir.write("2/2.geojson", kRecord);
  const std::string whole = path_file("090C");
  dir.write("2/2-alt-swim-path.geojson", whole.substr(0, whole.size() / 2));
  dir.write("3/3.geojson", kRecord);  // no track file at all
  const ReadResult r = read_sfo_swim(dir.path());
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_EQ(r.tracks.front().flight_id, "1");
  EXPECT_EQ(r.tracks.front().callsign, "UAL1");
  EXPECT_EQ(r.tracks.front().points.size(), 3u);
  EXPECT_EQ(r.rejections.count(Reject::UnreadableFile), 1u);
  EXPECT_EQ(r.rejections.count(Reject::MissingTrackFile), 1u);
  // The message names the file and the line where parsing stopped.
  EXPECT_TRUE(any_message_contains(r.rejections, "2-alt-swim-path.geojson:2:")) << r.rejections.messages().front();
}

TEST(TrafficCorruptInput, UnknownAltitudeSuffixIsACountedRejection) {
  TempDir dir("altitude-suffix");
  dir.write("7/7.geojson", kRecord);
  dir.write("7/7-alt-swim-path.geojson", path_file("090X"));
  const ReadResult r = read_sfo_swim(dir.path());
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_EQ(r.tracks.front().points.size(), 2u);
  EXPECT_EQ(r.rejections.count(Reject::UnknownAltitudeSuffix), 1u);
  EXPECT_TRUE(any_message_contains(r.rejections, "point 1: altitude \"090X\""));
  EXPECT_EQ(r.records, 3u);
}

TEST(TrafficCorruptInput, EmptyAltitudeIsMissingNotRejected) {
  TempDir dir("altitude-empty");
  dir.write("8/8.geojson", kRecord);
  dir.write("8/8-alt-swim-path.geojson", path_file(""));
  const ReadResult r = read_sfo_swim(dir.path());
  ASSERT_EQ(r.tracks.size(), 1u);
  ASSERT_EQ(r.tracks.front().points.size(), 3u);
  EXPECT_FALSE(is_known(r.tracks.front().points[1].altitude_msl_m));
  EXPECT_EQ(r.rejections.total(), 0u);
}

const char* kCsvHeader = "flight_id,timestamp,latitude,longitude,altitude,speed_gnd,track_gnd,vert_speed\n";

TEST(TrafficCorruptInput, CsvRowsWithMissingColumnsAndNaN) {
  TempDir dir("csv");
  const auto file = dir.write("pos.csv", std::string(kCsvHeader) +
                                             "a,2017-08-02T11:44:08Z,51.9,-1.1,14000,300,150,-100\n"  // line 2
                                             "a,2017-08-02T11:44:13Z,51.9,-1.1\n"                     // line 3: short
                                             "a,2017-08-02T11:44:18Z,nan,-1.1,14000,300,150,-100\n"   // line 4: NaN lat
                                             "a,2017-08-02T11:44:23Z,51.8,-1.1,NaN,300,150,-100\n"    // line 5: NaN altitude
                                             "a,2017-08-02T11:44:28Z,51.8,-1.1,NA,300,150,NA\n"       // line 6: missing
                                             "a,yesterday,51.8,-1.1,14000,300,150,-100\n"             // line 7: bad time
                                             "a,2017-08-02T11:44:38Z,51.8,-1.1,14000,3x0,150,-100\n"  // line 8: bad number
                                             "\n"
                                             "b,2017-08-02T11:44:43Z,51.7,-1.0,13000,290,150,-100\n");
  const ReadResult r = read_csv_tracks(file, trrrj_positions_format());
  EXPECT_EQ(r.records, 8u);
  EXPECT_EQ(r.points, 4u);
  EXPECT_EQ(r.tracks.size(), 2u);
  EXPECT_EQ(r.rejections.count(Reject::MalformedRecord), 1u);
  EXPECT_EQ(r.rejections.count(Reject::NonFiniteValue), 1u);     // the latitude: row dropped
  EXPECT_EQ(r.rejections.count(Reject::NonFiniteOptional), 1u);  // the altitude: value unknown
  EXPECT_EQ(r.rejections.count(Reject::BadTime), 1u);
  EXPECT_EQ(r.rejections.count(Reject::BadNumber), 1u);
  EXPECT_TRUE(any_message_contains(r.rejections, "pos.csv:3: 4 columns, the header has 8"));
  EXPECT_TRUE(any_message_contains(r.rejections, "pos.csv:4: column 'latitude' has \"nan\""));
  EXPECT_TRUE(any_message_contains(r.rejections, "pos.csv:7:"));
  ASSERT_EQ(r.tracks.front().points.size(), 3u);
  EXPECT_FALSE(is_known(r.tracks.front().points[1].altitude_msl_m));  // NaN: unknown, kept
  EXPECT_FALSE(is_known(r.tracks.front().points[2].altitude_msl_m));  // "NA": missing, kept
}

TEST(TrafficCorruptInput, CsvConfigurationErrorsNameFileAndColumn) {
  TempDir dir("csv-config");
  const auto file = dir.write("pos.csv", std::string(kCsvHeader));
  CsvTrackFormat f = trrrj_positions_format();
  f.vertical_rate_column = "vertical_rate";
  try {
    read_csv_tracks(file, f);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "pos.csv")) << e.what();
    EXPECT_TRUE(contains(e.what(), "'vertical_rate'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "vert_speed")) << e.what();  // lists what there is
  }
  EXPECT_THROW(read_csv_tracks(dir.path() / "absent.csv", trrrj_positions_format()), std::runtime_error);
  EXPECT_THROW(read_sfo_swim(dir.path() / "absent"), std::runtime_error);
}

const char* kJsonRecords =
    R"([{"timestamp":1551313690000,"icao24":"4076f1","latitude":51.15,"longitude":-0.17,"groundspeed":67,"track":2,"vertical_rate":0,"callsign":"GTACN","altitude":25},
{"timestamp":1551313695000,"icao24":"4076f1","latitude":NaN,"longitude":-0.18,"groundspeed":82,"track":1,"vertical_rate":0,"callsign":"GTACN","altitude":25},
{"timestamp":1551313700000,"icao24":"4076f1","latitude":"nan","longitude":-0.18,"groundspeed":82,"track":1,"vertical_rate":0,"callsign":"GTACN","altitude":25},
{"timestamp":1551313705000,"icao24":"4076f1","longitude":-0.18,"groundspeed":82,"track":1,"vertical_rate":0,"callsign":"GTACN","altitude":25},
{"timestamp":1551313710000,"icao24":"4076f1","latitude":51.14,"longitude":-0.19,"groundspeed":90,"track":1,"vertical_rate":320,"callsign":"GTACN","altitude":75},
{"timestamp":1551313715000,"icao24":"4076f1","latitude":51.14,"longitude":-0.19,"groundsp)";

TEST(TrafficCorruptInput, JsonRecordsTruncatedAndNaN) {
  TempDir dir("json-records");
  const auto file = dir.write("records.json.gz", gzip(kJsonRecords));
  const ReadResult r = read_json_records(file, egkk_calibration_format());
  EXPECT_EQ(r.records, 6u);
  EXPECT_EQ(r.points, 2u);
  EXPECT_EQ(r.rejections.count(Reject::MalformedRecord), 2u);  // NaN literal, cut record
  EXPECT_EQ(r.rejections.count(Reject::NonFiniteValue), 1u);   // "nan" as a string
  EXPECT_EQ(r.rejections.count(Reject::MissingField), 1u);     // no latitude
  EXPECT_TRUE(any_message_contains(r.rejections, "record 1 (line 2): not valid JSON"));
  EXPECT_TRUE(any_message_contains(r.rejections, "record 5 (line 6): cut off"));
}

TEST(TrafficCorruptInput, CutGzipStreamKeepsTheRecordsBeforeTheCut) {
  // The real Gatwick file, its compressed bytes cut in half.
  const std::string real = std::string(TMA_SHARED_DATA_DIR) + "/egkk-calibration-2019-02-28/london_gatwick.json.gz";
  std::string bytes;
  {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(real.c_str(), "rb"), &std::fclose);
    ASSERT_TRUE(f);
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) bytes.append(buf, n);
  }
  TempDir dir("gzip-cut");
  const auto file = dir.write("cut.json.gz", bytes.substr(0, bytes.size() / 2));
  const FileText text = read_file_text(file);
  EXPECT_FALSE(text.damage.empty());
  const ReadResult r = read_json_records(file, egkk_calibration_format());
  EXPECT_GT(r.points, 500u);
  EXPECT_LT(r.points, 2256u);
  EXPECT_LE(r.records - r.points, 1u);  // only the record the cut runs through
  EXPECT_GE(r.rejections.count(Reject::MalformedRecord), 1u);
  EXPECT_TRUE(any_message_contains(r.rejections, "cut.json.gz"));
}

} // namespace
} // namespace tma::traffic
