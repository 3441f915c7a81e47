// Breach: the scene reader. TOML text -> (--set overrides applied to the document) -> a
// checked Scene. Every check names the file, line, full dotted key and what was expected;
// cases/README.md documents the keys, and this file is the one place that enforces them.
#include "core/scene/scene_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "rheology/registry.h"

namespace breach {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSetFile = "--set";  // the "file" of errors in overrides

using Names = std::vector<std::string>;

std::string join(const Names& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool contains(const Names& v, std::string_view x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

Names concat(Names a, const Names& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A node as it appears after "got ...".
std::string repr(const toml::node& n) {
  if (auto s = n.as_string()) return "'" + s->get() + "'";
  if (auto i = n.as_integer()) return fmt::format("{}", i->get());
  if (auto f = n.as_floating_point()) return fmt::format("{}", f->get());
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::ostringstream os;
    os << *a;
    std::string s = os.str();
    if (s.size() <= 60 && s.find('\n') == std::string::npos) return s;
    return fmt::format("an array of {} elements", a->size());
  }
  if (n.is_table()) return "a table";
  return "a date/time";
}

// Where a node or key came from: nodes parsed from the file carry its path; nodes made by a
// --set override carry none (toml++ drops the source region on copy).
struct Where {
  std::string file;
  int line;
};

// ---------------------------------------------------------------------------------------
// --set overrides
// ---------------------------------------------------------------------------------------

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

bool is_index(std::string_view s) {
  return !s.empty() && s.size() <= 9 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_bare_key(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

// Applies one "dotted.key=value" to the document. Missing tables (and arrays, where the next
// part is an index) are created; an index equal to the array size appends an element.
void apply_override(toml::table& doc, const std::string& text) {
  auto bad = [&](const std::string& key, const std::string& what) {
    throw SceneError(kSetFile, 0, key, what + " (in --set '" + text + "')");
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) bad("", "expected key=value");
  const std::string key = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  if (key.empty()) bad("", "expected key=value, the key is empty");
  Names parts;
  for (std::size_t b = 0;;) {
    const auto d = key.find('.', b);
    parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
    if (d == std::string::npos) break;
    b = d + 1;
  }
  for (const auto& p : parts)
    if (!is_bare_key(p))
      bad(key, p.empty() ? "empty part in the dotted key"
                         : "'" + p + "' is not a key part (letters, digits, '_' and '-')");
  if (value.empty()) bad(key, "expected key=value, the value is empty");

  // The value: a TOML value if "x = <value>" parses to exactly that, else a plain string.
  toml::table holder;
  try {
    toml::table t = toml::parse("x = " + value);
    if (t.size() == 1 && t.contains("x")) holder = std::move(t);
  } catch (const toml::parse_error&) {
  }
  if (holder.empty()) holder.insert("x", value);
  const toml::node& val = *holder.get("x");

  toml::node* cur = &doc;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    auto fresh_child = [&](auto&& insert) {
      if (is_index(parts[i + 1]))
        insert(toml::array{});
      else
        insert(toml::table{});
    };
    if (auto* t = cur->as_table()) {
      if (last) {
        val.visit([&](const auto& v) { t->insert_or_assign(part, v); });
        return;
      }
      if (!t->contains(part)) fresh_child([&](auto&& n) { t->insert_or_assign(part, std::move(n)); });
      cur = t->get(part);
    } else if (auto* a = cur->as_array()) {
      if (!is_index(part))
        bad(key, fmt::format("'{}' is an array: address its elements by index, e.g. {}.0", walked,
                             walked));
      const std::size_t idx = std::stoul(part);
      if (idx > a->size())
        bad(key, fmt::format("index {} is out of range: '{}' has {} element{} (an index equal to "
                             "the size appends one)",
                             idx, walked, a->size(), a->size() == 1 ? "" : "s"));
      if (idx == a->size()) {
        if (last) {
          val.visit([&](const auto& v) { a->push_back(v); });
          return;
        }
        fresh_child([&](auto&& n) { a->push_back(std::move(n)); });
      } else if (last) {
        val.visit([&](const auto& v) { a->replace(a->cbegin() + static_cast<long>(idx), v); });
        return;
      }
      cur = a->get(idx);
    } else {
      bad(key, fmt::format("'{}' is a value ({}), not a table or an array", walked, repr(*cur)));
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
}

// ---------------------------------------------------------------------------------------
// Conversion: TOML document -> Scene
// ---------------------------------------------------------------------------------------

enum class Range { any, positive, nonneg };

// A table being read: the node (null when the table is absent) and its dotted path.
struct Tbl {
  toml::table* t = nullptr;
  std::string path;   // "run", "wall[1]", "body[0].motion[2]"; "" for the top level
  std::string label;  // for "missing required key ... in <label>"
  toml::node* get(std::string_view k) const { return t ? t->get(k) : nullptr; }
  std::string key(std::string_view k) const {
    return path.empty() ? std::string(k) : path + "." + std::string(k);
  }
};

template <class E>
using Choices = std::vector<std::pair<const char*, E>>;

class Reader {
 public:
  Reader(std::string file, fs::path directory)
      : file_(std::move(file)), directory_(std::move(directory)) {}

  Scene convert(toml::table& doc);

 private:
  Where where(const toml::source_region& s) const {
    if (!s.path) return {kSetFile, 0};
    return {file_, static_cast<int>(s.begin.line)};
  }
  std::string where_text(const toml::node& n) const {
    const Where w = where(n.source());
    return w.line > 0 ? fmt::format("line {}", w.line) : std::string("a --set override");
  }
  [[noreturn]] void fail_at(const toml::source_region& s, const std::string& key,
                            const std::string& what) const {
    const Where w = where(s);
    throw SceneError(w.file, w.line, key, what);
  }
  // A null node means "no place in the document": the file, line 0.
  [[noreturn]] void fail(const toml::node* n, const std::string& key,
                         const std::string& what) const {
    if (!n) throw SceneError(file_, 0, key, what);
    fail_at(n->source(), key, what);
  }
  [[noreturn]] void missing(const Tbl& tb, std::string_view k, const std::string& note = "") const {
    fail(tb.t, tb.key(k),
         fmt::format("missing required key '{}' in {}{}", k, tb.label, note));
  }

  // Every key of the table must be in `allowed`. Keys in `other` belong to another kind
  // (shape or probe kind) and get a message saying so.
  void check_keys(const Tbl& tb, const Names& allowed, const Names& other = {},
                  const std::string& kind_note = "") const {
    if (!tb.t) return;
    for (auto&& [k, v] : *tb.t) {
      if (contains(allowed, k.str())) continue;
      const toml::source_region& s = k.source().path ? k.source() : v.source();
      if (contains(other, k.str()))
        fail_at(s, tb.key(k.str()),
                fmt::format("not used {}; allowed keys here: {}", kind_note, join(allowed)));
      fail_at(s, tb.key(k.str()), "unknown key; allowed keys here: " + join(allowed));
    }
  }

  Tbl sub(const Tbl& parent, const char* k) const {
    const std::string key = parent.key(k);
    toml::node* n = parent.get(k);
    if (!n) return Tbl{nullptr, key, "[" + key + "]"};
    if (!n->is_table())
      fail(n, key, fmt::format("expected a table ([{}]), got {}", key, repr(*n)));
    return Tbl{n->as_table(), key, "[" + key + "]"};
  }

  std::vector<Tbl> tables(const Tbl& parent, const char* k) const {
    const std::string key = parent.key(k);
    // The header of an array of tables: [[wall]], [[body.motion]].
    const std::string header = "[[" + (parent.path.find('[') == std::string::npos
                                           ? key
                                           : parent.path.substr(0, parent.path.find('[')) + "." + k) +
                               "]]";
    std::vector<Tbl> out;
    toml::node* n = parent.get(k);
    if (!n) return out;
    auto* a = n->as_array();
    if (!a)
      fail(n, key, fmt::format("expected an array of tables (write {}), got {}", header, repr(*n)));
    for (std::size_t i = 0; i < a->size(); ++i) {
      toml::node* e = a->get(i);
      const std::string ek = fmt::format("{}[{}]", key, i);
      if (!e->is_table()) fail(e, ek, fmt::format("expected a table ({}), got {}", header, repr(*e)));
      out.push_back(Tbl{e->as_table(), ek, ek});
    }
    return out;
  }

  double number_of(const toml::node& n, const std::string& key, Range r, const char* unit) const {
    std::string expect = r == Range::positive ? "a positive number"
                         : r == Range::nonneg ? "a number >= 0"
                                              : "a number";
    if (unit && *unit) expect += fmt::format(" ({})", unit);
    double v = 0;
    if (auto i = n.as_integer())
      v = static_cast<double>(i->get());
    else if (auto f = n.as_floating_point())
      v = f->get();
    else
      fail(&n, key, "expected " + expect + ", got " + repr(n));
    if (!std::isfinite(v) || (r == Range::positive && !(v > 0)) || (r == Range::nonneg && !(v >= 0)))
      fail(&n, key, "expected " + expect + ", got " + repr(n));
    return v;
  }
  std::optional<double> opt_number(const Tbl& tb, const char* k, Range r, const char* unit) const {
    const toml::node* n = tb.get(k);
    if (!n) return std::nullopt;
    return number_of(*n, tb.key(k), r, unit);
  }
  double req_number(const Tbl& tb, const char* k, Range r, const char* unit) const {
    if (!tb.get(k)) missing(tb, k);
    return *opt_number(tb, k, r, unit);
  }

  // `max`: the largest value the field's type holds (an int field must not wrap around).
  std::optional<long> opt_integer(const Tbl& tb, const char* k, long min,
                                  long max = std::numeric_limits<long>::max()) const {
    const toml::node* n = tb.get(k);
    if (!n) return std::nullopt;
    auto i = n->as_integer();
    if (!i || i->get() < min)
      fail(n, tb.key(k), fmt::format("expected an integer >= {}, got {}", min, repr(*n)));
    if (i->get() > max)
      fail(n, tb.key(k),
           fmt::format("expected an integer >= {} and <= {}, got {}", min, max, repr(*n)));
    return static_cast<long>(i->get());
  }
  std::optional<int> opt_int(const Tbl& tb, const char* k, int min) const {
    const auto v = opt_integer(tb, k, min, std::numeric_limits<int>::max());
    if (!v) return std::nullopt;
    return static_cast<int>(*v);
  }

  std::optional<std::string> opt_string(const Tbl& tb, const char* k) const {
    const toml::node* n = tb.get(k);
    if (!n) return std::nullopt;
    auto s = n->as_string();
    if (!s) fail(n, tb.key(k), "expected a string, got " + repr(*n));
    return s->get();
  }
  std::string req_string(const Tbl& tb, const char* k, const std::string& note = "") const {
    const toml::node* n = tb.get(k);
    if (!n) missing(tb, k, note);
    auto s = *opt_string(tb, k);
    if (s.empty()) fail(n, tb.key(k), "expected a non-empty string, got ''");
    return s;
  }

  template <class E>
  static Names names_of(const Choices<E>& c) {
    Names n;
    for (const auto& [s, e] : c) n.push_back(s);
    return n;
  }
  template <class E>
  std::optional<E> opt_choice(const Tbl& tb, const char* k, const Choices<E>& c) const {
    const toml::node* n = tb.get(k);
    if (!n) return std::nullopt;
    if (auto s = n->as_string())
      for (const auto& [name, e] : c)
        if (s->get() == name) return e;
    fail(n, tb.key(k), fmt::format("expected one of {}, got {}", join(names_of(c)), repr(*n)));
  }

  // A 3-array of numbers. Coordinates (and the other vectors of the x-z plane) get y = 0 in 2D.
  Vec3d vec3_of(const toml::node& n, const std::string& key, const char* unit) const {
    auto a = n.as_array();
    if (!a || a->size() != 3)
      fail(&n, key, fmt::format("expected an array of 3 numbers ({}), got {}", unit, repr(n)));
    Vec3d v{};
    for (int i = 0; i < 3; ++i) {
      const toml::node& e = *a->get(static_cast<std::size_t>(i));
      if (!e.is_integer() && !e.is_floating_point())
        fail(&e, key, fmt::format("expected an array of 3 numbers ({}), got {}", unit, repr(n)));
      v[i] = number_of(e, key, Range::any, unit);
    }
    if (dim_ == 2) v[1] = 0;
    return v;
  }
  std::optional<Vec3d> opt_vec3(const Tbl& tb, const char* k, const char* unit) const {
    const toml::node* n = tb.get(k);
    if (!n) return std::nullopt;
    return vec3_of(*n, tb.key(k), unit);
  }
  Vec3d req_vec3(const Tbl& tb, const char* k, const char* unit, const std::string& note = "") const {
    if (!tb.get(k)) missing(tb, k, note);
    return *opt_vec3(tb, k, unit);
  }

  // An array of strings, each one of `allowed`.
  Names opt_string_list(const Tbl& tb, const char* k, const Names& allowed) const {
    Names out;
    const toml::node* n = tb.get(k);
    if (!n) return out;
    auto a = n->as_array();
    if (!a)
      fail(n, tb.key(k),
           fmt::format("expected an array of strings from {}, got {}", join(allowed), repr(*n)));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      auto s = e.as_string();
      if (!s || !contains(allowed, s->get()))
        fail(&e, tb.key(k), fmt::format("expected one of {}, got {}", join(allowed), repr(e)));
      out.push_back(s->get());
    }
    return out;
  }

  void read_domain(const Tbl& d, DomainSpec& dom);
  void read_run(const Tbl& r, RunSpec& run);
  void read_physics(const Tbl& p, PhysicsSpec& ph);
  Shape read_shape(const Tbl& tb, const Names& common, const Names& box_only);
  void read_output(const Tbl& o, OutputSpec& out);

  std::string file_;
  fs::path directory_;
  int dim_ = 3;
};

void Reader::read_domain(const Tbl& d, DomainSpec& dom) {
  if (!d.t) fail(nullptr, "domain", "missing required table [domain]");
  check_keys(d, {"dim", "min", "max", "periodic"});
  if (!d.get("dim")) missing(d, "dim");
  const toml::node* dn = d.get("dim");
  if (!dn->is_integer() || (dn->as_integer()->get() != 2 && dn->as_integer()->get() != 3))
    fail(dn, d.key("dim"), "expected 2 or 3, got " + repr(*dn));
  dom.dim = static_cast<int>(dn->as_integer()->get());
  dim_ = dom.dim;
  dom.min = req_vec3(d, "min", "m");
  dom.max = req_vec3(d, "max", "m");
  static const char* axis = "xyz";
  for (int i = 0; i < 3; ++i) {
    if (i == 1 && dim_ == 2) continue;
    if (!(dom.max[i] > dom.min[i]))
      fail(d.get("max"), d.key("max"),
           fmt::format("expected max > min on every axis{}; on {}: max = {} <= min = {}",
                       dim_ == 2 ? " but y (2D)" : "", axis[i], dom.max[i], dom.min[i]));
  }
  const Names per = opt_string_list(d, "periodic", {"x", "y", "z"});
  dom.periodic = {false, false, false};
  for (const auto& a : per) {
    if (a == "y" && dim_ == 2)
      fail(d.get("periodic"), d.key("periodic"),
           "periodic 'y' is not allowed in 2D (the x-z plane); allowed: x, z");
    dom.periodic[static_cast<std::size_t>(a[0] - 'x')] = true;
  }
}

void Reader::read_run(const Tbl& r, RunSpec& run) {
  if (!r.t) fail(nullptr, "run", "missing required table [run] (with dp and t_end)");
  check_keys(r, {"dp", "t_end", "dt_fixed", "coef_dt_min", "max_steps", "backend", "density_band",
                 "max_out_fraction", "dt_collapse_steps", "checkpoint_interval", "neighbour_list", "neighbour_list_skin",
                 "neighbour_list_steps", "cell_reach",
                 "cell_cull", "position_update", "cuda_lanes", "cuda_boundary_lanes", "cuda_contact_lanes",
                 "force_route", "node_lists", "step_overlap"});
  run.dp = req_number(r, "dp", Range::positive, "m");
  run.t_end = req_number(r, "t_end", Range::positive, "s");
  run.dt_fixed = opt_number(r, "dt_fixed", Range::positive, "s");
  run.coef_dt_min = opt_number(r, "coef_dt_min", Range::positive, "").value_or(run.coef_dt_min);
  run.max_steps = opt_integer(r, "max_steps", 1);
  run.cell_reach = static_cast<int>(opt_integer(r, "cell_reach", 0, 3).value_or(0));
  static const Choices<const char*> backends{{"auto", "auto"}, {"cpu", "cpu"}, {"cuda", "cuda"}};
  run.backend = opt_choice(r, "backend", backends).value_or("auto");
  static const Choices<const char*> lists{{"auto", "auto"}, {"on", "on"}, {"off", "off"}};
  run.neighbour_list = opt_choice(r, "neighbour_list", lists).value_or("auto");
  run.neighbour_list_skin = opt_number(r, "neighbour_list_skin", Range::positive, "").value_or(run.neighbour_list_skin);
  if (run.neighbour_list_skin > 1)
    fail(r.get("neighbour_list_skin"), r.key("neighbour_list_skin"),
         fmt::format("expected a fraction of the support 2h in (0, 1], got {}", run.neighbour_list_skin));
  run.neighbour_list_steps = opt_integer(r, "neighbour_list_steps", 1, 1000).value_or(run.neighbour_list_steps);
  static const Choices<const char*> culls{{"on", "on"}, {"off", "off"}};
  run.cell_cull = opt_choice(r, "cell_cull", culls).value_or("off");
  // Threads per walk in a CUDA pass (Lanes, core/exec/hd.h): 0 (auto) or a power of two.
  auto lanes = [&](const char* key) {
    const int v = static_cast<int>(opt_integer(r, key, 0, 32).value_or(0));
    if (v & (v - 1))
      fail(r.get(key), r.key(key),
           fmt::format("expected 0 (auto) or a power of two up to 32 (1, 2, 4, 8, 16, 32), got {}", v));
    return v;
  };
  run.cuda_lanes = lanes("cuda_lanes");
  run.cuda_boundary_lanes = lanes("cuda_boundary_lanes");
  run.cuda_contact_lanes = lanes("cuda_contact_lanes");
  static const Choices<const char*> routes{{"auto", "auto"}, {"generic", "generic"}};
  run.force_route = opt_choice(r, "force_route", routes).value_or("auto");
  static const Choices<const char*> node_lists{{"on", "on"}, {"off", "off"}};
  run.node_lists = opt_choice(r, "node_lists", node_lists).value_or("on");
  static const Choices<const char*> overlaps{{"auto", "auto"}, {"on", "on"}, {"off", "off"}};
  run.step_overlap = opt_choice(r, "step_overlap", overlaps).value_or("auto");
  static const Choices<const char*> updates{{"compensated", "compensated"}, {"plain", "plain"}};
  run.position_update = opt_choice(r, "position_update", updates).value_or("compensated");
  run.density_band = opt_number(r, "density_band", Range::positive, "").value_or(run.density_band);
  run.max_out_fraction = opt_number(r, "max_out_fraction", Range::nonneg, "").value_or(run.max_out_fraction);
  run.dt_collapse_steps = opt_integer(r, "dt_collapse_steps", 1).value_or(run.dt_collapse_steps);
  run.checkpoint_interval =
      opt_number(r, "checkpoint_interval", Range::nonneg, "s").value_or(run.checkpoint_interval);
}

void Reader::read_physics(const Tbl& p, PhysicsSpec& ph) {
  check_keys(p, {"kernel", "coefh", "hdp", "gravity", "coefsound", "speed_of_sound",
                 "still_water_height", "gamma", "background_pressure", "viscosity", "artificial_alpha",
                 "viscosity_bound_factor", "density_diffusion", "density_diffusion_delta",
                 "integrator", "verlet_steps", "verlet_filter", "cfl", "boundary", "initial_density", "shear_rate", "fda_rate",
                 "viscous_form", "viscous_moments", "wall_mirror", "wall_viscous_velocity", "viscous_dt_relaxation", "mdbc_slip", "wall_tension", "wall_shear",
                 "wall_contact", "wall_contact_distance", "corrected_condition_max", "noslip_extrapolation", "ghost_inviscid_velocity", "boundary_update", "shifting", "shifting_coefficient",
                 "shifting_free_surface"});
  static const Choices<KernelKind> kernels{{"wendland", KernelKind::wendland},
                                           {"cubic", KernelKind::cubic}};
  ph.kernel = opt_choice(p, "kernel", kernels).value_or(ph.kernel);

  const auto coefh = opt_number(p, "coefh", Range::positive, "");
  const auto hdp = opt_number(p, "hdp", Range::positive, "");
  if (coefh && hdp)
    fail(p.get("hdp"), p.key("hdp"),
         fmt::format("physics.coefh (set at {}) and physics.hdp both given; give only one: "
                     "h = coefh*sqrt(dim)*dp or h = hdp*dp",
                     where_text(*p.get("coefh"))));
  if (coefh) ph.coefh = *coefh;
  if (hdp) {
    ph.hdp = *hdp;
    ph.coefh = *hdp / std::sqrt(static_cast<double>(dim_));  // the same h either way
  }

  ph.gravity = opt_vec3(p, "gravity", "m/s^2").value_or(ph.gravity);
  if (dim_ == 2) ph.gravity[1] = 0;
  ph.coefsound = opt_number(p, "coefsound", Range::positive, "").value_or(ph.coefsound);
  ph.speed_of_sound = opt_number(p, "speed_of_sound", Range::positive, "m/s");
  ph.still_water_height = opt_number(p, "still_water_height", Range::positive, "m");
  ph.gamma = opt_number(p, "gamma", Range::positive, "").value_or(ph.gamma);
  ph.background_pressure =
      opt_number(p, "background_pressure", Range::nonneg, "Pa").value_or(ph.background_pressure);

  static const Choices<ViscosityKind> viscs{{"artificial", ViscosityKind::artificial},
                                            {"laminar", ViscosityKind::laminar},
                                            {"laminar+sps", ViscosityKind::laminar_sps}};
  ph.viscosity = opt_choice(p, "viscosity", viscs).value_or(ph.viscosity);
  ph.artificial_alpha =
      opt_number(p, "artificial_alpha", Range::nonneg, "").value_or(ph.artificial_alpha);
  ph.viscosity_bound_factor =
      opt_number(p, "viscosity_bound_factor", Range::nonneg, "").value_or(ph.viscosity_bound_factor);

  static const Choices<DensityDiffusionKind> ddts{
      {"none", DensityDiffusionKind::none},
      {"molteni", DensityDiffusionKind::molteni},
      {"fourtakas", DensityDiffusionKind::fourtakas},
      {"fourtakas-full", DensityDiffusionKind::fourtakas_full}};
  ph.density_diffusion = opt_choice(p, "density_diffusion", ddts).value_or(ph.density_diffusion);
  ph.density_diffusion_delta =
      opt_number(p, "density_diffusion_delta", Range::nonneg, "").value_or(ph.density_diffusion_delta);

  static const Choices<IntegratorKind> ints{{"verlet", IntegratorKind::verlet},
                                            {"symplectic", IntegratorKind::symplectic}};
  ph.integrator = opt_choice(p, "integrator", ints).value_or(ph.integrator);
  ph.verlet_steps = opt_int(p, "verlet_steps", 1).value_or(ph.verlet_steps);
  if (const toml::node* n = p.get("verlet_filter")) {
    const double v = number_of(*n, p.key("verlet_filter"), Range::any, "");
    if (!(v >= 0 && v <= 0.5)) fail(n, p.key("verlet_filter"), "expected a number in [0, 0.5], got " + repr(*n));
    ph.verlet_filter = v;
  }

  if (const toml::node* n = p.get("cfl")) {
    const double v = number_of(*n, p.key("cfl"), Range::any, "");
    if (!(v > 0 && v <= 1)) fail(n, p.key("cfl"), "expected a number in (0, 1], got " + repr(*n));
    ph.cfl = v;
  }

  if (const auto b = opt_string(p, "boundary")) {
    if (*b != "dbc" && *b != "mdbc" && *b != "ghost")
      fail(p.get("boundary"), p.key("boundary"),
           fmt::format("unknown boundary module '{}'; available: dbc, mdbc, ghost", *b));
    ph.boundary = *b;
  }
  static const Choices<std::string> slips{{"no-slip", "no-slip"},
                                          {"free-slip", "free-slip"},
                                          {"density", "density"},
                                          {"no-slip-viscous", "no-slip-viscous"},
                                          {"no-slip-wall", "no-slip-wall"}};
  static const Choices<std::string> tensions{{"allow", "allow"}, {"none", "none"}};
  if (const auto wt = opt_choice(p, "wall_tension", tensions)) ph.wall_tension = *wt;
  static const Choices<std::string> shears{{"none", "none"}, {"log-law", "log-law"}};
  if (const auto ws = opt_choice(p, "wall_shear", shears)) ph.wall_shear = *ws;
  static const Choices<std::string> contacts{{"clamp", "clamp"}, {"none", "none"}};
  if (const auto wc = opt_choice(p, "wall_contact", contacts)) {
    if (*wc == "clamp" && ph.boundary == "dbc")
      fail(p.get("wall_contact"), p.key("wall_contact"),
           "'clamp' needs the wall normals of boundary = 'mdbc' or 'ghost'; DBC walls repel by their own "
           "pressure and have none");
    ph.wall_contact = *wc;
  }
  if (const toml::node* n = p.get("wall_contact_distance")) {
    const double v = number_of(*n, p.key("wall_contact_distance"), Range::any, "dp");
    if (!(v > 0 && v <= 0.5))
      fail(n, p.key("wall_contact_distance"),
           "expected a distance in dp in (0, 0.5] (fluid rests 0.5 dp off a wall), got " + repr(*n));
    ph.wall_contact_distance = v;
  }
  if (const toml::node* n = p.get("corrected_condition_max")) {
    const double v = number_of(*n, p.key("corrected_condition_max"), Range::any, "");
    if (!(v >= 1))
      fail(n, p.key("corrected_condition_max"),
           "expected a condition number >= 1 (1 is a full kernel support), got " + repr(*n));
    if (ph.boundary != "mdbc" && ph.boundary != "ghost")
      fail(n, p.key("corrected_condition_max"), "only used with boundary = 'mdbc' or 'ghost'");
    ph.corrected_condition_max = v;
  }
  static const Choices<std::string> extrapolations{{"mirror", "mirror"}, {"quadratic", "quadratic"}};
  if (const auto ne = opt_choice(p, "noslip_extrapolation", extrapolations)) {
    if (*ne == "quadratic" && ph.boundary != "ghost")
      fail(p.get("noslip_extrapolation"), p.key("noslip_extrapolation"),
           "'quadratic' continues the ghosts' no-slip velocity (boundary = 'ghost'); got boundary = '" + ph.boundary +
               "'");
    if (*ne == "quadratic" && ph.viscosity == ViscosityKind::artificial)
      fail(p.get("noslip_extrapolation"), p.key("noslip_extrapolation"),
           "'quadratic' shapes the wall velocity the viscous terms see; artificial viscosity reads the free-slip "
           "one (set physics.viscosity = 'laminar' or 'laminar+sps')");
    ph.noslip_extrapolation = *ne;
  }
  static const Choices<std::string> inviscid{{"free-slip", "free-slip"}, {"wall", "wall"}};
  if (const auto gi = opt_choice(p, "ghost_inviscid_velocity", inviscid)) {
    if (ph.boundary != "ghost")
      fail(p.get("ghost_inviscid_velocity"), p.key("ghost_inviscid_velocity"),
           "only used with boundary = 'ghost' (mDBC chooses its velocities with physics.mdbc_slip); got boundary = '" +
               ph.boundary + "'");
    ph.ghost_inviscid_velocity = *gi;
  }
  static const Choices<std::string> updates{{"every-pass", "every-pass"}, {"predictor", "predictor"}};
  if (const auto bu = opt_choice(p, "boundary_update", updates)) {
    if (ph.boundary != "mdbc" && ph.boundary != "ghost")
      fail(p.get("boundary_update"), p.key("boundary_update"),
           "only used with boundary = 'mdbc' or 'ghost' (DBC walls have no boundary pass); got boundary = '" +
               ph.boundary + "'");
    if (*bu == "predictor" && ph.integrator != IntegratorKind::symplectic)
      fail(p.get("boundary_update"), p.key("boundary_update"),
           "'predictor' skips the boundary pass of the Symplectic corrector; integrator = 'verlet' has one "
           "force pass per step");
    ph.boundary_update = *bu;
  }
  if (const auto sl = opt_choice(p, "mdbc_slip", slips)) {
    if (ph.boundary == "ghost")
      fail(p.get("mdbc_slip"), p.key("mdbc_slip"),
           "not used with boundary = 'ghost': ghosts are no-slip in the viscous terms and take their "
           "inviscid velocity from physics.ghost_inviscid_velocity ('free-slip' or 'wall')");
    if (ph.boundary != "mdbc")
      fail(p.get("mdbc_slip"), p.key("mdbc_slip"), "only used with boundary = 'mdbc'");
    ph.mdbc_slip = *sl;
  }

  static const Choices<ShiftingKind> shifts{{"none", ShiftingKind::none},
                                            {"nobound", ShiftingKind::nobound},
                                            {"nofixed", ShiftingKind::nofixed},
                                            {"full", ShiftingKind::full}};
  ph.shifting = opt_choice(p, "shifting", shifts).value_or(ph.shifting);
  if (const toml::node* n = p.get("shifting_coefficient")) {
    const double v = number_of(*n, p.key("shifting_coefficient"), Range::any, "");
    if (!(v < 0))
      fail(n, p.key("shifting_coefficient"),
           "expected a negative number A in dr = A h |v| dt grad C (DualSPHysics' ShiftCoef, default -2); "
           "A >= 0 would crowd particles together, got " + repr(*n));
    ph.shifting_coefficient = v;
  }
  if (const toml::node* n = p.get("shifting_free_surface")) {
    const double v = number_of(*n, p.key("shifting_free_surface"), Range::any, "");
    if (!(v >= 0 && v < dim_))
      fail(n, p.key("shifting_free_surface"),
           fmt::format("expected a threshold of div r in [0, {}) (the dimension; 0: no free-surface test; "
                       "DualSPHysics suggests 1.5 in 2D, 2.75 in 3D), got {}", dim_, repr(*n)));
    ph.shifting_free_surface = v;
  }

  static const Choices<ShearRateKind> rates{{"sph", ShearRateKind::sph}, {"fda", ShearRateKind::fda}};
  ph.shear_rate = opt_choice(p, "shear_rate", rates).value_or(ph.shear_rate);
  static const Choices<std::string> fda_rates{{"consistent", "consistent"}, {"dualsphysics-nn", "dualsphysics-nn"}};
  if (const auto fr = opt_choice(p, "fda_rate", fda_rates)) {
    if (*fr != "consistent" && ph.shear_rate != ShearRateKind::fda)
      fail(p.get("fda_rate"), p.key("fda_rate"),
           "'" + *fr + "' changes the pairwise (FDA) shear rate; set physics.shear_rate = 'fda'");
    ph.fda_rate = *fr;
  }
  static const Choices<ViscousForm> forms{{"morris", ViscousForm::morris},
                                          {"constitutive", ViscousForm::constitutive}};
  ph.viscous_form = opt_choice(p, "viscous_form", forms).value_or(ph.viscous_form);
  static const Choices<std::string> moments{{"raw", "raw"}, {"normalised", "normalised"}};
  if (const auto vm = opt_choice(p, "viscous_moments", moments)) {
    if (*vm == "normalised" && ph.viscous_form == ViscousForm::constitutive)
      fail(p.get("viscous_moments"), p.key("viscous_moments"),
           "'normalised' applies to the Morris form; the constitutive form has no Laplacian moment");
    ph.viscous_moments = *vm;
  }
  static const Choices<std::string> mirrors{{"midpoint", "midpoint"}, {"distance", "distance"}};
  if (const auto wm = opt_choice(p, "wall_mirror", mirrors)) {
    if (*wm == "distance" && ph.boundary != "dbc")
      fail(p.get("wall_mirror"), p.key("wall_mirror"),
           "'distance' mirrors DBC wall velocities; mDBC and ghost walls take their velocity from the fluid at "
           "their ghost nodes");
    ph.wall_mirror = *wm;
  }
  static const Choices<std::string> wall_velocities{{"moving", "moving"}, {"rest", "rest"}};
  if (const auto wv = opt_choice(p, "wall_viscous_velocity", wall_velocities)) {
    if (*wv == "rest" && ph.boundary != "dbc" && !(ph.boundary == "mdbc" && ph.mdbc_slip == "density"))
      fail(p.get("wall_viscous_velocity"), p.key("wall_viscous_velocity"),
           "'rest' changes the mirrored wall velocity of the viscous terms (boundary 'dbc', or 'mdbc' with "
           "mdbc_slip = 'density'); boundary '" + ph.boundary + "' takes its walls' viscous velocity from the fluid");
    ph.wall_viscous_velocity = *wv;
  }
  ph.viscous_dt_relaxation =
      opt_number(p, "viscous_dt_relaxation", Range::positive, "").value_or(ph.viscous_dt_relaxation);

  static const Choices<InitialDensity> inits{{"hydrostatic", InitialDensity::hydrostatic},
                                             {"uniform", InitialDensity::uniform},
                                             {"hydrostatic-compressed", InitialDensity::hydrostatic_compressed}};
  ph.initial_density = opt_choice(p, "initial_density", inits).value_or(ph.initial_density);
}

// The shape keys of a [[fluid]] or [[wall]] block. `common` are the block's own keys,
// `box_only` those that only boxes take.
Shape Reader::read_shape(const Tbl& tb, const Names& common, const Names& box_only) {
  static const Choices<ShapeKind> kinds{{"box", ShapeKind::box}, {"mesh", ShapeKind::mesh}};
  Shape s;
  s.kind = opt_choice(tb, "shape", kinds).value_or(ShapeKind::box);
  const Names box_keys = concat({"min", "max"}, box_only);
  const Names mesh_keys{"file", "offset", "scale"};
  const bool box = s.kind == ShapeKind::box;
  const Names allowed = concat(concat({"shape"}, common), box ? box_keys : mesh_keys);
  check_keys(tb, allowed, box ? mesh_keys : box_keys,
             box ? "with shape = 'box'" : "with shape = 'mesh'");
  if (box) {
    s.min = req_vec3(tb, "min", "m", " (shape = 'box')");
    s.max = req_vec3(tb, "max", "m", " (shape = 'box')");
    static const char* axis = "xyz";
    for (int i = 0; i < 3; ++i)
      if (!(s.max[i] >= s.min[i]))
        fail(tb.get("max"), tb.key("max"),
             fmt::format("expected max >= min on every axis; on {}: max = {} < min = {}", axis[i],
                         s.max[i], s.min[i]));
  } else {
    const std::string f = req_string(tb, "file", " (shape = 'mesh')");
    // The operating system would read the name only up to a NUL (TOML allows "\u0000").
    if (f.find('\0') != std::string::npos)
      fail(tb.get("file"), tb.key("file"), "expected a file name without NUL characters");
    fs::path p(f);
    if (p.is_relative()) p = directory_ / p;
    p = fs::absolute(p).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      fail(tb.get("file"), tb.key("file"), "mesh file not found: " + p.string());
    s.mesh_file = p.string();
    s.mesh_offset = opt_vec3(tb, "offset", "m").value_or(s.mesh_offset);
    s.mesh_scale = opt_number(tb, "scale", Range::positive, "").value_or(s.mesh_scale);
  }
  return s;
}

void Reader::read_output(const Tbl& o, OutputSpec& out) {
  check_keys(o, {"snapshot_interval", "probe_interval", "progress_interval"});
  out.snapshot_interval =
      opt_number(o, "snapshot_interval", Range::nonneg, "s").value_or(out.snapshot_interval);
  out.probe_interval = opt_number(o, "probe_interval", Range::positive, "s").value_or(out.probe_interval);
  out.progress_interval =
      opt_number(o, "progress_interval", Range::positive, "s").value_or(out.progress_interval);
}

Scene Reader::convert(toml::table& doc) {
  Scene sc;
  const Tbl root{&doc, "", "the top level"};
  check_keys(root, {"name", "description", "domain", "run", "physics", "material", "fluid", "wall",
                    "body", "output", "probe"});

  // The name defaults to the file stem; the effective scene then names it explicitly.
  if (const auto n = opt_string(root, "name")) {
    if (n->empty()) fail(root.get("name"), "name", "expected a non-empty string, got ''");
    sc.name = *n;
  } else {
    sc.name = fs::path(file_).stem().string();
    doc.insert_or_assign("name", sc.name);
  }
  sc.description = opt_string(root, "description").value_or("");

  read_domain(sub(root, "domain"), sc.domain);
  read_run(sub(root, "run"), sc.run);
  read_physics(sub(root, "physics"), sc.physics);
  read_output(sub(root, "output"), sc.output);

  // Materials.
  for (const Tbl& m : tables(root, "material")) {
    MaterialSpec ms;
    ms.rheology = opt_string(m, "rheology").value_or("newtonian");
    const rheology::LawInfo* law = nullptr;
    try {
      law = &rheology::law_info(rheology::law_id(ms.rheology));
    } catch (const std::invalid_argument& e) {
      fail(m.get("rheology"), m.key("rheology"), e.what());
    }
    Names law_keys;
    if (ms.non_newtonian())
      for (const auto& par : law->parameters) law_keys.push_back(par.name);
    const Names base = ms.non_newtonian() ? Names{"name", "density", "rheology", "eta_max"}
                                          : Names{"name", "density", "viscosity", "rheology", "eta_max"};
    check_keys(m, concat(base, law_keys), {"viscosity", "tau_y", "K", "n", "m", "mu_p", "tau_c", "B"},
               fmt::format("with rheology = '{}' (its parameters: {})", ms.rheology,
                           ms.non_newtonian() ? rheology::parameter_list(*law) : "viscosity [Pa s]"));
    ms.name = req_string(m, "name");
    for (std::size_t j = 0; j < sc.materials.size(); ++j)
      if (sc.materials[j].name == ms.name)
        fail(m.get("name"), m.key("name"),
             fmt::format("duplicate material name '{}' (also material[{}])", ms.name, j));
    ms.density = opt_number(m, "density", Range::positive, "kg/m^3").value_or(1000.0);
    ms.viscosity = opt_number(m, "viscosity", Range::nonneg, "Pa s").value_or(1.0e-3);
    ms.eta_max = opt_number(m, "eta_max", Range::positive, "Pa s");
    if (ms.non_newtonian()) {
      for (const auto& par : law->parameters) {
        const std::string unit = std::string(par.unit) == "-" ? "dimensionless" : par.unit;
        const Range r = par.bound == rheology::Bound::positive ? Range::positive : Range::nonneg;
        ms.rheology_params[par.name] =
            req_number(m, par.name, r, unit.c_str());
      }
      rheology::RheologySpec spec{ms.rheology, ms.rheology_params, ms.eta_max};
      try {
        rheology::validate(spec);
      } catch (const std::invalid_argument& e) {
        fail(m.get("rheology"), m.key("rheology"), e.what());
      }
    }
    sc.materials.push_back(ms);
  }
  if (sc.materials.empty()) {
    MaterialSpec water;
    water.name = "water";
    water.density = 1000.0;
    water.viscosity = 1.0e-3;
    sc.materials.push_back(water);
  }
  Names material_names;
  for (const auto& m : sc.materials) material_names.push_back(m.name);
  // The wall function's law needs a fixed viscosity (the fluid's material is the first).
  if (sc.physics.wall_shear == "log-law") {
    const Tbl p = sub(root, "physics");
    const MaterialSpec& m = sc.materials.front();
    if (m.non_newtonian())
      fail(p.get("wall_shear"), p.key("wall_shear"),
           fmt::format("'log-law' is the law of the wall of a Newtonian turbulent flow; material '{}' has "
                       "rheology '{}' (use 'none')", m.name, m.rheology));
    if (!(m.viscosity > 0))
      fail(p.get("wall_shear"), p.key("wall_shear"),
           fmt::format("'log-law' needs the material's viscosity (> 0 Pa s); material '{}' has {:g}", m.name,
                       m.viscosity));
  }

  // Bodies (before the walls that name them).
  for (const Tbl& b : tables(root, "body")) {
    check_keys(b, {"name", "motion"});
    BodySpec bs;
    bs.name = req_string(b, "name");
    for (std::size_t j = 0; j < sc.bodies.size(); ++j)
      if (sc.bodies[j].name == bs.name)
        fail(b.get("name"), b.key("name"),
             fmt::format("duplicate body name '{}' (also body[{}])", bs.name, j));
    const std::vector<Tbl> segs = tables(b, "motion");
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const Tbl& m = segs[i];
      check_keys(m, {"start", "stop", "velocity"});
      MotionSegment ms;
      ms.start = opt_number(m, "start", Range::nonneg, "s").value_or(0.0);
      ms.stop = opt_number(m, "stop", Range::any, "s").value_or(1e30);
      if (!(ms.stop > ms.start))
        fail(m.get("stop") ? m.get("stop") : m.t, m.key("stop"),
             fmt::format("expected stop > start = {} s, got {}", ms.start, ms.stop));
      ms.velocity = req_vec3(m, "velocity", "m/s");
      for (std::size_t j = 0; j < i; ++j) {
        const MotionSegment& o = bs.motion[j];
        if (ms.start < o.stop && o.start < ms.stop)
          fail(m.t, m.path,
               fmt::format("motion segment {} <= t < {} s overlaps {} ({} <= t < {} s, {}); "
                           "segments must not overlap in time",
                           ms.start, ms.stop, segs[j].path, o.start, o.stop,
                           where_text(*segs[j].t)));
      }
      bs.motion.push_back(ms);
    }
    sc.bodies.push_back(bs);
  }
  Names body_names;
  for (const auto& b : sc.bodies) body_names.push_back(b.name);
  auto defined = [](const Names& n) { return n.empty() ? std::string("none") : join(n); };

  // Geometry blocks. Mesh paths are replaced by the resolved ones in the effective scene.
  for (const Tbl& f : tables(root, "fluid")) {
    FluidBlock fb;
    fb.shape = read_shape(f, {"material"}, {});
    fb.material = opt_string(f, "material").value_or(sc.materials.front().name);
    if (!contains(material_names, fb.material))
      fail(f.get("material"), f.key("material"),
           fmt::format("no [[material]] named '{}'; defined: {}", fb.material, join(material_names)));
    if (fb.shape.kind == ShapeKind::mesh) f.t->insert_or_assign("file", fb.shape.mesh_file);
    sc.fluids.push_back(fb);
  }
  if (sc.fluids.empty()) fail(nullptr, "fluid", "at least one [[fluid]] block is required");

  static const Choices<const char*> sides{
      {"outside", "outside"}, {"inside", "inside"}, {"solid", "solid"}};
  for (const Tbl& w : tables(root, "wall")) {
    WallBlock wb;
    wb.shape = read_shape(w, {"layers", "side", "body"}, {"open_faces"});
    wb.layers = opt_int(w, "layers", 1).value_or(2);
    wb.side = opt_choice(w, "side", sides).value_or("outside");
    wb.open_faces = opt_string_list(w, "open_faces", {"-x", "+x", "-y", "+y", "-z", "+z"});
    wb.body = opt_string(w, "body").value_or("");
    if (w.get("body") && !contains(body_names, wb.body))
      fail(w.get("body"), w.key("body"),
           fmt::format("no [[body]] named '{}'; defined: {}", wb.body, defined(body_names)));
    if (wb.shape.kind == ShapeKind::mesh) w.t->insert_or_assign("file", wb.shape.mesh_file);
    sc.walls.push_back(wb);
  }

  // Probes.
  static const Choices<ProbeKind> probe_kinds{
      {"front", ProbeKind::front}, {"height", ProbeKind::height}, {"pressure", ProbeKind::pressure},
      {"force", ProbeKind::force}, {"tip", ProbeKind::tip}, {"volume", ProbeKind::volume}};
  for (const Tbl& p : tables(root, "probe")) {
    ProbeSpec ps;
    if (!p.get("kind")) missing(p, "kind");
    ps.kind = *opt_choice(p, "kind", probe_kinds);
    const bool line = ps.kind == ProbeKind::front || ps.kind == ProbeKind::height;
    const Names line_keys{"start", "end", "spacing", "threshold"};
    const Names point_keys{"point"};
    const Names force_keys{"body", "component"};
    const Names tip_keys{"start", "end", "min_neighbours"};
    const Names box_keys{"start", "end"};
    const Names own = line                          ? line_keys
                      : ps.kind == ProbeKind::force  ? force_keys
                      : ps.kind == ProbeKind::tip    ? tip_keys
                      : ps.kind == ProbeKind::volume ? box_keys
                                                     : point_keys;
    check_keys(p, concat({"kind", "name"}, own),
               concat(concat(concat(line_keys, point_keys), force_keys), {"min_neighbours"}),
               fmt::format("by a kind = '{}' probe", to_string(ps.kind)));
    ps.name = req_string(p, "name");
    if (!is_bare_key(ps.name))
      fail(p.get("name"), p.key("name"),
           fmt::format("expected a name of letters, digits, '_' and '-' (it becomes a file name), "
                       "got '{}'",
                       ps.name));
    for (std::size_t j = 0; j < sc.probes.size(); ++j)
      if (sc.probes[j].name == ps.name)
        fail(p.get("name"), p.key("name"),
             fmt::format("duplicate probe name '{}' (also probe[{}])", ps.name, j));
    const std::string note = fmt::format(" (kind = '{}')", to_string(ps.kind));
    if (line) {
      ps.start = req_vec3(p, "start", "m", note);
      ps.end = req_vec3(p, "end", "m", note);
      if (ps.start == ps.end)
        fail(p.get("end"), p.key("end"), "expected end != start: a line probe needs a length");
      ps.spacing = opt_number(p, "spacing", Range::nonneg, "m").value_or(0.0);
      ps.threshold = opt_number(p, "threshold", Range::nonneg, "").value_or(0.0);
    } else if (ps.kind == ProbeKind::tip) {
      ps.start = req_vec3(p, "start", "m", note);
      ps.end = req_vec3(p, "end", "m", note);
      if (ps.start == ps.end)
        fail(p.get("end"), p.key("end"), "expected end != start: a tip probe's box needs a length");
      if (const auto k = opt_number(p, "min_neighbours", Range::nonneg, "")) {
        if (*k != std::floor(*k) || *k > 1000)
          fail(p.get("min_neighbours"), p.key("min_neighbours"),
               fmt::format("expected a whole number of fluid neighbours within 2 dp (0: the default), got {}", *k));
        ps.min_neighbours = int(*k);
      }
    } else if (ps.kind == ProbeKind::volume) {
      ps.start = req_vec3(p, "start", "m", note);
      ps.end = req_vec3(p, "end", "m", note);
      for (int a = 0; a < 3; ++a)
        if (ps.start[a] == ps.end[a] && !(a == 1 && sc.domain.dim == 2))
          fail(p.get("end"), p.key("end"),
               fmt::format("expected end != start in {}: a volume probe's box needs a size in every axis{}", "xyz"[a],
                           sc.domain.dim == 2 ? " but y" : ""));
    } else if (ps.kind == ProbeKind::force) {
      ps.body = req_string(p, "body", note);
      if (!contains(body_names, ps.body))
        fail(p.get("body"), p.key("body"),
             fmt::format("no [[body]] named '{}'; defined: {}", ps.body, defined(body_names)));
      static const Choices<int> comps{{"x", 0}, {"y", 1}, {"z", 2}};
      ps.component = opt_choice(p, "component", comps).value_or(0);
      for (const auto& q : sc.probes)
        if (q.kind == ProbeKind::force && q.body != ps.body)
          fail(p.get("body"), p.key("body"),
               fmt::format("force probes of one run must name one body (probe '{}' names '{}')", q.name, q.body));
    } else {
      ps.point = req_vec3(p, "point", "m", note);
    }
    sc.probes.push_back(ps);
  }
  return sc;
}

}  // namespace

Scene read_scene_string(const std::string& text, const std::string& name_for_errors,
                        const std::vector<std::string>& overrides) {
  const std::string file = name_for_errors.empty() ? std::string("<string>") : name_for_errors;
  toml::table doc;
  try {
    doc = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw SceneError(file, static_cast<int>(e.source().begin.line), "",
                     "TOML syntax error: " + std::string(e.description()));
  }
  for (const auto& o : overrides) apply_override(doc, o);

  fs::path dir = fs::path(file).parent_path();
  if (dir.empty()) dir = ".";
  Reader reader(file, dir);
  Scene sc = reader.convert(doc);
  sc.file = file;
  sc.directory = dir.string();
  std::ostringstream os;
  os << doc << "\n";
  sc.effective_toml = os.str();
  return sc;
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw SceneError(path, 0, "", "no such scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, "", "cannot read the scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return read_scene_string(ss.str(), path, overrides);
}

}  // namespace breach
