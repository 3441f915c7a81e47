// Tests of validation/reference_series.h: the CSV reader (provenance, header, errors naming
// file and line), linear interpolation and the mean relative error over time.
#include "validation/reference_series.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;
using namespace breach::validation;

namespace {

using breach::testing::TempDir;

// The message of the std::runtime_error that read_series_csv(path) throws ("" if none).
std::string read_error(const std::string& path) {
  try {
    read_series_csv(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

Series make(std::vector<double> t, std::vector<double> v) {
  Series s;
  s.t = std::move(t);
  s.v = std::move(v);
  s.t_name = "time_s";
  s.v_name = "x_m";
  return s;
}

}  // namespace

TEST(ReferenceSeries, ReadsProvenanceHeaderAndRows) {
  TempDir tmp;
  const std::string p = tmp.write("front.csv",
                                  "# Source: somebody (2024), digitised\n"
                                  "# Units: time_s in s; xmax_m in m\n"
                                  "time_s,xmax_m,extra_col\n"
                                  "0.0,1.0,7\n"
                                  "\n"
                                  "0.5, 1.25 ,8\r\n"
                                  "1e0,2\n");
  const Series s = read_series_csv(p);
  EXPECT_EQ(s.t_name, "time_s");
  EXPECT_EQ(s.v_name, "xmax_m");
  ASSERT_EQ(s.provenance.size(), 2u);
  EXPECT_EQ(s.provenance[0], "# Source: somebody (2024), digitised");
  EXPECT_EQ(s.provenance[1], "# Units: time_s in s; xmax_m in m");
  EXPECT_EQ(s.t, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(s.v, (std::vector<double>{1.0, 1.25, 2.0}));
}

TEST(ReferenceSeries, MissingFileNamesTheFile) {
  TempDir tmp;
  const std::string p = tmp.write("present.csv", "") + ".absent";
  const std::string e = read_error(p);
  EXPECT_TRUE(contains(e, p)) << e;
  EXPECT_TRUE(contains(e, "cannot open")) << e;
}

TEST(ReferenceSeries, NoHeaderIsAnError) {
  TempDir tmp;
  {
    const std::string p = tmp.write("only_comments.csv", "# just a comment\n# another\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":2:")) << e;
    EXPECT_TRUE(contains(e, "no header")) << e;
  }
  {
    const std::string p = tmp.write("numeric_first.csv", "# provenance\n0.0,1.0\n0.1,1.1\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":2:")) << e;
    EXPECT_TRUE(contains(e, "no header")) << e;
  }
  {
    const std::string p = tmp.write("one_column.csv", "time_s\n0.0\n0.1\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":1:")) << e;
    EXPECT_TRUE(contains(e, "no header")) << e;
  }
  {
    const std::string p = tmp.write("empty.csv", "");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ": empty file")) << e;
    EXPECT_TRUE(contains(e, "no header")) << e;
  }
}

TEST(ReferenceSeries, NonNumericCellNamesLineAndColumn) {
  TempDir tmp;
  {
    const std::string p = tmp.write("bad_value.csv", "# prov\ntime_s,xmax_m\n0.0,1.0\n0.1,abc\n0.2,1.2\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":4:")) << e;
    EXPECT_TRUE(contains(e, "non-numeric cell 'abc'")) << e;
    EXPECT_TRUE(contains(e, "xmax_m")) << e;
  }
  {
    const std::string p = tmp.write("bad_time.csv", "time_s,xmax_m\n0.0,1.0\n0.1x,1.1\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":3:")) << e;
    EXPECT_TRUE(contains(e, "non-numeric cell '0.1x'")) << e;
    EXPECT_TRUE(contains(e, "time_s")) << e;
  }
  {
    const std::string p = tmp.write("empty_cell.csv", "time_s,xmax_m\n0.0,1.0\n0.1,\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":3:")) << e;
    EXPECT_TRUE(contains(e, "non-numeric cell ''")) << e;
  }
  {
    const std::string p = tmp.write("nan.csv", "time_s,xmax_m\n0.0,1.0\n0.1,nan\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":3:")) << e;
  }
  {
    const std::string p = tmp.write("one_cell.csv", "time_s,xmax_m\n0.0,1.0\n0.1\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":3:")) << e;
    EXPECT_TRUE(contains(e, "at least 2 cells")) << e;
  }
}

TEST(ReferenceSeries, FewerThanTwoRowsIsAnError) {
  TempDir tmp;
  for (const char* body : {"time_s,xmax_m\n", "time_s,xmax_m\n0.0,1.0\n"}) {
    const std::string p = tmp.write("short.csv", std::string("# prov\n") + body);
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":")) << e;
    EXPECT_TRUE(contains(e, "need at least 2")) << e;
  }
}

TEST(ReferenceSeries, NonIncreasingTimeIsAnError) {
  TempDir tmp;
  {
    const std::string p = tmp.write("repeat.csv", "time_s,xmax_m\n0.0,1.0\n0.1,1.1\n0.1,1.2\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":4:")) << e;
    EXPECT_TRUE(contains(e, "time does not increase")) << e;
  }
  {
    const std::string p = tmp.write("decrease.csv", "time_s,xmax_m\n0.0,1.0\n0.2,1.1\n0.1,1.2\n");
    const std::string e = read_error(p);
    EXPECT_TRUE(contains(e, p + ":4:")) << e;
  }
}

TEST(ReferenceSeries, InterpolatesLinearlyAndThrowsOutsideTheRange) {
  const Series s = make({0.0, 1.0, 3.0}, {1.0, 3.0, -1.0});
  EXPECT_DOUBLE_EQ(interpolate(s, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(interpolate(s, 0.25), 1.5);
  EXPECT_DOUBLE_EQ(interpolate(s, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(interpolate(s, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(interpolate(s, 2.5), 0.0);
  EXPECT_DOUBLE_EQ(interpolate(s, 3.0), -1.0);
  EXPECT_THROW(interpolate(s, -1e-12), std::out_of_range);
  EXPECT_THROW(interpolate(s, 3.0 + 1e-12), std::out_of_range);
  EXPECT_THROW(interpolate(s, std::nan("")), std::out_of_range);
  EXPECT_THROW(interpolate(Series{}, 0.0), std::invalid_argument);
}

TEST(ReferenceSeries, CompareScaledSeriesGivesTheScale) {
  const Series measured = make({0.1, 0.2, 0.3, 0.4}, {1.0, 2.0, 4.0, 3.0});
  // simulated = 1.1 x measured at the same times: every relative error is 0.1.
  Series sim = measured;
  for (double& v : sim.v) v *= 1.1;
  const Comparison c = compare(sim, measured);
  EXPECT_EQ(c.n_points, 4);
  EXPECT_NEAR(c.mean_relative_error, 0.1, 1e-15);
  EXPECT_NEAR(c.max_relative_error, 0.1, 1e-15);

  // With factors that are exact in binary (1.5 on dyadic values), the answer is exact.
  const Series m2 = make({0.0, 0.5, 1.0}, {0.25, -2.0, 8.0});
  Series s2 = m2;
  for (double& v : s2.v) v *= 1.5;
  const Comparison c2 = compare(s2, m2);
  EXPECT_EQ(c2.n_points, 3);
  EXPECT_EQ(c2.mean_relative_error, 0.5);
  EXPECT_EQ(c2.max_relative_error, 0.5);
}

TEST(ReferenceSeries, CompareInterpolatesAndSkipsPointsOutsideTheSimulation) {
  // sim(t) = 2 + t on [0, 2], sampled coarsely; measured points at 0.5, 1.5 inside and
  // -0.5, 2.5 outside (skipped).
  const Series sim = make({0.0, 1.0, 2.0}, {2.0, 3.0, 4.0});
  const Series meas = make({-0.5, 0.5, 1.5, 2.5}, {9.0, 2.0, 4.0, 9.0});
  // At 0.5: |2.5 - 2| / 2 = 0.25; at 1.5: |3.5 - 4| / 4 = 0.125.
  const Comparison c = compare(sim, meas);
  EXPECT_EQ(c.n_points, 2);
  EXPECT_DOUBLE_EQ(c.mean_relative_error, 0.1875);
  EXPECT_DOUBLE_EQ(c.max_relative_error, 0.25);
}

TEST(ReferenceSeries, CompareErrors) {
  const Series sim = make({0.0, 1.0}, {1.0, 2.0});
  EXPECT_THROW(compare(sim, make({2.0, 3.0}, {1.0, 1.0})), std::runtime_error);  // no overlap
  try {
    compare(sim, make({0.5, 0.75}, {0.0, 1.0}));
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "zero")) << e.what();
  }
}

TEST(ReferenceSeries, ReadsTheKoshizukaOkaFrontData) {
  const std::string p = BREACH_SOURCE_DIR "/validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv";
  const Series s = read_series_csv(p);
  EXPECT_EQ(s.t_name, "time_s");
  EXPECT_EQ(s.v_name, "xmax_m");
  ASSERT_EQ(s.t.size(), 15u);
  ASSERT_EQ(s.v.size(), 15u);
  EXPECT_EQ(s.t.front(), 0.092031603);
  EXPECT_EQ(s.v.front(), 1.128);
  EXPECT_EQ(s.t.back(), 0.751331828);
  EXPECT_EQ(s.v.back(), 4.132);
  ASSERT_EQ(s.provenance.size(), 2u);
  EXPECT_TRUE(contains(s.provenance[0], "# Source: Koshizuka & Oka (1996)")) << s.provenance[0];
  EXPECT_TRUE(contains(s.provenance[1], "# Units:")) << s.provenance[1];

  const Series pysph =
      read_series_csv(BREACH_SOURCE_DIR "/validation/data/KoshizukaOka1996_front_dimensionless_via_PySPH.csv");
  EXPECT_EQ(pysph.t_name, "T");
  EXPECT_EQ(pysph.v_name, "Z");
  EXPECT_EQ(pysph.t.size(), 9u);
  EXPECT_EQ(pysph.provenance.size(), 2u);
}

// The three series of validation/data/README.md's second table (session 36): Koshizuka & Oka's
// MPS computation and Martin & Moyce's two measured fronts, all dimensionless, each with its
// source and its units in two provenance lines.
TEST(ReferenceSeries, ReadsTheContextSeriesOfTheKoshizukaOkaFront) {
  const struct {
    const char* file;
    size_t points;
    double t_last, v_last;
    const char* source;
  } files[] = {
      {"KoshizukaOka1996_MPS_front_dimensionless_via_PySPH.csv", 18, 2.943, 3.997, "MPS computation"},
      {"MartinMoyce1952_front_n2_2_a1p125in_via_PySPH.csv", 10, 5.316, 6.717, "a = 1.125 in"},
      {"MartinMoyce1952_front_n2_2_a2p25in_via_PySPH.csv", 15, 9.237, 13.970, "a = 2.25 in"},
  };
  for (const auto& f : files) {
    SCOPED_TRACE(f.file);
    const Series s = read_series_csv(std::string(BREACH_SOURCE_DIR "/validation/data/") + f.file);
    EXPECT_EQ(s.t_name, "T");
    EXPECT_EQ(s.v_name, "Z");
    ASSERT_EQ(s.t.size(), f.points);
    EXPECT_EQ(s.t.back(), f.t_last);
    EXPECT_EQ(s.v.back(), f.v_last);
    ASSERT_EQ(s.provenance.size(), 2u);
    EXPECT_TRUE(contains(s.provenance[0], f.source)) << s.provenance[0];
    EXPECT_TRUE(contains(s.provenance[0], "pypr/pysph, commit ")) << s.provenance[0];
    EXPECT_TRUE(contains(s.provenance[1], "# Units: dimensionless")) << s.provenance[1];
  }
}
