// Runs the built skitter-sim binary, as a user would, and checks `response` against independent
// expectations: the shared reference solutions, the thesis recurrence written out here, and the
// input definitions from the spec.

#include <gtest/gtest.h>

#include "sim_runner.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using skitter::sim::testing::run_sim;
using skitter::sim::testing::RunResult;
using skitter::sim::testing::temp_path;

struct Row {
  double t, x, y;
  std::string t_text, x_text, y_text;
};

std::vector<Row> parse_csv(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r;
    std::istringstream fields(line);
    std::getline(fields, r.t_text, ',');
    std::getline(fields, r.x_text, ',');
    std::getline(fields, r.y_text, ',');
    r.t = std::strtod(r.t_text.c_str(), nullptr);
    r.x = std::strtod(r.x_text.c_str(), nullptr);
    r.y = std::strtod(r.y_text.c_str(), nullptr);
    rows.push_back(r);
  }
  return rows;
}

int significant_digits(const std::string& number) {
  int digits = 0;
  bool leading = true;
  for (const char c : number) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

TEST(ResponseCommand, HeaderAndOneRowPerStepFromZero) {
  struct Case {
    const char* dt;
    const char* duration;
    std::size_t rows;  // floor(D / T) + 1, worked by hand
  };
  const Case cases[] = {{"0.02", "4", 201},        {"0.1", "0.3", 4}, {"0.03", "1", 34},
                        {"0.0166666667", "1", 60}, {"0.25", "0", 1},  {"2", "1", 1}};
  for (const Case& c : cases) {
    SCOPED_TRACE(::testing::Message() << "dt " << c.dt << " duration " << c.duration);
    const RunResult r = run_sim(std::string("response --f 1 --zeta 0.5 --r 1 --dt ") + c.dt +
                                " --duration " + c.duration + " --input step");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::string header;
    const std::vector<Row> rows = parse_csv(r.out, &header);
    EXPECT_EQ(header, "t,x,y");
    ASSERT_EQ(rows.size(), c.rows);
    const double dt = std::strtod(c.dt, nullptr);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_NEAR(rows[i].t, static_cast<double>(i) * dt, 1e-9 * (1.0 + i * dt)) << i;
    }
    EXPECT_EQ(rows[0].y, rows[0].x);  // y0 = x0
  }
}

TEST(ResponseCommand, InputShapesAreAsSpecified) {
  const RunResult step =
      run_sim("response --f 2 --zeta 0.5 --r 1 --dt 0.01 --duration 2 --input step");
  ASSERT_EQ(step.exit_code, 0) << step.err;
  for (const Row& row : parse_csv(step.out, nullptr)) {
    EXPECT_EQ(row.x, row.t < 0.5 - 1e-9 ? 0.0 : 1.0) << row.t_text;
  }
  const RunResult ramp =
      run_sim("response --f 2 --zeta 0.5 --r 1 --dt 0.05 --duration 3 --input ramp-stop");
  ASSERT_EQ(ramp.exit_code, 0) << ramp.err;
  for (const Row& row : parse_csv(ramp.out, nullptr)) {
    EXPECT_NEAR(row.x, std::min(row.t, 2.0), 1e-9) << row.t_text;
  }
  const RunResult sine =
      run_sim("response --f 2 --zeta 0.5 --r 1 --dt 0.01 --duration 3 --input sine");
  ASSERT_EQ(sine.exit_code, 0) << sine.err;
  for (const Row& row : parse_csv(sine.out, nullptr)) {
    EXPECT_NEAR(row.x, std::sin(2.0 * std::numbers::pi * 0.7 * row.t), 1e-9) << row.t_text;
  }
}

TEST(ResponseCommand, PrintsAtLeastNineSignificantDigits) {
  const RunResult r =
      run_sim("response --f 1.3 --zeta 0.4 --r 1.7 --dt 0.01 --duration 3 --input sine");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = parse_csv(r.out, nullptr);
  ASSERT_GT(rows.size(), 100u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    for (const std::string* field : {&rows[i].x_text, &rows[i].y_text}) {
      const bool zero = std::strtod(field->c_str(), nullptr) == 0.0;
      EXPECT_TRUE(significant_digits(*field) >= 9 || zero) << "row " << i << ": " << *field;
    }
  }
}

TEST(ResponseCommand, RampStopMatchesSharedReferenceSolution) {
  // Same parameters as the shared CSVs; tolerance 2e-5 on y (float32 dynamics).
  struct Case {
    const char* file;
    const char* args;
  };
  const Case cases[] = {
      {"ramp-stop_f0.8_zeta1.4_r0_dt0.005.csv", "--f 0.8 --zeta 1.4 --r 0 --dt 0.005"},
      {"ramp-stop_f2_zeta0.3_r-0.5_dt0.01.csv", "--f 2 --zeta 0.3 --r -0.5 --dt 0.01"},
      {"ramp-stop_f3_zeta0.05_r1.5_dt0.02.csv", "--f 3 --zeta 0.05 --r 1.5 --dt 0.02"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const RunResult r = run_sim(std::string("response ") + c.args +
                                " --duration 4 --input ramp-stop --method exact");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Row> rows = parse_csv(r.out, nullptr);
    std::ifstream ref(std::string(SKITTER_SHARED_DIR) + "/testdata/dynamics/" + c.file);
    ASSERT_TRUE(ref.good());
    std::string line;
    std::getline(ref, line);
    std::size_t i = 0;
    while (std::getline(ref, line)) {
      double t, x, y, yd;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &y, &yd), 4);
      ASSERT_LT(i, rows.size());
      EXPECT_NEAR(rows[i].t, t, 1e-9);
      EXPECT_NEAR(rows[i].x, x, 1e-9);
      ASSERT_NEAR(rows[i].y, y, 2e-5) << "t = " << t;
      ++i;
    }
    EXPECT_EQ(i, rows.size());
  }
}

TEST(ResponseCommand, SeedMethodIsTheThesisRecurrence) {
  const RunResult r =
      run_sim("response --f 1 --zeta 0.15 --r 2 --dt 0.02 --duration 4 --input step --method seed");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = parse_csv(r.out, nullptr);
  ASSERT_EQ(rows.size(), 201u);
  // The thesis's UpdateValues in double, with its k's.
  const double pi = std::numbers::pi, f = 1.0, z = 0.15, rr = 2.0, T = 0.02;
  const double k1 = z / (pi * f), k2 = 1 / ((2 * pi * f) * (2 * pi * f)),
               k3 = rr * z / (2 * pi * f);
  double xp = 0, y = 0, yd = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double x = i * T < 0.5 - 1e-9 ? 0.0 : 1.0;
    const double xd = (x - xp) / T;
    xp = x;
    y = y + T * yd;
    yd = yd + T * (x + k3 * xd - y - k1 * yd) / k2;
    ASSERT_NEAR(rows[i].y, y, 2e-5) << "row " << i;
  }
}

// A small well-formedness check: every element closes in order, attributes are quoted.
bool well_formed_xml(const std::string& doc, std::string* why) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while ((i = doc.find('<', i)) != std::string::npos) {
    const std::size_t end = doc.find('>', i);
    if (end == std::string::npos) return *why = "unterminated tag", false;
    const std::string tag = doc.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return *why = "empty tag", false;
    if (tag[0] == '?' || tag[0] == '!') continue;
    std::size_t quotes = 0;
    for (const char c : tag) quotes += c == '"';
    if (quotes % 2 != 0) return *why = "unbalanced quotes in <" + tag + ">", false;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return *why = "unexpected </" + name + ">", false;
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) return *why = "<" + open.back() + "> never closed", false;
  return true;
}

TEST(ResponseCommand, SvgIsWellFormedWithLabelledAxesAndBothCurves) {
  const std::string svg_path = temp_path("plot.svg");
  const RunResult r =
      run_sim("response --f 1 --zeta 0.15 --r 2 --dt 0.01 --duration 4 --input step --svg '" +
              svg_path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(parse_csv(r.out, nullptr).size(), 401u);  // the CSV is still printed
  std::ifstream in(svg_path);
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  std::filesystem::remove(svg_path);
  std::string why;
  EXPECT_TRUE(well_formed_xml(svg, &why)) << why;
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find(">time t (s)</text>"), std::string::npos);  // x axis label
  EXPECT_NE(svg.find("class=\"y-label\""), std::string::npos);   // y axis label
  EXPECT_NE(svg.find(">input x</text>"), std::string::npos);
  EXPECT_NE(svg.find(">output y</text>"), std::string::npos);
  std::size_t polylines = 0;
  for (std::size_t at = 0; (at = svg.find("<polyline", at)) != std::string::npos; ++at) ++polylines;
  EXPECT_EQ(polylines, 2u);
}

TEST(ResponseCommand, BadArgumentsFailWithOneClearLineAndNoCsv) {
  const std::string good = " --zeta 0.5 --r 1 --dt 0.01 --duration 1";
  struct Case {
    std::string args;
    const char* mentions;  // the stderr line names what was wrong
  };
  const Case cases[] = {
      {"response --f 1" + good + " --input square", "square"},
      {"response --f 1 --zeta 0.5 --r 1 --dt 0 --duration 1 --input step", "--dt"},
      {"response --f 1 --zeta 0.5 --r 1 --dt -0.1 --duration 1 --input step", "--dt"},
      {"response --f -1" + good + " --input step", "--f"},
      {"response --f 0" + good + " --input step", "--f"},
      {"response --f nan" + good + " --input step", "--f"},
      {"response --f inf" + good + " --input step", "--f"},
      {"response --f 1 --zeta -0.5 --r 1 --dt 0.01 --duration 1 --input step", "--zeta"},
      {"response --f 1 --zeta 0.5 --r nan --dt 0.01 --duration 1 --input step", "--r"},
      {"response --f 1 --zeta 0.5 --r 1 --dt 0.01 --duration -1 --input step", "--duration"},
      {"response --f 1 --zeta 0.5 --r 1 --dt 1e-9 --duration 100 --input step", "--dt"},
      {"response --f 1" + good + " --input step --method rk4", "rk4"},
      {"response --f 1" + good + " --input step --bogus 1", "--bogus"},
      {"response --f 1" + good + " --input", "--input"},
      {"response" + good + " --input step", "--f"},
      {"response --f 1 --r 1 --dt 0.01 --duration 1 --input step", "--zeta"},
      {"response --f 1 --zeta 0.5 --dt 0.01 --duration 1 --input step", "--r"},
      {"response --f 1 --zeta 0.5 --r 1 --duration 1 --input step", "--dt"},
      {"response --f 1 --zeta 0.5 --r 1 --dt 0.01 --input step", "--duration"},
      {"response --f 1" + good, "--input"},
      {"response --f 1" + good + " --input step --svg /nonexistent-dir/plot.svg",
       "cannot write /nonexistent-dir/plot.svg"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const RunResult r = run_sim(c.args);
    EXPECT_GT(r.exit_code, 0);
    EXPECT_LT(r.exit_code, 128);
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
    EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
  }
}

}  // namespace
