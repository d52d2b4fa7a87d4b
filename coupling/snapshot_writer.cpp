#include "coupling/snapshot_writer.h"

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace isphbs {

struct SnapshotWriter::Hdf5 {
  H5::H5File file;
};

namespace {

/// How one per-particle field is stored in particles.h5 and declared in particles.xdmf.
struct FieldLayout {
  std::string_view name;       ///< dataset name = ParticleSet member = output.fields entry
  int columns;                 ///< 1: N values, 2: N×2
  std::string_view xdmf_type;  ///< XDMF NumberType
  int precision;               ///< bytes per value
  std::string_view attribute;  ///< XDMF AttributeType
};

// Every dataset but position, in canonical order: the order of datasets in a snapshot
// group and of attributes in particles.xdmf, whatever order output.fields lists them in.
constexpr std::array<FieldLayout, 6> kFields{{
    {"kind", 1, "Int", 4, "Scalar"},
    {"body", 1, "Int", 4, "Scalar"},
    {"velocity", 2, "Float", 8, "Vector"},
    {"pressure", 1, "Float", 8, "Scalar"},
    {"free_surface", 1, "UChar", 1, "Scalar"},
    {"normal", 2, "Float", 8, "Vector"},
}};

bool always_written(std::string_view name) {
  return name == "position" || name == "kind" || name == "body";
}

const FieldLayout& layout_of(std::string_view name) {
  return *std::find_if(kFields.begin(), kFields.end(),
                       [&](const FieldLayout& f) { return f.name == name; });
}

std::string group_name(std::size_t number) {
  char text[32];
  std::snprintf(text, sizeof text, "%06zu", number);
  return text;
}

/// Shortest decimal text that reads back as the same double.
std::string exact_text(double value) {
  std::array<char, 32> text;
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  return {text.data(), end};
}

/// One contiguous dataset of `rows` × `columns` values; columns == 1 gives a rank-1 dataset.
void write_dataset(H5::Group& group, std::string_view name, const void* data, hsize_t rows,
                   hsize_t columns, const H5::PredType& file_type,
                   const H5::PredType& memory_type) {
  const hsize_t dims[2] = {rows, columns};
  const H5::DataSpace space(columns == 1 ? 1 : 2, dims);
  H5::DataSet dataset = group.createDataSet(std::string(name), file_type, space);
  if (rows > 0) dataset.write(data, memory_type);  // an empty buffer is not a valid pointer
}

void write_doubles(H5::Group& group, std::string_view name, const std::vector<double>& values) {
  write_dataset(group, name, values.data(), values.size(), 1, H5::PredType::IEEE_F64LE,
                H5::PredType::NATIVE_DOUBLE);
}

void write_vectors(H5::Group& group, std::string_view name, const std::vector<Vec2>& values) {
  std::vector<double> xy;  // row-major N×2, the layout the contract fixes
  xy.reserve(2 * values.size());
  for (const Vec2& v : values) xy.insert(xy.end(), {v.x(), v.y()});
  write_dataset(group, name, xy.data(), values.size(), 2, H5::PredType::IEEE_F64LE,
                H5::PredType::NATIVE_DOUBLE);
}

void write_int32(H5::Group& group, std::string_view name, const std::vector<std::int32_t>& values) {
  write_dataset(group, name, values.data(), values.size(), 1, H5::PredType::STD_I32LE,
                H5::PredType::NATIVE_INT32);
}

void write_field(H5::Group& group, std::string_view name, const ParticleSet& particles) {
  if (name == "kind") {
    std::vector<std::int32_t> kind(particles.kind.size());
    std::transform(particles.kind.begin(), particles.kind.end(), kind.begin(),
                   [](Kind k) { return static_cast<std::int32_t>(k); });
    write_int32(group, name, kind);
  } else if (name == "body") {
    write_int32(group, name,
                std::vector<std::int32_t>(particles.body.begin(), particles.body.end()));
  } else if (name == "velocity") {
    write_vectors(group, name, particles.velocity);
  } else if (name == "pressure") {
    write_doubles(group, name, particles.pressure);
  } else if (name == "free_surface") {
    write_dataset(group, name, particles.free_surface.data(), particles.free_surface.size(), 1,
                  H5::PredType::STD_U8LE, H5::PredType::NATIVE_UINT8);
  } else if (name == "normal") {
    write_vectors(group, name, particles.normal);
  }
}

std::size_t field_size(std::string_view name, const ParticleSet& p) {
  if (name == "kind") return p.kind.size();
  if (name == "body") return p.body.size();
  if (name == "velocity") return p.velocity.size();
  if (name == "pressure") return p.pressure.size();
  if (name == "free_surface") return p.free_surface.size();
  return p.normal.size();
}

bool link_exists(const H5::H5Location& where, const std::string& name) {
  return H5Lexists(where.getId(), name.c_str(), H5P_DEFAULT) > 0;
}

/// The point cells of an N-particle grid, spelled out because ParaView's Xdmf3 readers
/// build no cells for a Polyvertex topology without a connectivity DataItem (points but
/// nothing drawn; checked with ParaView 5.11). One dataset serves every snapshot of size N.
void ensure_vertex_ids(H5::H5File& file, std::size_t count) {
  const std::string name = "vertex_ids_" + std::to_string(count);
  H5::Group xdmf = file.openGroup("/xdmf");
  if (link_exists(xdmf, name)) return;
  std::vector<std::int32_t> ids(count);
  std::iota(ids.begin(), ids.end(), 0);
  write_int32(xdmf, name, ids);
}

[[noreturn]] void rethrow(const std::filesystem::path& path, const H5::Exception& error) {
  throw std::runtime_error(path.string() + ": " + error.getDetailMsg());
}

}  // namespace

SnapshotWriter::SnapshotWriter(const std::filesystem::path& directory,
                               const std::vector<std::string>& fields, Mode mode)
    : h5_path_(directory / "particles.h5"), xdmf_path_(directory / "particles.xdmf") {
  for (const std::string& name : fields) {
    const bool known =
        always_written(name) || std::any_of(kFields.begin(), kFields.end(),
                                            [&](const FieldLayout& f) { return f.name == name; });
    if (!known)
      throw std::invalid_argument("output.fields: unknown field '" + name +
                                  "' (known: velocity, pressure, free_surface, normal, kind, "
                                  "body, position)");
  }
  for (const FieldLayout& f : kFields)
    if (!always_written(f.name) && std::find(fields.begin(), fields.end(), f.name) != fields.end())
      optional_fields_.emplace_back(f.name);

  if (!std::filesystem::is_directory(directory))
    throw std::runtime_error("snapshot output: '" + directory.string() +
                             "' is not an existing directory");
  try {
    const bool reopen = mode == Mode::append && std::filesystem::exists(h5_path_);
    // HDF5 1.10 locks a file it writes, so that h5py or ParaView cannot even open it until
    // the run ends. Without the lock they can watch a run as it goes: every snapshot is
    // flushed whole, so a reader sees the file as of some earlier snapshot (at worst, one
    // opening during a write fails and has to try again).
    H5::FileAccPropList access;
    access.setFileLocking(false, true);
    // The file stays open for the whole run. HDF5 keeps every object it has seen in its
    // metadata cache, about 35 kB of native headers per snapshot (measured with heaptrack on
    // the soak case): resident memory grew with the run's length. The snapshot groups and
    // datasets are written once and closed, so their metadata can leave the cache then.
    if (H5Pset_evict_on_close(access.getId(), true) < 0)
      throw std::runtime_error(h5_path_.string() + ": HDF5 refused evict-on-close");
    h5_ = std::make_unique<Hdf5>(
        Hdf5{H5::H5File(h5_path_.string(), reopen ? H5F_ACC_RDWR : H5F_ACC_TRUNC,
                        H5::FileCreatPropList::DEFAULT, access)});
    if (reopen) {
      read_index();
    } else {
      h5_->file.createGroup("/snapshots");
    }
    if (!link_exists(h5_->file, "xdmf")) h5_->file.createGroup("/xdmf");
    h5_->file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& error) {
    rethrow(h5_path_, error);
  }
  write_xdmf();  // a run killed before its first snapshot still leaves a valid, empty series
}

SnapshotWriter::~SnapshotWriter() = default;

void SnapshotWriter::read_index() {
  if (!link_exists(h5_->file, "snapshots"))
    throw std::runtime_error(h5_path_.string() + ": no /snapshots group, not a particles file");
  H5::Group snapshots = h5_->file.openGroup("/snapshots");

  std::vector<std::string> names;
  for (hsize_t i = 0; i < snapshots.getNumObjs(); ++i) {
    std::string name = snapshots.getObjnameByIdx(i);
    if (!name.empty() &&
        std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
      names.push_back(std::move(name));
  }
  // Numeric order; zero padding makes it the string order among names of equal length.
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });

  for (const std::string& name : names) {
    H5::Group group = snapshots.openGroup(name);
    if (!group.attrExists("time") || !link_exists(group, "position")) {
      // Cut short by a kill before the flush that completes a snapshot: not one.
      group.close();
      snapshots.unlink(name);
      continue;
    }
    Entry entry{name, 0.0, 0, {}};
    group.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &entry.time);
    hsize_t dims[2] = {0, 0};
    group.openDataSet("position").getSpace().getSimpleExtentDims(dims);
    entry.count = dims[0];
    for (const FieldLayout& f : kFields)
      if (link_exists(group, std::string(f.name))) entry.fields.emplace_back(f.name);
    index_.push_back(std::move(entry));
  }
  next_number_ = index_.empty() ? 0 : std::stoull(index_.back().group) + 1;
}

void SnapshotWriter::discard_after(double time) {
  const auto later = [&](const Entry& e) { return e.time > time; };
  try {
    for (const Entry& e : index_)
      if (later(e)) h5_->file.unlink("/snapshots/" + e.group);
    h5_->file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& error) {
    rethrow(h5_path_, error);
  }
  std::erase_if(index_, later);
  next_number_ = index_.empty() ? 0 : std::stoull(index_.back().group) + 1;
  write_xdmf();
}

std::size_t SnapshotWriter::write(double time, const ParticleSet& particles) {
  const std::size_t count = particles.size();
  Entry entry{group_name(next_number_), time, count, {"kind", "body"}};
  entry.fields.insert(entry.fields.end(), optional_fields_.begin(), optional_fields_.end());
  for (const std::string& name : entry.fields)
    if (field_size(name, particles) != count)
      throw std::invalid_argument("snapshot: ParticleSet::" + name + " has " +
                                  std::to_string(field_size(name, particles)) +
                                  " entries, position has " + std::to_string(count));
  try {
    H5::Group group = h5_->file.createGroup("/snapshots/" + entry.group);
    const H5::DataSpace scalar(H5S_SCALAR);
    group.createAttribute("time", H5::PredType::IEEE_F64LE, scalar)
        .write(H5::PredType::NATIVE_DOUBLE, &time);
    write_vectors(group, "position", particles.position);
    for (const std::string& name : entry.fields) write_field(group, name, particles);
    ensure_vertex_ids(h5_->file, count);
    // Pushes data and metadata to disk: a later kill cannot take this snapshot with it.
    h5_->file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& error) {
    rethrow(h5_path_, error);
  }
  index_.push_back(std::move(entry));
  write_xdmf();
  return next_number_++;
}

// particles.xdmf, XDMF 3: a Temporal collection with one Uniform Polyvertex grid per snapshot,
// every DataItem a reference into particles.h5 (by relative name, so the run directory can
// be moved). The file is small and rewritten whole after each snapshot; writing a temporary
// and renaming it over the old one means a reader or a kill never sees half a file.
//
// Geometry is GeometryType="XY" on the N×2 position dataset; ParaView pads it to 3D points
// with z = 0. The 2D vectors (velocity, normal) are declared as what they are,
// AttributeType="Vector" with Dimensions "N 2", rather than as 3-component data: that would
// need a zero third column in the file (the contract fixes N×2) or a JOIN Function over
// hyperslabs, which not every reader evaluates. Checked with ParaView 5.11's three readers
// (pvbatch): "XDMF Reader" widens them to 3 components with z = 0 and makes velocity the
// active vectors, ready for Glyph; Xdmf3ReaderS/T give 2-component arrays, which colour by
// magnitude or component but are not the active vectors. All three give N points, N
// vertex cells and every array at each of the snapshot times.
void SnapshotWriter::write_xdmf() const {
  const std::string h5_name = h5_path_.filename().string();
  std::ostringstream xml;
  const auto data_item = [&](const std::string& dims, std::string_view type, int precision,
                             const std::string& dataset) {
    xml << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type
        << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5_name << ':' << dataset
        << "</DataItem>\n";
  };

  xml << "<?xml version=\"1.0\" ?>\n"
         "<!-- isphbs particle snapshots: the data is in "
      << h5_name
      << ", this file indexes it for ParaView -->\n"
         "<Xdmf Version=\"3.0\">\n"
         "  <Domain>\n"
         "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : index_) {
    const std::string n = std::to_string(e.count), n2 = n + " 2";
    const std::string group = "/snapshots/" + e.group + "/";
    xml << "      <Grid Name=\"snapshot_" << e.group << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << exact_text(e.time) << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\">\n";
    data_item(n, "Int", 4, "/xdmf/vertex_ids_" + n);
    xml << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XY\">\n";
    data_item(n2, "Float", 8, group + "position");
    xml << "        </Geometry>\n";
    for (const std::string& name : e.fields) {
      const FieldLayout& f = layout_of(name);
      xml << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << f.attribute
          << "\" Center=\"Node\">\n";
      data_item(f.columns == 2 ? n2 : n, f.xdmf_type, f.precision, group + name);
      xml << "        </Attribute>\n";
    }
    xml << "      </Grid>\n";
  }
  xml << "    </Grid>\n"
         "  </Domain>\n"
         "</Xdmf>\n";

  std::filesystem::path temporary = xdmf_path_;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << xml.str();
    out.close();
    if (!out) throw std::runtime_error(temporary.string() + ": cannot write");
  }
  std::filesystem::rename(temporary, xdmf_path_);
}

}  // namespace isphbs
