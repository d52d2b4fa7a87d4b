#include "coupling/checkpoint_file.h"

#include <H5Cpp.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace isphbs {
namespace {

constexpr const char* format_name = "isphbs checkpoint";
constexpr std::int64_t format_version = 1;

bool has(const H5::H5Location& where, const std::string& name) {
  return H5Lexists(where.getId(), name.c_str(), H5P_DEFAULT) > 0;
}

// --- writing -------------------------------------------------------------------------

/// rows × cols values, row-major; cols == 1 gives a rank-1 dataset.
template <class T>
void put_table(H5::Group& g, const std::string& name, const T* data, hsize_t rows, hsize_t cols,
               const H5::PredType& file_type, const H5::PredType& memory_type) {
  const hsize_t dims[2] = {rows, cols};
  H5::DataSet d = g.createDataSet(name, file_type, H5::DataSpace(cols == 1 ? 1 : 2, dims));
  if (rows * cols > 0) d.write(data, memory_type);  // an empty buffer is not a valid pointer
}

void put(H5::Group& g, const std::string& name, const std::vector<double>& v, hsize_t cols = 1) {
  put_table(g, name, v.data(), cols > 0 ? v.size() / cols : 0, cols, H5::PredType::IEEE_F64LE,
            H5::PredType::NATIVE_DOUBLE);
}

void put(H5::Group& g, const std::string& name, const std::vector<Vec2>& v) {
  std::vector<double> xy;
  xy.reserve(2 * v.size());
  for (const Vec2& p : v) xy.insert(xy.end(), {p.x(), p.y()});
  put_table(g, name, xy.data(), v.size(), 2, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE);
}

void put(H5::Group& g, const std::string& name, const Eigen::VectorXd& v) {
  put(g, name, std::vector<double>(v.data(), v.data() + v.size()));
}

/// A matrix row-major, as h5py and numpy read it.
void put(H5::Group& g, const std::string& name, const Eigen::MatrixXd& m) {
  std::vector<double> rows;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index k = 0; k < m.cols(); ++k) rows.push_back(m(r, k));
  put_table(g, name, rows.data(), static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(std::max<Eigen::Index>(m.cols(), 0)),
            H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE);
}

template <class Int>
void put_ints(H5::Group& g, const std::string& name, const std::vector<Int>& v) {
  std::vector<std::int64_t> wide(v.begin(), v.end());
  put_table(g, name, wide.data(), wide.size(), 1, H5::PredType::STD_I64LE, H5::PredType::NATIVE_INT64);
}

void put_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v) {
  std::size_t width = 1;
  for (const std::string& s : v) width = std::max(width, s.size());
  std::vector<char> padded(v.size() * width, '\0');
  for (std::size_t k = 0; k < v.size(); ++k) std::memcpy(padded.data() + k * width, v[k].data(), v[k].size());
  H5::StrType type(H5::PredType::C_S1, width);
  type.setStrpad(H5T_STR_NULLPAD);
  const hsize_t dims[1] = {v.size()};
  H5::DataSet d = g.createDataSet(name, type, H5::DataSpace(1, dims));
  if (!v.empty()) d.write(padded.data(), type);
}

void put_attr(H5::H5Object& o, const std::string& name, double value) {
  o.createAttribute(name, H5::PredType::IEEE_F64LE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_DOUBLE, &value);
}

void put_attr(H5::H5Object& o, const std::string& name, std::int64_t value) {
  o.createAttribute(name, H5::PredType::STD_I64LE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT64, &value);
}

void put_attr(H5::H5Object& o, const std::string& name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(value.size(), 1));
  o.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

std::vector<std::int64_t> kinds_of(const ParticleSet& ps) {
  std::vector<std::int64_t> k(ps.kind.size());
  std::transform(ps.kind.begin(), ps.kind.end(), k.begin(), [](Kind x) { return static_cast<std::int64_t>(x); });
  return k;
}

void write_particles(H5::Group g, const ParticleSet& ps) {
  put(g, "position", ps.position);
  put(g, "velocity", ps.velocity);
  put(g, "pressure", ps.pressure);
  put_ints(g, "kind", kinds_of(ps));
  put_ints(g, "body", ps.body);
  put_ints(g, "free_surface", ps.free_surface);
  put(g, "pressure_gradient", ps.pressure_gradient);
  put(g, "normal", ps.normal);
  put(g, "area", ps.area);
  put(g, "acceleration", ps.acceleration);
  put_ints(g, "wall_of", ps.wall_of);
  put(g, "local", ps.local);
  put(g, "local_normal", ps.local_normal);
  put(g, "surface_offset", ps.surface_offset);
}

void write_run(H5::Group g, const RunState& r, const PhaseTimes& times) {
  put_attr(g, "t", r.t);
  put_attr(g, "next_output", std::int64_t{r.next_output});
  put_attr(g, "next_checkpoint", std::int64_t{r.next_checkpoint});
  put_attr(g, "next_gauge", std::int64_t{r.next_gauge});
  put_attr(g, "max_speed", r.max_speed);
  put_attr(g, "max_accel", r.max_accel);
  put_attr(g, "last_coupling_iterations", std::int64_t{r.last_coupling_iterations});
  put_attr(g, "area0", r.area0);
  put_attr(g, "energy0", r.energy0);
  put_attr(g, "fluid0", static_cast<std::int64_t>(r.fluid0));
  put_attr(g, "wall_seconds_before", r.wall_seconds_before);
  put_attr(g, "checkpoint_seconds", r.checkpoint_seconds);
  const StepStats& s = r.stats;
  put_attr(g, "steps", std::int64_t{s.steps});
  put_attr(g, "ppe_iterations", std::int64_t{s.ppe_iterations});
  put_attr(g, "ppe_iterations_max", std::int64_t{s.ppe_iterations_max});
  put_attr(g, "ppe_failures", std::int64_t{s.ppe_failures});
  put_attr(g, "direct_fallbacks", std::int64_t{s.direct_fallbacks});
  put_attr(g, "dt_min", s.dt_min);
  put_attr(g, "dt_sum", s.dt_sum);
  put_attr(g, "lost", std::int64_t{s.lost});
  std::vector<std::string> limit_names;
  std::vector<long> limit_counts;
  for (const auto& [name, count] : s.limit_count) {
    limit_names.push_back(name);
    limit_counts.push_back(count);
  }
  put_strings(g, "limit_names", limit_names);
  put_ints(g, "limit_counts", limit_counts);
  put_attr(g, "coupling_iterations", std::int64_t{r.coupling.iterations});
  put_attr(g, "coupling_unconverged", std::int64_t{r.coupling.unconverged});
  put_attr(g, "coupling_extra_solves", std::int64_t{r.coupling.extra_solves});
  put_attr(g, "coupling_ppe_iterations", std::int64_t{r.coupling.ppe_iterations});
  std::vector<double> extremes;
  for (const BodyExtremes& e : r.extremes)
    extremes.insert(extremes.end(), {e.min_disp.x(), e.min_disp.y(), e.max_disp.x(), e.max_disp.y(), e.min_rot, e.max_rot});
  put(g, "extremes", extremes, 6);
  put(g, "fluid_times", std::vector<double>{times.neighbours, times.operators, times.ppe_assembly, times.ppe_solve, times.rest});

  H5::Group rec = g.createGroup("recorded");
  std::vector<std::string> names;
  std::vector<std::int64_t> counts;
  std::vector<double> time, value;
  for (const auto& [name, series] : r.recorded.series) {
    names.push_back(name);
    counts.push_back(static_cast<std::int64_t>(series.size()));
    for (const auto& [t, v] : series) {
      time.push_back(t);
      value.push_back(v);
    }
  }
  put_strings(rec, "names", names);
  put_ints(rec, "counts", counts);
  put(rec, "time", time);
  put(rec, "value", value);
}

void write_bodies(H5::Group g, const Checkpoint& c) {
  put_strings(g, "names", c.body_names);
  std::vector<std::int64_t> sizes;
  std::vector<double> states;
  for (const SavedState& s : c.body_states) {
    sizes.push_back(static_cast<std::int64_t>(s.values.size()));
    states.insert(states.end(), s.values.begin(), s.values.end());
  }
  put_ints(g, "state_sizes", sizes);
  put(g, "states", states);
  put_attr(g, "has_world", std::int64_t{c.has_world});
  put(g, "world", c.world_state.values);
}

void write_coupling(H5::Group g, const CouplingState& s) {
  std::vector<double> loads;
  for (const BodyLoad& l : s.loads) loads.insert(loads.end(), {l.force.x(), l.force.y(), l.moment});
  put(g, "loads", loads, 3);
  put(g, "added_mass", s.added_mass);
  put(g, "added_mass_pose", s.added_mass_pose);
  put(g, "last_acceleration", s.last_acceleration);
  put(g, "last_change", s.last_change);
  put_attr(g, "steps", std::int64_t{s.steps});
  put_attr(g, "added_mass_age", std::int64_t{s.added_mass_age});
  put_attr(g, "growing_oscillation", std::int64_t{s.growing_oscillation});
  put_attr(g, "warned_added_mass", std::int64_t{s.warned_added_mass});
}

/// Data and metadata on the disk before the rename makes them the checkpoint.
void sync_to_disk(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;  // best effort: a kill (not a power cut) needs only the close
  ::fsync(fd);
  ::close(fd);
}

// --- reading -------------------------------------------------------------------------

/// Reads one checkpoint file; every missing or misshapen item is a CheckpointError naming
/// the file and the item.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(file_ + ": " + what);
  }

  H5::Group group(const H5::Group& parent, const std::string& name, const std::string& path) const {
    if (!has(parent, name)) fail("no " + path + " (not an isphbs checkpoint of format version 1)");
    return parent.openGroup(name);
  }

  struct Table {
    hsize_t rows = 0, cols = 1;
  };

  Table shape(const H5::DataSet& d, const std::string& path) const {
    const H5::DataSpace space = d.getSpace();
    const int rank = space.getSimpleExtentNdims();
    if (rank < 1 || rank > 2) fail(path + " has rank " + std::to_string(rank));
    hsize_t dims[2] = {0, 1};
    space.getSimpleExtentDims(dims);
    return {dims[0], rank == 2 ? dims[1] : 1};
  }

  H5::DataSet dataset(const H5::Group& g, const std::string& name, const std::string& path) const {
    if (!has(g, name)) fail("no " + path);
    return g.openDataSet(name);
  }

  /// Values row-major; `cols` 0 accepts any width (returned in `width`).
  std::vector<double> doubles(const H5::Group& g, const std::string& name, const std::string& path,
                              hsize_t cols = 1, hsize_t* width = nullptr) const {
    const H5::DataSet d = dataset(g, name, path);
    const Table t = shape(d, path);
    if (cols != 0 && t.cols != cols) fail(path + " has " + std::to_string(t.cols) + " columns, expected " + std::to_string(cols));
    if (width) *width = t.cols;
    std::vector<double> v(t.rows * t.cols);
    if (!v.empty()) d.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  }

  std::vector<Vec2> vectors(const H5::Group& g, const std::string& name, const std::string& path) const {
    const std::vector<double> xy = doubles(g, name, path, 2);
    std::vector<Vec2> v(xy.size() / 2);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec2(xy[2 * i], xy[2 * i + 1]);
    return v;
  }

  std::vector<std::int64_t> ints(const H5::Group& g, const std::string& name, const std::string& path) const {
    const H5::DataSet d = dataset(g, name, path);
    const Table t = shape(d, path);
    if (t.cols != 1) fail(path + " is not a list");
    std::vector<std::int64_t> v(t.rows);
    if (!v.empty()) d.read(v.data(), H5::PredType::NATIVE_INT64);
    return v;
  }

  std::vector<std::string> strings(const H5::Group& g, const std::string& name, const std::string& path) const {
    const H5::DataSet d = dataset(g, name, path);
    if (d.getTypeClass() != H5T_STRING) fail(path + " is not text");
    const Table t = shape(d, path);
    const H5::StrType type = d.getStrType();
    const std::size_t width = type.getSize();
    std::vector<char> padded(t.rows * width);
    if (!padded.empty()) d.read(padded.data(), type);
    std::vector<std::string> v;
    for (std::size_t k = 0; k < t.rows; ++k) {
      const char* at = padded.data() + k * width;
      v.emplace_back(at, strnlen(at, width));
    }
    return v;
  }

  H5::Attribute attribute(const H5::H5Object& o, const std::string& name, const std::string& path) const {
    if (!o.attrExists(name)) fail("no attribute " + path);
    return o.openAttribute(name);
  }
  double real(const H5::H5Object& o, const std::string& name, const std::string& path) const {
    double v = 0.0;
    attribute(o, name, path).read(H5::PredType::NATIVE_DOUBLE, &v);
    return v;
  }
  std::int64_t integer(const H5::H5Object& o, const std::string& name, const std::string& path) const {
    std::int64_t v = 0;
    attribute(o, name, path).read(H5::PredType::NATIVE_INT64, &v);
    return v;
  }
  std::string text(const H5::H5Object& o, const std::string& name, const std::string& path) const {
    const H5::Attribute a = attribute(o, name, path);
    if (a.getTypeClass() != H5T_STRING) fail(path + " is not text");
    std::string v;
    a.read(a.getStrType(), v);
    return v.substr(0, strnlen(v.c_str(), v.size()));
  }

 private:
  std::string file_;
};

ParticleSet read_particles(const Reader& in, const H5::Group& g) {
  ParticleSet ps;
  const std::string at = "/particles/";
  ps.position = in.vectors(g, "position", at + "position");
  ps.velocity = in.vectors(g, "velocity", at + "velocity");
  ps.pressure = in.doubles(g, "pressure", at + "pressure");
  for (std::int64_t k : in.ints(g, "kind", at + "kind")) {
    if (k < 0 || k > static_cast<std::int64_t>(Kind::body_dummy)) in.fail(at + "kind holds " + std::to_string(k));
    ps.kind.push_back(static_cast<Kind>(k));
  }
  for (std::int64_t b : in.ints(g, "body", at + "body")) ps.body.push_back(static_cast<int>(b));
  for (std::int64_t f : in.ints(g, "free_surface", at + "free_surface")) ps.free_surface.push_back(f != 0);
  ps.pressure_gradient = in.vectors(g, "pressure_gradient", at + "pressure_gradient");
  ps.normal = in.vectors(g, "normal", at + "normal");
  ps.area = in.doubles(g, "area", at + "area");
  ps.acceleration = in.vectors(g, "acceleration", at + "acceleration");
  for (std::int64_t w : in.ints(g, "wall_of", at + "wall_of")) ps.wall_of.push_back(static_cast<int>(w));
  ps.local = in.vectors(g, "local", at + "local");
  ps.local_normal = in.vectors(g, "local_normal", at + "local_normal");
  // Written since fluid.wall_layout (method.md 15c); before it every wall stood on its surface.
  ps.surface_offset = has(g, "surface_offset") ? in.vectors(g, "surface_offset", at + "surface_offset")
                                               : std::vector<Vec2>(ps.position.size(), Vec2::Zero());
  return ps;
}

void read_run(const Reader& in, const H5::Group& g, RunState& r, PhaseTimes& times) {
  const auto attr = [&](const char* name) { return "/run." + std::string(name); };
  r.t = in.real(g, "t", attr("t"));
  r.next_output = in.integer(g, "next_output", attr("next_output"));
  r.next_checkpoint = in.integer(g, "next_checkpoint", attr("next_checkpoint"));
  // Absent from the checkpoints of an isphbs before output.gauge_interval, whose cases
  // cannot have the key: their gauges follow the snapshots, and the index is not read.
  if (g.attrExists("next_gauge")) r.next_gauge = in.integer(g, "next_gauge", attr("next_gauge"));
  r.max_speed = in.real(g, "max_speed", attr("max_speed"));
  r.max_accel = in.real(g, "max_accel", attr("max_accel"));
  r.last_coupling_iterations = static_cast<int>(in.integer(g, "last_coupling_iterations", attr("last_coupling_iterations")));
  r.area0 = in.real(g, "area0", attr("area0"));
  r.energy0 = in.real(g, "energy0", attr("energy0"));
  r.fluid0 = static_cast<std::size_t>(in.integer(g, "fluid0", attr("fluid0")));
  r.wall_seconds_before = in.real(g, "wall_seconds_before", attr("wall_seconds_before"));
  r.checkpoint_seconds = in.real(g, "checkpoint_seconds", attr("checkpoint_seconds"));
  StepStats& s = r.stats;
  s.steps = in.integer(g, "steps", attr("steps"));
  s.ppe_iterations = in.integer(g, "ppe_iterations", attr("ppe_iterations"));
  s.ppe_iterations_max = static_cast<int>(in.integer(g, "ppe_iterations_max", attr("ppe_iterations_max")));
  s.ppe_failures = static_cast<int>(in.integer(g, "ppe_failures", attr("ppe_failures")));
  s.direct_fallbacks = static_cast<int>(in.integer(g, "direct_fallbacks", attr("direct_fallbacks")));
  s.dt_min = in.real(g, "dt_min", attr("dt_min"));
  s.dt_sum = in.real(g, "dt_sum", attr("dt_sum"));
  s.lost = in.integer(g, "lost", attr("lost"));
  const std::vector<std::string> limit_names = in.strings(g, "limit_names", "/run/limit_names");
  const std::vector<std::int64_t> limit_counts = in.ints(g, "limit_counts", "/run/limit_counts");
  if (limit_names.size() != limit_counts.size()) in.fail("/run/limit_names and limit_counts differ in length");
  for (std::size_t k = 0; k < limit_names.size(); ++k) s.limit_count[limit_names[k]] = limit_counts[k];
  r.coupling.iterations = in.integer(g, "coupling_iterations", attr("coupling_iterations"));
  r.coupling.unconverged = in.integer(g, "coupling_unconverged", attr("coupling_unconverged"));
  r.coupling.extra_solves = in.integer(g, "coupling_extra_solves", attr("coupling_extra_solves"));
  r.coupling.ppe_iterations = in.integer(g, "coupling_ppe_iterations", attr("coupling_ppe_iterations"));
  const std::vector<double> e = in.doubles(g, "extremes", "/run/extremes", 6);
  for (std::size_t k = 0; k + 6 <= e.size(); k += 6)
    r.extremes.push_back(BodyExtremes{Vec2(e[k], e[k + 1]), Vec2(e[k + 2], e[k + 3]), e[k + 4], e[k + 5]});
  const std::vector<double> ft = in.doubles(g, "fluid_times", "/run/fluid_times");
  if (ft.size() != 5) in.fail("/run/fluid_times has " + std::to_string(ft.size()) + " values, expected 5");
  times = PhaseTimes{ft[0], ft[1], ft[2], ft[3], ft[4]};

  const H5::Group rec = in.group(g, "recorded", "/run/recorded");
  const std::vector<std::string> names = in.strings(rec, "names", "/run/recorded/names");
  const std::vector<std::int64_t> counts = in.ints(rec, "counts", "/run/recorded/counts");
  const std::vector<double> time = in.doubles(rec, "time", "/run/recorded/time");
  const std::vector<double> value = in.doubles(rec, "value", "/run/recorded/value");
  if (names.size() != counts.size() || time.size() != value.size())
    in.fail("/run/recorded: names and counts, or time and value, differ in length");
  std::size_t at = 0;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (counts[k] < 0 || at + static_cast<std::size_t>(counts[k]) > time.size()) in.fail("/run/recorded/counts exceed the samples");
    auto& series = r.recorded.series[names[k]];
    for (std::int64_t m = 0; m < counts[k]; ++m, ++at) series.emplace_back(time[at], value[at]);
  }
  if (at != time.size()) in.fail("/run/recorded holds samples no series counts");
}

void read_bodies(const Reader& in, const H5::Group& g, Checkpoint& c) {
  c.body_names = in.strings(g, "names", "/bodies/names");
  const std::vector<std::int64_t> sizes = in.ints(g, "state_sizes", "/bodies/state_sizes");
  const std::vector<double> states = in.doubles(g, "states", "/bodies/states");
  if (sizes.size() != c.body_names.size()) in.fail("/bodies/state_sizes does not have one entry per body");
  std::size_t at = 0;
  for (std::int64_t n : sizes) {
    if (n < 0 || at + static_cast<std::size_t>(n) > states.size()) in.fail("/bodies/state_sizes exceed the states");
    c.body_states.push_back(SavedState{std::vector<double>(states.begin() + static_cast<std::ptrdiff_t>(at),
                                                           states.begin() + static_cast<std::ptrdiff_t>(at + n))});
    at += static_cast<std::size_t>(n);
  }
  if (at != states.size()) in.fail("/bodies/states holds values no body counts");
  c.has_world = in.integer(g, "has_world", "/bodies.has_world") != 0;
  c.world_state.values = in.doubles(g, "world", "/bodies/world");
}

void read_coupling(const Reader& in, const H5::Group& g, CouplingState& s) {
  const std::vector<double> loads = in.doubles(g, "loads", "/coupling/loads", 3);
  for (std::size_t k = 0; k + 3 <= loads.size(); k += 3)
    s.loads.push_back(BodyLoad{Vec2(loads[k], loads[k + 1]), loads[k + 2]});
  hsize_t width = 0;
  const std::vector<double> m = in.doubles(g, "added_mass", "/coupling/added_mass", 0, &width);
  const auto n = static_cast<Eigen::Index>(width);
  if (static_cast<hsize_t>(n) * static_cast<hsize_t>(n) != m.size()) in.fail("/coupling/added_mass is not square");
  s.added_mass.resize(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index k = 0; k < n; ++k) s.added_mass(r, k) = m[static_cast<std::size_t>(r * n + k)];
  s.added_mass_pose = in.vectors(g, "added_mass_pose", "/coupling/added_mass_pose");
  const std::vector<double> a = in.doubles(g, "last_acceleration", "/coupling/last_acceleration");
  const std::vector<double> d = in.doubles(g, "last_change", "/coupling/last_change");
  s.last_acceleration = Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.size()));
  s.last_change = Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
  s.steps = in.integer(g, "steps", "/coupling.steps");
  s.added_mass_age = in.integer(g, "added_mass_age", "/coupling.added_mass_age");
  s.growing_oscillation = static_cast<int>(in.integer(g, "growing_oscillation", "/coupling.growing_oscillation"));
  s.warned_added_mass = in.integer(g, "warned_added_mass", "/coupling.warned_added_mass") != 0;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  try {
    H5::FileAccPropList access;
    access.setFileLocking(false, true);  // as particles.h5: readers may look while a run goes on
    H5::H5File h5(temporary.string(), H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
    put_attr(h5, "format", std::string(format_name));
    put_attr(h5, "format_version", format_version);
    put_attr(h5, "isphbs_version", c.program_version);
    put_attr(h5, "case_name", c.case_name);
    put_attr(h5, "time", c.run.t);
    put_attr(h5, "steps", std::int64_t{c.run.stats.steps});
    put_attr(h5, "time_end", c.time_end);
    put_strings(h5, "case_yaml", {c.case_yaml});
    write_particles(h5.createGroup("particles"), c.particles);
    write_run(h5.createGroup("run"), c.run, c.fluid_times);
    write_bodies(h5.createGroup("bodies"), c);
    write_coupling(h5.createGroup("coupling"), c.coupling);
    if (c.has_paddle) {
      H5::Group paddle = h5.createGroup("paddle");
      put_ints(paddle, "particles", c.paddle_particles);
    }
    H5::Group warnings = h5.createGroup("warnings");
    put_strings(warnings, "text", c.warnings);
    h5.close();
  } catch (const H5::Exception& error) {
    throw std::runtime_error(temporary.string() + ": " + error.getDetailMsg());
  }
  sync_to_disk(temporary, false);
  std::filesystem::rename(temporary, file);
  sync_to_disk(file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path(), true);
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  const Reader in(file.string());
  if (!std::filesystem::is_regular_file(file)) in.fail("no such file");
  H5::Exception::dontPrint();  // errors become CheckpointErrors, not a stack dump on stderr
  Checkpoint c;
  try {
    if (!H5::H5File::isHdf5(file.string())) in.fail("not an HDF5 file");
    H5::FileAccPropList access;
    access.setFileLocking(false, true);
    const H5::H5File h5(file.string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, access);
    if (!h5.attrExists("format") || in.text(h5, "format", "format") != format_name) in.fail("not an isphbs checkpoint");
    const std::int64_t version = in.integer(h5, "format_version", "format_version");
    if (version != format_version)
      in.fail("checkpoint format version " + std::to_string(version) + ", this isphbs reads version " +
              std::to_string(format_version));
    c.program_version = in.text(h5, "isphbs_version", "isphbs_version");
    c.case_name = in.text(h5, "case_name", "case_name");
    c.time_end = in.real(h5, "time_end", "time_end");
    const std::vector<std::string> yaml = in.strings(h5, "case_yaml", "/case_yaml");
    if (yaml.size() != 1) in.fail("/case_yaml does not hold one case");
    c.case_yaml = yaml.front();
    c.particles = read_particles(in, in.group(h5, "particles", "/particles"));
    read_run(in, in.group(h5, "run", "/run"), c.run, c.fluid_times);
    read_bodies(in, in.group(h5, "bodies", "/bodies"), c);
    read_coupling(in, in.group(h5, "coupling", "/coupling"), c.coupling);
    c.has_paddle = has(h5, "paddle");
    if (c.has_paddle)
      for (std::int64_t i : in.ints(in.group(h5, "paddle", "/paddle"), "particles", "/paddle/particles")) {
        if (i < 0) in.fail("/paddle/particles holds a negative index");
        c.paddle_particles.push_back(static_cast<std::size_t>(i));
      }
    c.warnings = in.strings(in.group(h5, "warnings", "/warnings"), "text", "/warnings/text");
  } catch (const H5::Exception& error) {
    in.fail("unreadable (" + error.getDetailMsg() + ")");
  }
  return c;
}

}  // namespace isphbs
