// tma-wind's sample lists (CSV or points x times) and its sampler: the CSV it writes is one
// row per realisation and sample, reproducible, evolving as a rollout's field does.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "core/philox.hpp"
#include "core/wind_disturbance.hpp"
#include "core/wind_field.hpp"
#include "sample_points.hpp"
#include "wind_sampler.hpp"

namespace tma {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(WindSamples, CsvColumnsByNameAndTimesAsSteps) {
  const std::string path = write_temp("wind_samples_ok.csv", "# a comment\nt_s,x_m,y_m,z_m\n0,1,2,3\n\n20,-5,6,700\n");
  const auto s = wind_tool::read_sample_csv(path, 10.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].at.x_m, -5.0f);
  EXPECT_EQ(s[1].at.z_m, 700.0f);
  EXPECT_EQ(s[1].step, 2);
}

TEST(WindSamples, BadLinesNameFileAndLine) {
  auto error_of = [](const std::string& text) {
    try {
      wind_tool::read_sample_csv(write_temp("wind_samples_bad.csv", text), 10.0);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("x_m,y_m,z_m,t_s\n0,0,0,15\n").find("wind_samples_bad.csv:2: t_s = 15 is not a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("x_m,y_m,z_m,t_s\n0,zero,0,0\n").find(":2: y_m 'zero' is not a number"), std::string::npos);
  EXPECT_NE(error_of("x_m,y_m,height,t_s\n").find(":1: header column 'height'"), std::string::npos);
  EXPECT_NE(error_of("x_m,y_m,z_m,t_s\n1,2,3\n").find(":2: 3 fields"), std::string::npos);
  EXPECT_NE(error_of("x_m,y_m,z_m,t_s\n").find("no samples"), std::string::npos);
}

TEST(WindSamples, PointsCrossTimes) {
  const auto s = wind_tool::cross_samples({wind_tool::parse_point("1,2,3"), wind_tool::parse_point("-4,5e3,6")},
                                          {0.0, 30.0}, 10.0);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[3].at.y_m, 5000.0f);
  EXPECT_EQ(s[3].step, 3);
  EXPECT_THROW(wind_tool::parse_point("1,2"), std::invalid_argument);
}

TEST(WindSampler, WritesEveryRealisationAndSampleAsTheRolloutFieldEvolves) {
  WindSettings ws;
  ws.correlation.time_scale_s = 30.0f;
  ws.correlation.beta_per_m = 1e-4f;
  const WindField f(ws, ModelSettings{});
  const WindModel m = f.view();
  // Out of time order on purpose: the sampler must still step the field forwards.
  const auto samples = wind_tool::cross_samples({wind_tool::parse_point("1000,-2000,3000")}, {20.0, 0.0}, 10.0);
  std::ostringstream csv;
  const auto stats = wind_tool::sample_wind(m, samples, 3, 5, csv);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "realisation,sample,t_s,x_m,y_m,z_m,u_mps,v_mps");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 6);
  // Realisation 2 at t = 20 s is W(2) of stream (seed 5, particle 2), as in a rollout.
  RngStream rng(5, RngPurpose::Disturbance, 0, 0, 2, 0);
  WindState st;
  wind_begin(m, rng, st);
  wind_advance(m, rng, st);
  wind_advance(m, rng, st);
  const Wind w = wind_at(m, st, 1000.0f, -2000.0f, 3000.0f, 20.0f);
  std::ostringstream expect;
  expect << "2,0,20,1000,-2000,3000," << w.u_mps << "," << w.v_mps;
  EXPECT_NE(csv.str().find(expect.str()), std::string::npos) << csv.str();
  // At a node the model's sd is sigma(z); between nearly independent nodes (beta 1e-4 per m
  // over 60 km) interpolation averages them and the sd drops well below sigma(3 km) = 2.6.
  EXPECT_NEAR(wind_tool::model_sd_mps(ws, m, WindPosition{30000.0f, -30000.0f, 10000.0f}), 4.0, 1e-6);
  EXPECT_LT(wind_tool::model_sd_mps(ws, m, samples[0].at), 2.0);
}

}  // namespace
}  // namespace tma
