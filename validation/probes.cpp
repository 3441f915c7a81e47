#include "validation/probes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <unordered_map>

#include "core/exec/hd.h"

namespace breach::validation {

double first_crossing(const std::vector<double>& ksum, double threshold, bool from_first_wet) {
  const std::size_t n = ksum.size();
  if (n < 2) return 0;
  std::size_t k0 = 0;
  if (from_first_wet)
    while (k0 < n && ksum[k0] < threshold) ++k0;
  if (k0 == n || ksum[k0] < threshold) return 0;
  for (std::size_t k = k0 + 1; k < n; ++k) {
    if (ksum[k] < threshold) {
      const double a = ksum[k - 1], b = ksum[k];
      const double f = a != b ? (a - threshold) / (a - b) : 0;
      return (double(k - 1) + f) / double(n - 1);
    }
  }
  return 1;
}

double tip_position(const std::vector<Real4>& pos, const Vec3d& start, const Vec3d& end, double radius,
                    int min_neighbours) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(end[a] - start[a]) > std::fabs(end[axis] - start[axis])) axis = a;
  const double dir = end[axis] > start[axis] ? 1.0 : -1.0;
  Vec3d lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::min(start[a], end[a]);
    hi[a] = std::max(start[a], end[a]);
  }
  // The fluid in the box grown by the radius (the neighbours of those inside it), as s =
  // dir (x_axis - start_axis), the distance from start along the axis.
  std::vector<Vec3d> grown;
  double s_max = -1;
  for (const Real4& p : pos) {
    if (!is_fluid(code_of(p))) continue;
    const Vec3d x{double(p.x), double(p.y), double(p.z)};
    bool in_grown = true, in_box = true;
    for (int a = 0; a < 3; ++a) {
      in_grown = in_grown && x[a] >= lo[a] - radius && x[a] <= hi[a] + radius;
      in_box = in_box && x[a] >= lo[a] && x[a] <= hi[a];
    }
    if (!in_grown) continue;
    grown.push_back(x);
    if (in_box) s_max = std::max(s_max, dir * (x[axis] - start[axis]));
  }
  if (s_max < 0) return start[axis];
  // The edge is near the furthest particle: look in a slab behind it first, and widen the
  // slab (doubling it) only while it holds no particle with enough neighbours.
  const double length = hi[axis] - lo[axis];
  for (double slab = 10 * radius;; slab *= 2) {
    const double s_lo = s_max - slab;  // particles inside the box with s >= s_lo are candidates
    std::vector<Vec3d> near;
    std::vector<std::size_t> inside;
    for (const Vec3d& x : grown) {
      const double s = dir * (x[axis] - start[axis]);
      if (s < s_lo - radius) continue;
      bool in_box = true;
      for (int a = 0; a < 3; ++a) in_box = in_box && x[a] >= lo[a] && x[a] <= hi[a];
      if (in_box && s >= s_lo) inside.push_back(near.size());
      near.push_back(x);
    }
    auto cell = [&](const Vec3d& x, int a) { return std::int64_t(std::floor((x[a] - lo[a]) / radius)) + 1; };
    auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) { return (i * 1000003 + j) * 1000003 + k; };
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    for (std::size_t n = 0; n < near.size(); ++n)
      cells[key(cell(near[n], 0), cell(near[n], 1), cell(near[n], 2))].push_back(n);
    auto neighbours = [&](std::size_t n) {
      const Vec3d& x = near[n];
      int count = 0;
      const std::int64_t ci = cell(x, 0), cj = cell(x, 1), ck = cell(x, 2);
      for (std::int64_t i = ci - 1; i <= ci + 1; ++i)
        for (std::int64_t j = cj - 1; j <= cj + 1; ++j)
          for (std::int64_t k = ck - 1; k <= ck + 1; ++k) {
            const auto it = cells.find(key(i, j, k));
            if (it == cells.end()) continue;
            for (const std::size_t m : it->second) {
              if (m == n) continue;
              const double dx = near[m][0] - x[0], dy = near[m][1] - x[1], dz = near[m][2] - x[2];
              if (dx * dx + dy * dy + dz * dz < radius * radius) ++count;
            }
          }
      return count;
    };
    // The furthest first; the first with enough neighbours is the tip.
    std::sort(inside.begin(), inside.end(),
              [&](std::size_t a, std::size_t b) { return dir * near[a][axis] > dir * near[b][axis]; });
    for (const std::size_t n : inside)
      if (neighbours(n) >= min_neighbours) return near[n][axis];
    if (slab >= length + radius) return start[axis];  // the whole box, and none counts
  }
}

ProbeSet::ProbeSet(const Scene& scene, const SolverSetup& setup, const std::string& out_dir, double resume_time) {
  const auto dir = std::filesystem::path(out_dir) / "probes";
  std::filesystem::create_directories(dir);
  for (const auto& spec : scene.probes) {
    Probe p;
    p.spec = spec;
    p.threshold = spec.threshold > 0 ? spec.threshold : (setup.dim == 3 ? 0.5 : 0.4);
    std::string quantity;
    if (spec.kind == ProbeKind::pressure) {
      p.points.push_back(spec.point);
      quantity = "pressure_Pa";
    } else if (spec.kind == ProbeKind::force) {
      quantity = std::string("force_") + "xyz"[spec.component] + (setup.dim == 2 ? "_N_per_m" : "_N");
    } else if (spec.kind == ProbeKind::tip) {
      p.axis = 0;
      for (int a = 1; a < 3; ++a)
        if (std::fabs(spec.end[a] - spec.start[a]) > std::fabs(spec.end[p.axis] - spec.start[p.axis])) p.axis = a;
      p.min_neighbours = spec.min_neighbours > 0 ? spec.min_neighbours : (setup.dim == 3 ? 6 : 3);
      p.radius = std::min(2 * setup.dp, 2 * setup.h);  // the backend's grid holds the kernel support
      quantity = std::string("tip_") + "xyz"[p.axis] + "_m";
    } else if (spec.kind == ProbeKind::volume) {
      p.volume_per_particle = setup.mass_fluid / setup.rho0;
      quantity = setup.dim == 2 ? "volume_m2" : "volume_m3";
    } else {
      Vec3d d{spec.end[0] - spec.start[0], spec.end[1] - spec.start[1], spec.end[2] - spec.start[2]};
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double ds = spec.spacing > 0 ? spec.spacing : 0.5 * setup.dp;
      const int n = std::max(2, int(std::ceil(len / ds)) + 1);
      for (int k = 0; k < n; ++k) {
        const double f = double(k) / (n - 1);
        p.points.push_back({spec.start[0] + f * d[0], spec.start[1] + f * d[1], spec.start[2] + f * d[2]});
      }
      p.axis = 0;
      for (int a = 1; a < 3; ++a)
        if (std::fabs(d[a]) > std::fabs(d[p.axis])) p.axis = a;
      quantity = spec.kind == ProbeKind::front ? std::string("front_") + "xyz"[p.axis] + "_m" : "surface_z_m";
    }
    const std::string path = (dir / (spec.name + ".csv")).string();
    p.csv = resume_time >= 0 ? std::make_unique<SeriesWriter>(path, quantity, resume_time)
                             : std::make_unique<SeriesWriter>(path, quantity);
    probes_.push_back(std::move(p));
  }
  last_.assign(probes_.size(), 0.0);
}

void ProbeSet::observe(EngineBase& engine) {
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    Probe& p = probes_[k];
    double value = 0;
    if (p.spec.kind == ProbeKind::force) {
      value = engine.body_force()[p.spec.component];
    } else if (p.spec.kind == ProbeKind::tip) {
      value = engine.tip(p.spec.start, p.spec.end, p.radius, p.min_neighbours);
    } else if (p.spec.kind == ProbeKind::volume) {
      value = double(engine.count_fluid(p.spec.start, p.spec.end)) * p.volume_per_particle;
    } else if (const auto samples = engine.sample(p.points); p.spec.kind == ProbeKind::pressure) {
      value = samples[0].kernel_sum >= p.threshold ? samples[0].pressure : 0.0;
    } else {
      std::vector<double> ks(samples.size());
      for (std::size_t i = 0; i < samples.size(); ++i) ks[i] = samples[i].kernel_sum;
      const double f = first_crossing(ks, p.threshold, p.spec.kind == ProbeKind::height);
      const int a = p.axis;
      value = p.spec.start[a] + f * (p.spec.end[a] - p.spec.start[a]);
    }
    last_[k] = value;
    p.csv->append(engine.time(), value);
  }
}

ObserverFactory scene_probes() {
  return [](const Scene& scene, const SolverSetup& setup, const std::string& out_dir, double resume_time) {
    std::vector<std::unique_ptr<Observer>> v;
    if (!scene.probes.empty()) v.push_back(std::make_unique<ProbeSet>(scene, setup, out_dir, resume_time));
    return v;
  };
}

}  // namespace breach::validation
