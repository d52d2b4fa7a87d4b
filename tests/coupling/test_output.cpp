// What a run writes (docs/case-format.md): particles.h5 + particles.xdmf snapshots, CSV
// tables and the run directory. Every value is checked bit for bit after a round trip.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "coupling/csv_table.h"
#include "coupling/run_directory.h"
#include "coupling/snapshot_writer.h"
#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty directory per test, removed afterwards.
class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("isphbs_" + std::string(info->test_suite_name()) + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

using case_test::read_text;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// ---------------------------------------------------------------- particles.h5 / .xdmf

/// Five particles, one of each kind, with values that only survive an exact round trip;
/// `step` shifts them so that snapshots differ.
ParticleSet sample_particles(int step) {
  ParticleSet p;
  const Kind kinds[] = {Kind::fluid, Kind::wall, Kind::dummy, Kind::body_wall, Kind::body_dummy};
  for (int i = 0; i < 5; ++i) {
    const std::size_t k = p.add(kinds[i], Vec2(0.1 * i + step, -1.0 / 3.0 + 1e-17 * step));
    p.velocity[k] = Vec2(0.3 * step - i, 1.0 / (i + 7.0));
    p.pressure[k] = 9810.0 / 3.0 * (i + 1) + step;
    p.body[k] = i >= 3 ? 1 : -1;
    p.free_surface[k] = static_cast<std::uint8_t>((i + step) % 2);
    p.normal[k] = Vec2(std::cos(0.7 * i), std::sin(0.7 * i));
  }
  return p;
}

/// A whole dataset, with its shape.
template <class T>
std::vector<T> read_dataset(const H5::Group& group, const std::string& name,
                            const H5::PredType& type, std::vector<hsize_t>& shape) {
  const H5::DataSet dataset = group.openDataSet(name);
  const H5::DataSpace space = dataset.getSpace();
  shape.assign(space.getSimpleExtentNdims(), 0);
  space.getSimpleExtentDims(shape.data());
  std::vector<T> values(space.getSimpleExtentNpoints());
  dataset.read(values.data(), type);
  return values;
}

void expect_vectors(const H5::Group& group, const std::string& name,
                    const std::vector<Vec2>& expected) {
  std::vector<hsize_t> shape;
  const auto xy = read_dataset<double>(group, name, H5::PredType::NATIVE_DOUBLE, shape);
  ASSERT_EQ(shape, (std::vector<hsize_t>{expected.size(), 2})) << name;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(xy[2 * i], expected[i].x()) << name << ' ' << i;
    EXPECT_EQ(xy[2 * i + 1], expected[i].y()) << name << ' ' << i;
  }
}

template <class T, class Stored>
void expect_values(const H5::Group& group, const std::string& name, const H5::PredType& type,
                   const std::vector<Stored>& expected) {
  std::vector<hsize_t> shape;
  const auto values = read_dataset<T>(group, name, type, shape);
  ASSERT_EQ(shape, (std::vector<hsize_t>{expected.size()})) << name;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(values[i], static_cast<T>(expected[i])) << name << ' ' << i;
}

/// A second, read-only handle, opened as another program would while the run goes on. In
/// the writer's own process HDF5 shares one open file between the handles and wants the
/// writer's file-access settings: locking disabled, metadata evicted on close.
H5::H5File open_for_reading(const fs::path& path) {
  H5::FileAccPropList access;
  access.setFileLocking(false, true);
  H5Pset_evict_on_close(access.getId(), true);
  return H5::H5File(path.string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, access);
}

bool has_link(const H5::H5Location& where, const std::string& name) {
  return H5Lexists(where.getId(), name.c_str(), H5P_DEFAULT) > 0;
}

const std::vector<std::string> kAllFields = {"velocity", "pressure", "free_surface", "normal"};
const double kTimes[] = {0.0, 0.05, 0.1};

using SnapshotWriterTest = OutputTest;

TEST_F(SnapshotWriterTest, EverySnapshotReadsBackExactlyWithTheContractLayout) {
  {
    SnapshotWriter writer(dir_, kAllFields);
    for (int s = 0; s < 3; ++s)
      EXPECT_EQ(writer.write(kTimes[s], sample_particles(s)), static_cast<std::size_t>(s));
    EXPECT_EQ(writer.snapshot_count(), 3u);
  }
  const H5::H5File file = open_for_reading(dir_ / "particles.h5");
  EXPECT_EQ(file.openGroup("/snapshots").getNumObjs(), 3u);
  for (int s = 0; s < 3; ++s) {
    SCOPED_TRACE("snapshot " + std::to_string(s));
    const ParticleSet p = sample_particles(s);
    const H5::Group group = file.openGroup("/snapshots/00000" + std::to_string(s));
    double time = -1.0;
    group.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &time);
    EXPECT_EQ(time, kTimes[s]);

    expect_vectors(group, "position", p.position);
    expect_vectors(group, "velocity", p.velocity);
    expect_vectors(group, "normal", p.normal);
    expect_values<double>(group, "pressure", H5::PredType::NATIVE_DOUBLE, p.pressure);
    expect_values<std::int32_t>(group, "kind", H5::PredType::NATIVE_INT32, p.kind);
    expect_values<std::int32_t>(group, "body", H5::PredType::NATIVE_INT32, p.body);
    expect_values<std::uint8_t>(group, "free_surface", H5::PredType::NATIVE_UINT8, p.free_surface);

    // Stored types as the contract states them: doubles, int32 kind/body, 0/1 bytes.
    EXPECT_EQ(group.openDataSet("position").getDataType(), H5::PredType::IEEE_F64LE);
    EXPECT_EQ(group.openDataSet("kind").getDataType(), H5::PredType::STD_I32LE);
    EXPECT_EQ(group.openDataSet("body").getDataType(), H5::PredType::STD_I32LE);
    EXPECT_EQ(group.openDataSet("free_surface").getDataType(), H5::PredType::STD_U8LE);
    EXPECT_EQ(group.openDataSet("pressure").getCreatePlist().getLayout(), H5D_CONTIGUOUS);
  }
}

TEST_F(SnapshotWriterTest, FieldsNotAskedForAreLeftOutButPositionKindBodyAlwaysWritten) {
  SnapshotWriter(dir_, {"pressure", "kind"}).write(0.0, sample_particles(0));
  const H5::H5File file = open_for_reading(dir_ / "particles.h5");
  const H5::Group group = file.openGroup("/snapshots/000000");
  for (const char* name : {"position", "kind", "body", "pressure"})
    EXPECT_TRUE(has_link(group, name)) << name;
  for (const char* name : {"velocity", "free_surface", "normal"})
    EXPECT_FALSE(has_link(group, name)) << name;
  const std::string xdmf = read_text(dir_ / "particles.xdmf");
  EXPECT_EQ(occurrences(xdmf, "<Attribute "), 3u);  // kind, body, pressure
  EXPECT_EQ(xdmf.find("velocity"), std::string::npos);
}

TEST_F(SnapshotWriterTest, UnknownFieldAndMismatchedArraysAreRejected) {
  EXPECT_THROW((void)SnapshotWriter(dir_, {"velocity", "vorticity"}), std::invalid_argument);
  SnapshotWriter writer(dir_, kAllFields);
  ParticleSet p = sample_particles(0);
  p.pressure.pop_back();
  EXPECT_THROW(writer.write(0.0, p), std::invalid_argument);
  EXPECT_THROW((void)SnapshotWriter(dir_ / "missing", kAllFields), std::runtime_error);
}

/// The .xdmf references "particles.h5:/path" with the shape given in Dimensions; every one
/// must name a dataset of that shape.
void expect_references_resolve(const std::string& xdmf, const H5::H5File& file) {
  const std::regex item(
      R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*>particles\.h5:([^<]+)</DataItem>)re");
  std::size_t checked = 0;
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), item); it != std::sregex_iterator();
       ++it, ++checked) {
    const std::string dims = (*it)[1], path = (*it)[2];
    ASSERT_TRUE(has_link(file, path)) << path;
    const H5::DataSpace space = file.openDataSet(path).getSpace();
    std::vector<hsize_t> shape(space.getSimpleExtentNdims());
    space.getSimpleExtentDims(shape.data());
    std::string stored;
    for (hsize_t d : shape) stored += (stored.empty() ? "" : " ") + std::to_string(d);
    EXPECT_EQ(dims, stored) << path;
  }
  EXPECT_GT(checked, 0u);
}

TEST_F(SnapshotWriterTest, XdmfIsATemporalCollectionOfOneGridPerSnapshot) {
  SnapshotWriter writer(dir_, kAllFields);
  EXPECT_EQ(occurrences(read_text(dir_ / "particles.xdmf"), "<Grid Name=\"snapshot_"), 0u)
      << "a valid empty series exists before the first snapshot";
  for (int s = 0; s < 3; ++s) writer.write(kTimes[s], sample_particles(s));

  const std::string xdmf = read_text(dir_ / "particles.xdmf");
  EXPECT_EQ(xdmf.rfind("<?xml", 0), 0u);
  EXPECT_NE(xdmf.find("<Xdmf Version=\"3.0\">"), std::string::npos);
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(occurrences(xdmf, "<Grid Name=\"snapshot_"), 3u);
  EXPECT_EQ(occurrences(xdmf, "<Grid "), occurrences(xdmf, "</Grid>"));
  EXPECT_EQ(occurrences(xdmf, "<DataItem "), occurrences(xdmf, "</DataItem>"));
  EXPECT_EQ(occurrences(xdmf, "<Geometry GeometryType=\"XY\">"), 3u);
  EXPECT_EQ(occurrences(xdmf, "TopologyType=\"Polyvertex\" NumberOfElements=\"5\""), 3u);
  for (const char* time :
       {"<Time Value=\"0\"/>", "<Time Value=\"0.05\"/>", "<Time Value=\"0.1\"/>"})
    EXPECT_EQ(occurrences(xdmf, time), 1u) << time;
  EXPECT_EQ(occurrences(xdmf, "Name=\"velocity\" AttributeType=\"Vector\""), 3u);
  EXPECT_EQ(occurrences(xdmf, "Name=\"pressure\" AttributeType=\"Scalar\""), 3u);
  EXPECT_FALSE(fs::exists(dir_ / "particles.xdmf.tmp"));

  const H5::H5File file = open_for_reading(dir_ / "particles.h5");
  expect_references_resolve(xdmf, file);
}

TEST_F(SnapshotWriterTest, DataIsOnDiskWhileTheWriterIsStillOpen) {
  SnapshotWriter writer(dir_, kAllFields);
  writer.write(0.0, sample_particles(0));
  // A second handle sees the flushed snapshot, as a reader would after a kill.
  const H5::H5File file = open_for_reading(dir_ / "particles.h5");
  EXPECT_TRUE(has_link(file, "/snapshots/000000/position"));
}

#if !defined(__SANITIZE_ADDRESS__)
/// Heap bytes in use, from glibc's allocator (AddressSanitizer replaces it).
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}
#endif

// A long run writes hundreds of snapshots into one open file. HDF5 kept every snapshot's
// object headers in its metadata cache, 35 kB per snapshot in the soak case (heaptrack;
// docs/validation.md, "Soak"), so memory grew with the run's length. With the metadata
// evicted as each snapshot's objects close, 300 more snapshots may add at most 1 MB to the
// heap, 3 kB each: a tenth of what was measured before, and room for allocator slack.
TEST_F(SnapshotWriterTest, HeapStaysFlatOverHundredsOfSnapshots) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces glibc's allocator, whose counters this reads";
#else
  SnapshotWriter writer(dir_, kAllFields);
  const ParticleSet particles = sample_particles(1);
  for (int s = 0; s < 50; ++s) writer.write(0.01 * s, particles);  // caches and buffers settle
  const std::size_t before = heap_in_use();
  for (int s = 50; s < 350; ++s) writer.write(0.01 * s, particles);
  const std::size_t after = heap_in_use();
  EXPECT_LT(after, before + (std::size_t{1} << 20)) << "heap grew by " << (after - before) << " bytes";
#endif
}

TEST_F(SnapshotWriterTest, AppendModeContinuesNumberingAndKeepsEarlierSnapshots) {
  {
    SnapshotWriter first(dir_, kAllFields);
    first.write(kTimes[0], sample_particles(0));
    first.write(kTimes[1], sample_particles(1));
  }
  {
    SnapshotWriter restarted(dir_, kAllFields, SnapshotWriter::Mode::append);
    EXPECT_EQ(restarted.snapshot_count(), 2u);
    EXPECT_EQ(restarted.write(kTimes[2], sample_particles(2)), 2u);
    EXPECT_EQ(restarted.snapshot_count(), 3u);
  }
  {
    const H5::H5File file = open_for_reading(dir_ / "particles.h5");
    for (const char* group : {"/snapshots/000000", "/snapshots/000001", "/snapshots/000002"})
      EXPECT_TRUE(has_link(file, group)) << group;
    double time = -1.0;
    file.openGroup("/snapshots/000002")
        .openAttribute("time")
        .read(H5::PredType::NATIVE_DOUBLE, &time);
    EXPECT_EQ(time, kTimes[2]);
    expect_vectors(file.openGroup("/snapshots/000000"), "position", sample_particles(0).position);

    const std::string xdmf = read_text(dir_ / "particles.xdmf");
    EXPECT_EQ(occurrences(xdmf, "<Grid Name=\"snapshot_"), 3u);
    EXPECT_EQ(occurrences(xdmf, "<Time Value=\"0.05\"/>"), 1u);
    expect_references_resolve(xdmf, file);
  }  // closed: HDF5 refuses to truncate a file this process still has open

  // Create mode, by contrast, starts over.
  SnapshotWriter fresh(dir_, kAllFields);
  EXPECT_EQ(fresh.snapshot_count(), 0u);
  EXPECT_EQ(fresh.write(0.0, sample_particles(0)), 0u);
}

TEST_F(SnapshotWriterTest, DiscardAfterKeepsSnapshotsUpToTheCheckpointAndContinuesTheirNumbering) {
  {
    SnapshotWriter first(dir_, kAllFields);
    for (int k = 0; k < 3; ++k) first.write(kTimes[k], sample_particles(k));
  }
  {
    // A restart from a checkpoint at t = 0.05: the snapshot at 0.1 was written after it.
    SnapshotWriter restarted(dir_, kAllFields, SnapshotWriter::Mode::append);
    restarted.discard_after(kTimes[1]);
    EXPECT_EQ(restarted.snapshot_count(), 2u);
    EXPECT_EQ(restarted.write(0.075, sample_particles(5)), 2u);
  }
  const H5::H5File file = open_for_reading(dir_ / "particles.h5");
  double time = -1.0;
  file.openGroup("/snapshots/000002").openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &time);
  EXPECT_EQ(time, 0.075);
  expect_vectors(file.openGroup("/snapshots/000002"), "position", sample_particles(5).position);
  EXPECT_EQ(file.openGroup("/snapshots").getNumObjs(), 3u);
  const std::string xdmf = read_text(dir_ / "particles.xdmf");
  EXPECT_EQ(occurrences(xdmf, "<Grid Name=\"snapshot_"), 3u);
  EXPECT_EQ(occurrences(xdmf, "<Time Value=\"0.1\"/>"), 0u);
  expect_references_resolve(xdmf, file);
}

TEST_F(SnapshotWriterTest, AppendRemovesASnapshotGroupAKillLeftIncomplete) {
  {
    SnapshotWriter first(dir_, kAllFields);
    first.write(kTimes[0], sample_particles(0));
  }
  {
    // As if killed after the group was made and before its datasets and time were.
    H5::FileAccPropList access;
    access.setFileLocking(false, true);
    H5::H5File file((dir_ / "particles.h5").string(), H5F_ACC_RDWR, H5::FileCreatPropList::DEFAULT, access);
    file.createGroup("/snapshots/000001");
  }
  SnapshotWriter restarted(dir_, kAllFields, SnapshotWriter::Mode::append);
  EXPECT_EQ(restarted.snapshot_count(), 1u);
  EXPECT_EQ(restarted.write(kTimes[1], sample_particles(1)), 1u);
}

// ---------------------------------------------------------------------------- CSV

using CsvTest = OutputTest;

TEST_F(CsvTest, DoublesRoundTripExactly) {
  const std::vector<double> values = {0.1,
                                      1e-17,
                                      -3.3333333333333335,
                                      1.0 / 3.0,
                                      2.0 / 3.0,
                                      1e300 * 1.7976931348,
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      -0.0,
                                      123456789012345678.0,
                                      std::numeric_limits<double>::infinity()};
  {
    CsvTable table(dir_ / "bodies.csv", {"time", "body", "x", "coupling_iterations"});
    for (std::size_t i = 0; i < values.size(); ++i)
      table.row(0.05 * static_cast<double>(i), i % 2 ? "box" : "pontoon, left", values[i],
                static_cast<int>(i));
    table.row(1.0, "quote\"d", std::numeric_limits<double>::quiet_NaN(), -7);
  }
  const CsvColumns read = read_csv_columns(dir_ / "bodies.csv");
  EXPECT_EQ(read.names, (std::vector<std::string>{"time", "body", "x", "coupling_iterations"}));
  ASSERT_EQ(read.rows(), values.size() + 1);
  const auto& x = read.column("x");
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(x[i], values[i]) << i;
    EXPECT_EQ(std::signbit(x[i]), std::signbit(values[i])) << i;
    EXPECT_EQ(read.column("time")[i], 0.05 * static_cast<double>(i));
    EXPECT_EQ(read.column("coupling_iterations")[i], static_cast<double>(i));
  }
  EXPECT_TRUE(std::isnan(x.back()));
  EXPECT_EQ(read.column("coupling_iterations").back(), -7.0);
}

TEST_F(CsvTest, TextColumnsKeepTheirCellsAndReadAsNaN) {
  {
    CsvTable table(dir_ / "bodies.csv", {"time", "body", "x"});
    table.row(0.0, "box", 1.5);
    table.row(0.0, "pontoon, left", 2.5);
    table.row(0.1, "quote\"d", 3.5);
  }
  const CsvColumns read = read_csv_columns(dir_ / "bodies.csv");
  ASSERT_TRUE(read.text.contains("body"));
  EXPECT_EQ(read.text.at("body"), (std::vector<std::string>{"box", "pontoon, left", "quote\"d"}));
  for (double v : read.column("body")) EXPECT_TRUE(std::isnan(v));
  EXPECT_FALSE(read.text.contains("x"));
  EXPECT_FALSE(read.text.contains("time"));
  EXPECT_EQ(read.column("x"), (std::vector<double>{1.5, 2.5, 3.5}));
  EXPECT_THROW(read.column("y"), std::runtime_error);
}

TEST_F(CsvTest, RowsAreOnDiskBeforeTheTableCloses) {
  CsvTable table(dir_ / "gauges.csv", {"time", "g1", "g2"});
  const std::vector<CsvCell> row = {0.25, -0.0125, 0.03};  // run-time width
  table.row(row);
  EXPECT_EQ(read_text(dir_ / "gauges.csv"), "time,g1,g2\n0.25,-0.0125,0.03\n");
  EXPECT_THROW(table.row(1.0, 2.0), std::invalid_argument);
  EXPECT_THROW((void)CsvTable(dir_ / "bad.csv", {"time", "g1", "g1"}), std::invalid_argument);
}

TEST_F(CsvTest, AppendContinuesAMatchingTableAndDropsARowCutShort) {
  {
    CsvTable table(dir_ / "probes.csv", {"time", "p1"});
    table.row(0.0, 100.0);
  }
  {
    std::ofstream cut(dir_ / "probes.csv", std::ios::app);
    cut << "0.05,10";  // a kill in the middle of a row
  }
  {
    CsvTable table(dir_ / "probes.csv", {"time", "p1"}, CsvTable::Mode::append);
    table.row(0.05, 101.0);
  }
  const CsvColumns read = read_csv_columns(dir_ / "probes.csv");
  EXPECT_EQ(read.column("time"), (std::vector<double>{0.0, 0.05}));
  EXPECT_EQ(read.column("p1"), (std::vector<double>{100.0, 101.0}));
  EXPECT_THROW((void)CsvTable(dir_ / "probes.csv", {"time", "p2"}, CsvTable::Mode::append),
               std::runtime_error);
}

TEST_F(CsvTest, DropRowsAfterKeepsTheHeaderAndTheRowsUpToTheTime) {
  {
    CsvTable table(dir_ / "bodies.csv", {"time", "body", "x"});
    for (int k = 0; k < 5; ++k) {
      table.row(0.02 * k, "a", 1.0 + k);
      table.row(0.02 * k, "b, left", 2.0 + k);  // two bodies per output time
    }
  }
  {
    std::ofstream cut(dir_ / "bodies.csv", std::ios::app);
    cut << "0.1,a,6";  // a kill in the middle of a row
  }
  drop_rows_after(dir_ / "bodies.csv", 0.02 * 2);
  EXPECT_EQ(read_text(dir_ / "bodies.csv"),
            "time,body,x\n0,a,1\n0,\"b, left\",2\n0.02,a,2\n0.02,\"b, left\",3\n0.04,a,3\n0.04,\"b, left\",4\n");
  EXPECT_FALSE(fs::exists(dir_ / "bodies.csv.tmp"));
  drop_rows_after(dir_ / "bodies.csv", -1.0);
  EXPECT_EQ(read_text(dir_ / "bodies.csv"), "time,body,x\n");
  drop_rows_after(dir_ / "missing.csv", 1.0);  // nothing to drop
  EXPECT_FALSE(fs::exists(dir_ / "missing.csv"));
}

TEST_F(CsvTest, HandWrittenTablesMayHaveSpacesCrlfAndBlankLines) {
  std::ofstream(dir_ / "motion.csv")
      << "time, x ,y,angle\r\n\r\n0, 0.5 ,+1e-3,-0.25\r\n1,0.6,nan,\r\n";
  const CsvColumns read = read_csv_columns(dir_ / "motion.csv");
  EXPECT_EQ(read.names, (std::vector<std::string>{"time", "x", "y", "angle"}));
  EXPECT_EQ(read.column("x"), (std::vector<double>{0.5, 0.6}));
  EXPECT_EQ(read.column("y")[0], 1e-3);
  EXPECT_TRUE(std::isnan(read.column("y")[1]));
  EXPECT_TRUE(std::isnan(read.column("angle")[1]));  // empty cell: missing, not text
  EXPECT_TRUE(read.text.empty());
}

/// The message of what `read` throws.
template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

TEST_F(CsvTest, ReaderErrorsNameTheFileAndLine) {
  const fs::path ragged = dir_ / "ragged.csv";
  std::ofstream(ragged) << "time,x\n0,1\n\n0.1\n";
  const std::string message = error_of([&] { read_csv_columns(ragged); });
  EXPECT_NE(message.find(ragged.string() + ":4:"), std::string::npos) << message;
  EXPECT_NE(message.find("1 cells"), std::string::npos) << message;

  const fs::path missing = dir_ / "missing.csv";
  EXPECT_NE(error_of([&] { read_csv_columns(missing); }).find(missing.string()), std::string::npos);

  std::ofstream(dir_ / "empty.csv") << "\n";
  EXPECT_THROW(read_csv_columns(dir_ / "empty.csv"), std::runtime_error);
  std::ofstream(dir_ / "quote.csv") << "a,b\n\"open,1\n";
  EXPECT_NE(error_of([&] { read_csv_columns(dir_ / "quote.csv"); }).find("quote.csv:2:"),
            std::string::npos);
  EXPECT_THROW(read_csv_columns(dir_), std::runtime_error) << "a directory is not a table";
}

// ------------------------------------------------------------------ run directory

using RunDirectoryTest = OutputTest;

TEST_F(RunDirectoryTest, CreatesMissingParentsAndReusesAnExistingDirectory) {
  const fs::path out = dir_ / "out" / "floating_box";
  EXPECT_EQ(prepare_run_directory(out), out);
  EXPECT_TRUE(fs::is_directory(out));
  std::ofstream(out / "bodies.csv") << "time\n";
  EXPECT_NO_THROW(prepare_run_directory(out));
  EXPECT_TRUE(fs::exists(out / "bodies.csv"));
}

TEST_F(RunDirectoryTest, RefusesAPathThatIsAFile) {
  const fs::path file = dir_ / "results";
  std::ofstream(file) << "not a directory";
  const std::string message = error_of([&] { prepare_run_directory(file); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not a directory"), std::string::npos) << message;
  EXPECT_THROW(prepare_run_directory(file / "below"), std::runtime_error);
  EXPECT_EQ(read_text(file), "not a directory");
}

}  // namespace
}  // namespace isphbs
