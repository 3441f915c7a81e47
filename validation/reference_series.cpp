// Breach: reference series reader, interpolation and comparison (reference_series.h).
#include "validation/reference_series.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace breach::validation {

namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

// The whole cell as a finite double, or false.
bool parse_number(const std::string& cell, double& out) {
  if (cell.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(x)) return false;
  out = x;
  return true;
}

}  // namespace

Series read_series_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open file", path));
  const auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error(fmt::format("{}:{}: {}", path, line, what));
  };

  Series s;
  bool have_header = false;
  int line_no = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t.front() == '#') {
      s.provenance.push_back(line);
      continue;
    }
    const std::vector<std::string> cells = split_commas(t);
    if (!have_header) {
      double ignored;
      if (cells.size() < 2)
        fail(line_no, fmt::format("no header: expected at least two comma-separated column names, got '{}'", t));
      if (parse_number(cells[0], ignored) || parse_number(cells[1], ignored))
        fail(line_no, fmt::format("no header: first non-comment line '{}' is numeric, expected column names", t));
      if (cells[0].empty() || cells[1].empty())
        fail(line_no, fmt::format("no header: empty column name in '{}'", t));
      s.t_name = cells[0];
      s.v_name = cells[1];
      have_header = true;
      continue;
    }
    if (cells.size() < 2) fail(line_no, fmt::format("expected at least 2 cells, got {} in '{}'", cells.size(), t));
    double tv = 0, vv = 0;
    if (!parse_number(cells[0], tv))
      fail(line_no, fmt::format("non-numeric cell '{}' in column '{}'", cells[0], s.t_name));
    if (!parse_number(cells[1], vv))
      fail(line_no, fmt::format("non-numeric cell '{}' in column '{}'", cells[1], s.v_name));
    if (!s.t.empty() && !(tv > s.t.back()))
      fail(line_no, fmt::format("time does not increase: {} = {} after {}", s.t_name, cells[0], s.t.back()));
    s.t.push_back(tv);
    s.v.push_back(vv);
  }
  if (in.bad()) fail(line_no, "read error");
  if (line_no == 0) throw std::runtime_error(fmt::format("{}: empty file, no header", path));
  if (!have_header) fail(line_no, "no header: the file has no line other than comments");
  if (s.t.size() < 2) fail(line_no, fmt::format("{} data row(s), need at least 2", s.t.size()));
  return s;
}

double interpolate(const Series& s, double t) {
  if (s.t.empty() || s.t.size() != s.v.size())
    throw std::invalid_argument(fmt::format("interpolate: series '{}' is empty or has {} times for {} values",
                                            s.v_name, s.t.size(), s.v.size()));
  if (!(t >= s.t.front() && t <= s.t.back()))
    throw std::out_of_range(fmt::format("interpolate: {} = {} is outside the range [{}, {}] of series '{}'",
                                        s.t_name.empty() ? "t" : s.t_name, t, s.t.front(), s.t.back(), s.v_name));
  // First sample strictly after t; t == back() is the last sample itself.
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), t);
  if (it == s.t.end()) return s.v.back();
  const std::size_t j = static_cast<std::size_t>(it - s.t.begin());  // j >= 1 since t >= front()
  const std::size_t i = j - 1;
  const double w = (t - s.t[i]) / (s.t[j] - s.t[i]);
  return s.v[i] + w * (s.v[j] - s.v[i]);
}

Comparison compare(const Series& simulated, const Series& measured) {
  if (simulated.t.empty() || simulated.t.size() != simulated.v.size())
    throw std::invalid_argument("compare: simulated series is empty or malformed");
  if (measured.t.size() != measured.v.size()) throw std::invalid_argument("compare: measured series is malformed");
  Comparison c;
  double sum = 0;
  for (std::size_t k = 0; k < measured.t.size(); ++k) {
    const double t = measured.t[k];
    if (t < simulated.t.front() || t > simulated.t.back()) continue;
    const double m = measured.v[k];
    if (m == 0)
      throw std::runtime_error(fmt::format(
          "compare: measured '{}' is zero at t = {}; the relative error is undefined", measured.v_name, t));
    const double e = std::abs(interpolate(simulated, t) - m) / std::abs(m);
    sum += e;
    c.max_relative_error = std::max(c.max_relative_error, e);
    ++c.n_points;
  }
  if (c.n_points == 0)
    throw std::runtime_error(fmt::format(
        "compare: no measured time of '{}' lies within the simulated range [{}, {}]", measured.v_name,
        simulated.t.front(), simulated.t.back()));
  c.mean_relative_error = sum / c.n_points;
  return c;
}

}  // namespace breach::validation
