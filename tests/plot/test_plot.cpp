// tma-plot: the run readers, the pictures (files, size, role colours where the tracks are)
// and the errors for missing or malformed files. A small hand-made run, no simulation.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "adapters/output/sim_report.hpp"
#include "adapters/output/sim_report_reader.hpp"
#include "canvas.hpp"
#include "core/angles.hpp"
#include "core/flow_field.hpp"
#include "plan_view.hpp"
#include "plot_input.hpp"
#include "plot_run.hpp"
#include "profile_view.hpp"
#include "streamlines.hpp"

namespace fs = std::filesystem;
using namespace tma;

namespace {

/// An arrival from the north-east towards the runway and a departure to the north-west,
/// 13 rows each at 10 s.
SimResult hand_made_run() {
  SimResult r;
  AircraftResult arr;
  arr.id = "ARR1";
  arr.type = "A320";
  arr.role = Role::Arrival;
  arr.outcome = Outcome::Landed;
  arr.finish_step = 12;
  arr.fuel_kg = 80.5;
  arr.time_in_tma_s = 120;
  AircraftResult dep = arr;
  dep.id = "DEP1";
  dep.role = Role::Departure;
  dep.outcome = Outcome::Exited;
  dep.min_separation_m = 9000;
  dep.final_bearing_error_deg = 2.5;
  r.aircraft = {arr, dep};
  for (int k = 0; k <= 12; ++k) {
    const real f = static_cast<real>(k) / 12.0f;
    TrajectoryRow a{k, 10.0 * k, "ARR1", {}, {0.2f, 0.1f, -0.05f}, false};
    a.state = {25000.0f - 14000.0f * f, 9000.0f - 8500.0f * f, 1500.0f - 900.0f * f, 128.0f - 40.0f * f, 2.8f, 60000.0f};
    TrajectoryRow d{k, 10.0 * k, "DEP1", {}, {0.9f, 0.0f, 0.1f}, k == 6};
    d.state = {-1500.0f - 18000.0f * f, 14000.0f * f, 400.0f + 5000.0f * f, 95.0f + 60.0f * f, 2.5f, 70000.0f};
    r.trajectory.push_back(a);
    r.trajectory.push_back(d);
  }
  r.steps_run = 13;
  r.landed = 1;
  r.exited = 1;
  r.total_fuel_kg = 161;
  return r;
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tma_plot_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = (dir_ / "plot_test.yaml").string();
    std::ofstream(scenario_) << "name: plot-test\n"
                             << "airport: " << TMA_SOURCE_DIR << "/config/airports/report_tma.yaml\n"
                             << "wind: {kind: none}\n"
                             << "aircraft:\n"
                             << "  - {id: ARR1, role: arrival, entry_bearing_deg: 70}\n"
                             << "  - {id: DEP1, role: departure, desired_bearing_deg: 310}\n";
    output::RunInfo info;
    info.scenario = "plot-test";
    info.airport = "report-tma";
    info.solver = "default";
    info.backend = "cpu";
    info.particles = 64;
    info.iterations = 4;
    info.dt_s = 10;
    output::write_results_json((dir_ / "results.json").string(), info, hand_made_run());
    output::write_trajectory_csv(csv(), hand_made_run());
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string csv() const { return (dir_ / "trajectory.csv").string(); }
  plot::PlotOptions options() const {
    plot::PlotOptions o;
    o.input.scenario = scenario_;
    o.input.run_dir = dir_.string();
    o.out_dir = (dir_ / "pictures").string();
    o.plan_width_px = 1000;
    o.plan_height_px = 760;
    o.profile_width_px = 900;
    o.profile_height_px = 640;
    return o;
  }
  /// Replaces line `n` (1-based) of trajectory.csv.
  void replace_csv_line(int n, const std::string& text) const {
    std::ifstream in(csv());
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    lines.at(static_cast<std::size_t>(n - 1)) = text;
    std::ofstream out(csv());
    for (const std::string& l : lines) out << l << "\n";
  }
  /// Runs tma-plot's run; returns its exit code and keeps stderr.
  int run(const plot::PlotOptions& o) {
    std::ostringstream out;
    err_.str("");
    return plot::run_plot(o, out, err_);
  }

  fs::path dir_;
  std::string scenario_;
  std::ostringstream err_;
};

struct PngDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Png = std::unique_ptr<cairo_surface_t, PngDeleter>;

Png load_png(const fs::path& p) {
  Png png(cairo_image_surface_create_from_png(p.string().c_str()));
  EXPECT_EQ(cairo_surface_status(png.get()), CAIRO_STATUS_SUCCESS) << p;
  return png;
}

/// Whether a pixel within `radius` of (x, y) has colour `c` (each channel within 10 of 255).
bool colour_near(cairo_surface_t* png, plot::Point at, plot::Rgb c, int radius = 3) {
  cairo_surface_flush(png);
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  const int w = cairo_image_surface_get_width(png), h = cairo_image_surface_get_height(png);
  const int cx = static_cast<int>(std::lround(at.x)), cy = static_cast<int>(std::lround(at.y));
  for (int y = std::max(0, cy - radius); y <= std::min(h - 1, cy + radius); ++y) {
    for (int x = std::max(0, cx - radius); x <= std::min(w - 1, cx + radius); ++x) {
      std::uint32_t px;
      std::memcpy(&px, data + y * stride + 4 * x, 4);  // ARGB32, native endian, opaque here
      const double r = ((px >> 16) & 0xFF) / 255.0, g = ((px >> 8) & 0xFF) / 255.0, b = (px & 0xFF) / 255.0;
      if (std::fabs(r - c.r) < 10 / 255.0 && std::fabs(g - c.g) < 10 / 255.0 && std::fabs(b - c.b) < 10 / 255.0) {
        return true;
      }
    }
  }
  return false;
}

/// Halfway between rows 4 and 5 of a track (away from its label, its entry and its end).
TrajectoryRow between_rows(const plot::Track& t) {
  TrajectoryRow m = t.rows[4];
  const TrajectoryRow& b = t.rows[5];
  m.time_s = 0.5 * (m.time_s + b.time_s);
  m.state.x_m = 0.5f * (m.state.x_m + b.state.x_m);
  m.state.y_m = 0.5f * (m.state.y_m + b.state.y_m);
  m.state.z_m = 0.5f * (m.state.z_m + b.state.z_m);
  m.state.tas_mps = 0.5f * (m.state.tas_mps + b.state.tas_mps);
  return m;
}

}  // namespace

TEST_F(PlotTest, ReadsBackWhatTheWriterWrote) {
  const std::vector<TrajectoryRow> rows = output::read_trajectory_csv(csv());
  const SimResult written = hand_made_run();
  ASSERT_EQ(rows.size(), written.trajectory.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TrajectoryRow& a = rows[i];
    const TrajectoryRow& b = written.trajectory[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.step, b.step);
    EXPECT_NEAR(a.time_s, b.time_s, 0.05);
    EXPECT_NEAR(a.state.x_m, b.state.x_m, 0.05);
    EXPECT_NEAR(a.state.z_m, b.state.z_m, 0.05);
    EXPECT_NEAR(a.state.tas_mps, b.state.tas_mps, 0.005);
    EXPECT_NEAR(wrap_pi(a.state.chi_rad - b.state.chi_rad), 0.0f, 1e-3f);
    EXPECT_NEAR(a.control.climb_rad, b.control.climb_rad, 1e-3f);
    EXPECT_EQ(a.infeasible_plan, b.infeasible_plan);
  }
  const output::RunResults r = output::read_results_json((dir_ / "results.json").string());
  EXPECT_EQ(r.info.scenario, "plot-test");
  EXPECT_EQ(r.info.particles, 64);
  ASSERT_EQ(r.result.aircraft.size(), 2u);
  EXPECT_EQ(r.result.aircraft[1].role, Role::Departure);
  EXPECT_EQ(r.result.aircraft[1].outcome, Outcome::Exited);
  EXPECT_TRUE(std::isinf(r.result.aircraft[0].min_separation_m));  // written as null
  EXPECT_DOUBLE_EQ(r.result.aircraft[1].min_separation_m, 9000);
  EXPECT_DOUBLE_EQ(r.result.aircraft[1].final_bearing_error_deg, 2.5);
}

TEST_F(PlotTest, WritesFourPicturesOfTheRequestedSize) {
  const plot::PlotOptions o = options();
  ASSERT_EQ(run(o), 0) << err_.str();
  const fs::path out(o.out_dir);
  for (const char* name : {"plan.svg", "profile.svg"}) {
    std::ifstream svg(out / name);
    std::stringstream text;
    text << svg.rdbuf();
    EXPECT_NE(text.str().find("<svg"), std::string::npos) << name;
    EXPECT_NE(text.str().find("width=\""), std::string::npos) << name;
  }
  const Png plan = load_png(out / "plan.png");
  EXPECT_EQ(cairo_image_surface_get_width(plan.get()), 1000);
  EXPECT_EQ(cairo_image_surface_get_height(plan.get()), 760);
  const Png profile = load_png(out / "profile.png");
  EXPECT_EQ(cairo_image_surface_get_width(profile.get()), 900);
  EXPECT_EQ(cairo_image_surface_get_height(profile.get()), 640);
}

TEST_F(PlotTest, TracksAreDrawnWhereTheyFlewInTheirRolesColours) {
  const plot::PlotOptions o = options();
  ASSERT_EQ(run(o), 0) << err_.str();
  const plot::PlotInput in = plot::load_plot_input(o.input);
  ASSERT_EQ(in.tracks.size(), 2u);
  const plot::Track& arr = in.tracks[0];
  const plot::Track& dep = in.tracks[1];
  ASSERT_EQ(arr.role, Role::Arrival);
  ASSERT_EQ(dep.role, Role::Departure);

  const Png plan = load_png(fs::path(o.out_dir) / "plan.png");
  const plot::PlanLayout pl = plot::plan_layout(in, o.plan_width_px, o.plan_height_px);
  const TrajectoryRow am = between_rows(arr), dm = between_rows(dep);
  const plot::Point a = pl.to_px(am.state.x_m, am.state.y_m), d = pl.to_px(dm.state.x_m, dm.state.y_m);
  EXPECT_TRUE(colour_near(plan.get(), a, plot::colour::kArrival));
  EXPECT_FALSE(colour_near(plan.get(), a, plot::colour::kDeparture));
  EXPECT_TRUE(colour_near(plan.get(), d, plot::colour::kDeparture));
  EXPECT_FALSE(colour_near(plan.get(), d, plot::colour::kArrival));
  // Nothing of either colour where no aircraft flew (south-east, inside the TMA).
  EXPECT_FALSE(colour_near(plan.get(), pl.to_px(12000, -15000), plot::colour::kArrival, 6));
  EXPECT_FALSE(colour_near(plan.get(), pl.to_px(12000, -15000), plot::colour::kDeparture, 6));

  const Png profile = load_png(fs::path(o.out_dir) / "profile.png");
  const plot::ProfileLayout fl = plot::profile_layout(in, o.profile_width_px, o.profile_height_px);
  EXPECT_TRUE(colour_near(profile.get(), fl.height_point(am.time_s, am.state.z_m), plot::colour::kArrival));
  EXPECT_TRUE(colour_near(profile.get(), fl.height_point(dm.time_s, dm.state.z_m), plot::colour::kDeparture));
  EXPECT_TRUE(colour_near(profile.get(), fl.speed_point(am.time_s, am.state.tas_mps), plot::colour::kArrival));
  EXPECT_TRUE(colour_near(profile.get(), fl.speed_point(dm.time_s, dm.state.tas_mps), plot::colour::kDeparture));
  EXPECT_FALSE(colour_near(profile.get(), fl.height_point(am.time_s, am.state.z_m), plot::colour::kDeparture));
}

TEST_F(PlotTest, AMalformedCsvNamesTheFileAndLine) {
  // Line 1 is the header; the rows alternate ARR1, DEP1, so line 4 is ARR1's second.
  replace_csv_line(4, "1,10.0,ARR1,23833.3,8291.7,1425.0,zz,250.0,60000.0,0.200,0.10,-0.05,0");
  try {
    output::read_trajectory_csv(csv());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(csv()), std::string::npos) << m;
    EXPECT_NE(m.find("line 4"), std::string::npos) << m;
    EXPECT_NE(m.find("tas_mps"), std::string::npos) << m;
  }
  EXPECT_NE(run(options()), 0);
  EXPECT_NE(err_.str().find("trajectory.csv"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("line 4"), std::string::npos) << err_.str();
  EXPECT_FALSE(fs::exists(fs::path(options().out_dir) / "plan.png"));
}

TEST_F(PlotTest, AShortRowOrTimeGoingBackNamesTheLine) {
  replace_csv_line(6, "2,20.0,ARR1,21000.0");
  EXPECT_NE(run(options()), 0);
  EXPECT_NE(err_.str().find("line 6"), std::string::npos) << err_.str();
  SetUp();
  replace_csv_line(6, "2,5.0,ARR1,21000.0,6000.0,1000.0,110.0,240.0,60000.0,0.2,0.0,0.0,0");
  EXPECT_NE(run(options()), 0);
  EXPECT_NE(err_.str().find("line 6"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("ARR1"), std::string::npos) << err_.str();
}

TEST_F(PlotTest, MissingOrMalformedResultsNameTheFile) {
  fs::remove(dir_ / "results.json");
  EXPECT_NE(run(options()), 0);
  EXPECT_NE(err_.str().find("results.json"), std::string::npos) << err_.str();
  std::ofstream(dir_ / "results.json") << "{\n  \"scenario\": \"plot-test\",\n  \"airport\": \n}\n";
  EXPECT_NE(run(options()), 0);
  EXPECT_NE(err_.str().find("results.json"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("line 4"), std::string::npos) << err_.str();
}

TEST_F(PlotTest, AnAircraftMissingFromTheResultsIsAnError) {
  replace_csv_line(6, "2,20.0,XYZ9,21000.0,6000.0,1000.0,110.0,240.0,60000.0,0.2,0.0,0.0,0");
  EXPECT_NE(run(options()), 0);
  EXPECT_NE(err_.str().find("XYZ9"), std::string::npos) << err_.str();
}

TEST_F(PlotTest, ConfigsOtherThanTheRunsAreNamedInAWarning) {
  plot::PlotInputPaths paths = options().input;
  EXPECT_TRUE(plot::load_plot_input(paths).warnings.empty());
  paths.solver = std::string(TMA_SOURCE_DIR) + "/config/solver/test.yaml";  // the run used the defaults
  const std::vector<std::string> w = plot::load_plot_input(paths).warnings;
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("'default'"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("'test'"), std::string::npos) << w[0];
}

TEST(PlotStreamlines, FollowTheCoresFlowFieldToTheThreshold) {
  const RunwayFrame f = make_runway_frame(1500.0f, 0.0f, kPi);  // the report's runway 27
  const real r_max = 15000.0f, tma = 30000.0f;
  const plot::StreamlineSettings s;
  FlowFieldSettings circles;
  circles.max_radius_m = r_max;
  const plot::Streamlines result = plot::flow_streamlines(f, circles, tma, s);
  const auto& lines = result.lines;
  EXPECT_TRUE(result.non_finite.empty());
  EXPECT_EQ(lines.size(), 36u);  // every seed reaches the runway with the bounded field
  for (const auto& line : lines) {
    EXPECT_NEAR(line.back().x, 1500.0, 1e-6);
    EXPECT_NEAR(line.back().y, 0.0, 1e-6);
    // Each step's direction is the field's heading halfway along it (outside the last km,
    // where the circles through the threshold bend fast on a 200 m step).
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {
      const double mx = 0.5 * (line[i - 1].x + line[i].x), my = 0.5 * (line[i - 1].y + line[i].y);
      if (std::hypot(mx - 1500.0, my) < 1000.0) continue;
      const double field = flow_heading(f, r_max, static_cast<real>(mx), static_cast<real>(my));
      const double step = std::atan2(line[i].y - line[i - 1].y, line[i].x - line[i - 1].x);
      ASSERT_NEAR(wrap_pi(static_cast<real>(step - field)), 0.0f, 0.02f) << "at " << mx << ", " << my;
    }
  }
  // The seed due east (bearing 090) is on the approach axis: a straight line along it.
  const auto& east = lines[9];
  for (const plot::Point& p : east) EXPECT_NEAR(p.y, 0.0, 1.0);
}

TEST(PlotStreamlines, DrawTheInterceptGuidanceWhenTheProfileFliesIt) {
  const RunwayFrame f = make_runway_frame(1500.0f, 0.0f, kPi);
  FlowFieldSettings intercept;
  intercept.kind = FlowKind::Intercept;
  const plot::Streamlines result = plot::flow_streamlines(f, intercept, 30000.0f, plot::StreamlineSettings{});
  EXPECT_TRUE(result.non_finite.empty());
  EXPECT_EQ(result.lines.size(), 36u);
  for (const auto& line : result.lines) {
    EXPECT_NEAR(line.back().x, 1500.0, 1e-6);
    EXPECT_NEAR(line.back().y, 0.0, 1e-6);
    // Each line ends on the final approach: its last kilometres along the axis, east of
    // the threshold (the circles arrive from the side instead).
    const plot::Point& before = line[line.size() - 6];
    EXPECT_GT(before.x, 1500.0 + 500.0);
    EXPECT_LT(std::fabs(before.y), 150.0);
  }
}
