// Breach: reference and simulated time series for validation (a two-column CSV with
// provenance comment lines), linear interpolation, and the paper's comparison metric: the
// mean relative error over time.
#pragma once

#include <string>
#include <vector>

namespace breach::validation {

// A time series: t strictly increasing, v the value at each t. t_name and v_name are the
// CSV header's first two column names (e.g. "time_s", "xmax_m"); provenance holds the
// file's comment lines ('#' first), verbatim and in order.
struct Series {
  std::vector<double> t, v;
  std::string t_name, v_name;
  std::vector<std::string> provenance;
};

// Reads a CSV: lines starting with '#' are provenance (kept, wherever they stand; blank
// lines are skipped), the first other line is the header (two or more comma-separated
// names; the first two columns are taken), then numeric rows. Throws std::runtime_error
// "PATH:LINE: what" on a missing file, no header, a non-numeric or missing cell, fewer than
// two rows, or a time that does not increase strictly.
Series read_series_csv(const std::string& path);

// Linear interpolation of s at t. Throws std::out_of_range when t is outside
// [s.t.front(), s.t.back()], std::invalid_argument when s is empty or malformed.
double interpolate(const Series& s, double t);

struct Comparison {
  double mean_relative_error = 0;
  double max_relative_error = 0;
  int n_points = 0;
};

// At each measured time within the simulated time range (inclusive):
// |sim(t) - meas(t)| / |meas(t)|, with sim interpolated linearly; the mean and the maximum
// over those points and how many were used. Throws std::runtime_error when no measured
// point lies within the simulated range, or when a used measured value is zero (relative
// error undefined).
Comparison compare(const Series& simulated, const Series& measured);

}  // namespace breach::validation
