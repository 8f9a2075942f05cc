// LINK: tsunagi_io
// Parallel HDF5 particle files and the XDMF index (particle_io.hpp), at 1 and 2 ranks.
// Every collective call below is made by every rank in the same order; checks use EXPECT
// (never an early return on one rank) so that a failed check cannot desynchronise the ranks.
// A SIGALRM watchdog turns a hang in a collective into a test failure instead of a timeout.
#include "tsunagi/particle_io.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using tsunagi::FieldView;
using tsunagi::IoError;

int rankOf() { int r = 0; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }
int sizeOf() { int s = 1; MPI_Comm_size(MPI_COMM_WORLD, &s); return s; }

std::string bcastString(std::string s, int root = 0) {
  unsigned long long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
  s.resize(n);
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD);
  return s;
}
int bcastInt(int v, int root = 0) {
  MPI_Bcast(&v, 1, MPI_INT, root, MPI_COMM_WORLD);
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- deterministic particle data, a function of the global index g -----------------------
double position(std::uint64_t g, int c) {
  // Decimal fractions that are inexact in binary, and a large offset in z.
  return 0.1 * static_cast<double>(g) + 1e-7 * c - (c == 2 ? 1e12 : 0.0);
}
double velocity(std::uint64_t g, int c) { return std::sin(static_cast<double>(g) + 0.25 * c); }
double pressure(std::uint64_t g) { return 1.0 / (static_cast<double>(g) + 3.0); }
double integral(std::uint64_t g) { return 3.0 * static_cast<double>(g) - 7.0; }
std::int64_t id(std::uint64_t g) {  // above 2^53: must survive as int64 exactly
  return (std::int64_t{1} << 60) + static_cast<std::int64_t>(g) * 1000003;
}
std::int32_t cell(std::uint64_t g, int c) { return -17 * static_cast<std::int32_t>(g) + 5 * c - 2; }
std::uint8_t kind(std::uint64_t g) { return static_cast<std::uint8_t>((g * 37 + 1) % 256); }

/// This rank's particles, global indices [first, first + n).
struct Particles {
  std::uint64_t first = 0, n = 0;
  std::vector<double> pos, vel, pres, integ;
  std::vector<std::int64_t> ids;
  std::vector<std::int32_t> cells;
  std::vector<std::uint8_t> kinds;

  Particles(std::uint64_t first_, std::uint64_t n_) : first(first_), n(n_) {
    for (std::uint64_t g = first; g < first + n; ++g) {
      for (int c = 0; c < 3; ++c) {
        pos.push_back(position(g, c));
        vel.push_back(velocity(g, c));
        cells.push_back(cell(g, c));
      }
      pres.push_back(pressure(g));
      integ.push_back(integral(g));
      ids.push_back(id(g));
      kinds.push_back(kind(g));
    }
  }
  std::vector<FieldView> views() const {
    // Empty vectors give null data pointers on ranks without particles (allowed).
    return {{"position", FieldView::Type::Float64, 3, pos.data()},
            {"velocity", FieldView::Type::Float64, 3, vel.data()},
            {"pressure", FieldView::Type::Float64, 1, pres.data()},
            {"integral", FieldView::Type::Float64, 1, integ.data()},
            {"id", FieldView::Type::Int64, 1, ids.data()},
            {"cell", FieldView::Type::Int32, 3, cells.data()},
            {"kind", FieldView::Type::UInt8, 1, kinds.data()}};
  }
};

/// Writes `counts[rank]` particles per rank (global indices in rank order) to `path`.
std::uint64_t writeLayout(const std::string& path, const std::vector<std::uint64_t>& counts,
                          const tsunagi::FileAttributes& attrs = {},
                          const tsunagi::GlobalArrays& arrays = {}) {
  const int r = rankOf();
  std::uint64_t first = 0, total = 0;
  for (int i = 0; i < static_cast<int>(counts.size()); ++i) {
    if (i < r) first += counts[i];
    total += counts[i];
  }
  Particles p(first, counts[r]);
  tsunagi::writeParticleFile(MPI_COMM_WORLD, path, p.n, p.views(), attrs, arrays);
  return total;
}

/// Compares `got` (a segment of `comps` values per particle) with fn(g, c); reports the
/// first mismatch only.
template <class T, class F>
void expectSegment(const std::vector<T>& got, tsunagi::ReadSegment seg, int comps, F fn,
                   const std::string& what) {
  ASSERT_EQ(got.size(), seg.count * comps) << what;
  std::size_t bad = 0;
  std::string first;
  for (std::uint64_t i = 0; i < seg.count; ++i)
    for (int c = 0; c < comps; ++c) {
      const T want = static_cast<T>(fn(seg.offset + i, c));
      const T have = got[i * comps + c];
      if (!(have == want)) {
        if (bad++ == 0) {
          std::ostringstream os;
          os.precision(17);
          os << what << ": particle " << seg.offset + i << " component " << c << " is " << have
             << ", expected " << want;
          first = os.str();
        }
      }
    }
  EXPECT_EQ(bad, 0u) << first;
}

/// Runs fn (collective) and expects IoError on this rank whose message has every `parts`.
void expectIoError(const std::function<void()>& fn, const std::vector<std::string>& parts,
                   const std::string& what) {
  try {
    fn();
    ADD_FAILURE() << what << ": no IoError on rank " << rankOf();
  } catch (const IoError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << what << ": message on rank " << rankOf() << " lacks '" << p << "': " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": wrong exception type on rank " << rankOf() << ": " << e.what();
  }
}

/// A per-run directory shared by all ranks; removed afterwards. A watchdog alarm turns a
/// hang (a rank stuck in a collective) into a failure.
class ParticleIo : public ::testing::Test {
 protected:
  void SetUp() override {
    alarm(180);
    std::string dir;
    if (rankOf() == 0) {
      std::string templ = (fs::temp_directory_path() / "tsunagi_pio_XXXXXX").string();
      if (mkdtemp(templ.data())) dir = templ;
    }
    dir_ = bcastString(dir);
    ASSERT_FALSE(dir_.empty()) << "mkdtemp failed";
  }
  void TearDown() override {
    MPI_Barrier(MPI_COMM_WORLD);
    if (rankOf() == 0 && !dir_.empty() && !std::getenv("TSUNAGI_KEEP_TEST_OUTPUT")) {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    alarm(0);
  }
  std::string file(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

/// Layouts with a different count on each rank: the first rank without particles, the
/// last rank without particles, and every rank with some.
std::vector<std::vector<std::uint64_t>> layouts() {
  const int size = sizeOf();
  std::vector<std::uint64_t> zeroFirst(size), zeroLast(size), none0(size);
  for (int r = 0; r < size; ++r) {
    zeroFirst[r] = (size > 1 && r == 0) ? 0 : 9 + 2 * r;
    zeroLast[r] = (size > 1 && r == size - 1) ? 0 : 6 + 3 * r;
    none0[r] = 4 + 3 * r;
  }
  return {zeroFirst, zeroLast, none0};
}

// ---------------------------------------------------------------------------------------

TEST_F(ParticleIo, RoundTripEveryTypeBySegments) {
  const int r = rankOf(), size = sizeOf();
  int layoutNo = 0;
  for (const auto& counts : layouts()) {
    const std::string path = file("rt" + std::to_string(layoutNo++) + ".h5");
    const std::uint64_t total = writeLayout(path, counts);

    EXPECT_TRUE(fs::exists(path)) << path;
    EXPECT_FALSE(fs::exists(path + ".tmp")) << path;
    EXPECT_EQ(tsunagi::particleCount(MPI_COMM_WORLD, path), total);

    // Segments unlike the write layout: reversed even split, everything, own rows, empty.
    const std::uint64_t piece = (total + size - 1) / size;
    const std::uint64_t revStart = std::min<std::uint64_t>(total, piece * (size - 1 - r));
    std::uint64_t own = 0;
    for (int i = 0; i < r; ++i) own += counts[i];
    const std::vector<tsunagi::ReadSegment> segments = {
        {revStart, std::min(piece, total - revStart)}, {0, total}, {own, counts[r]}, {total, 0}};

    for (const auto& seg : segments) {
      const std::string at = path + " [" + std::to_string(seg.offset) + "+" +
                             std::to_string(seg.count) + ")";
      std::vector<double> d;
      std::vector<std::int64_t> i;
      tsunagi::readField(MPI_COMM_WORLD, path, "position", seg, 3, d);
      expectSegment(d, seg, 3, position, "position " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "velocity", seg, 3, d);
      expectSegment(d, seg, 3, velocity, "velocity " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "pressure", seg, 1, d);
      expectSegment(d, seg, 1, [](auto g, int) { return pressure(g); }, "pressure " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "id", seg, 1, i);
      expectSegment(i, seg, 1, [](auto g, int) { return id(g); }, "id " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "cell", seg, 3, i);
      expectSegment(i, seg, 3, cell, "cell as int64 " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "cell", seg, 3, d);
      expectSegment(d, seg, 3, cell, "cell as double " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "kind", seg, 1, i);
      expectSegment(i, seg, 1, [](auto g, int) { return kind(g); }, "kind as int64 " + at);
      tsunagi::readField(MPI_COMM_WORLD, path, "kind", seg, 1, d);
      expectSegment(d, seg, 1, [](auto g, int) { return kind(g); }, "kind as double " + at);
      // Integral floating-point values may be read as integers.
      tsunagi::readField(MPI_COMM_WORLD, path, "integral", seg, 1, i);
      expectSegment(i, seg, 1, [](auto g, int) { return integral(g); }, "integral " + at);
    }

    // Non-integral floats are refused as int64 (the rank holding some throws; all agree).
    std::vector<std::int64_t> i;
    expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, path, "pressure", {0, total}, 1, i); },
                  {path, "pressure", "not an integer"}, "pressure as int64");
  }
}

TEST_F(ParticleIo, LayoutSeenByH5py) {
  // The on-disk contract the XDMF relies on, checked by an independent reader.
  const auto counts = layouts()[2];
  const std::string path = file("layout.h5");
  const std::uint64_t total = writeLayout(path, counts);
  int rc = 0;
  std::string log;
  if (rankOf() == 0) {
    const std::string script = file("check_layout.py"), out = file("check_layout.log");
    std::ofstream(script) << R"(import sys, h5py
f = h5py.File(sys.argv[1], 'r')
N = int(sys.argv[2])
want = {'position': ((N, 3), 'float64'), 'velocity': ((N, 3), 'float64'),
        'pressure': ((N,), 'float64'), 'id': ((N,), 'int64'),
        'cell': ((N, 3), 'int32'), 'kind': ((N,), 'uint8')}
bad = 0
for k, (shape, dt) in want.items():
    d = f[k]
    print(k, d.shape, d.dtype)
    if d.shape != shape or str(d.dtype) != dt: bad += 1
print('particle_count', f.attrs['particle_count'])
if int(f.attrs['particle_count']) != N: bad += 1
# the last row was written by the last rank with particles, at its offset
if N and abs(f['position'][N - 1, 0] - 0.1 * (N - 1)) > 1e-12: bad += 1
sys.exit(1 if bad else 0)
)";
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + path + "' " +
                            std::to_string(total) + " > '" + out + "' 2>&1";
    rc = std::system(cmd.c_str());
    log = slurp(out);
  }
  rc = bcastInt(rc);
  log = bcastString(log);
  EXPECT_EQ(rc, 0) << log;
}

TEST_F(ParticleIo, AllRanksEmpty) {
  const std::string path = file("empty.h5");
  writeLayout(path, std::vector<std::uint64_t>(sizeOf(), 0));
  EXPECT_EQ(tsunagi::particleCount(MPI_COMM_WORLD, path), 0u);
  std::vector<double> d{1.0};
  tsunagi::readField(MPI_COMM_WORLD, path, "velocity", {0, 0}, 3, d);
  EXPECT_TRUE(d.empty());
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, path, "velocity", {0, 1}, 3, d); },
                {path, "velocity", "outside"}, "segment past an empty dataset");
}

TEST_F(ParticleIo, AttributesRoundTripInOrderFromRankZero) {
  tsunagi::FileAttributes a;
  a.reals = {{"time", 0.1}, {"dt", 1.0 / 3.0}, {"denormal", 5e-324}, {"big", -2.5e300}};
  a.integers = {{"step", 42},
                {"min", std::numeric_limits<std::int64_t>::min()},
                {"max", std::numeric_limits<std::int64_t>::max()}};
  a.strings = {{"scene", "dam break \xC3\xBC"}, {"empty", ""}, {"xmlish", "a \"b\" & <c>"}};
  // Other ranks' attributes do not count.
  tsunagi::FileAttributes given = a;
  if (rankOf() != 0) given = {{{"garbage", 1.0}}, {}, {{"x", "y"}}};

  const std::string path = file("attrs.h5");
  writeLayout(path, layouts()[1], given);
  const tsunagi::FileAttributes b = tsunagi::readAttributes(MPI_COMM_WORLD, path);
  EXPECT_EQ(b.reals, a.reals);
  EXPECT_EQ(b.integers, a.integers);  // particle_count is not among them
  EXPECT_EQ(b.strings, a.strings);

  tsunagi::FileAttributes reserved;
  reserved.integers = {{"particle_count", 3}};
  expectIoError([&] { writeLayout(file("reserved.h5"), layouts()[0], reserved); },
                {"particle_count", "reserved"}, "reserved attribute name");
  tsunagi::FileAttributes twice;
  twice.reals = {{"t", 1.0}};
  twice.strings = {{"t", "again"}};
  expectIoError([&] { writeLayout(file("twice.h5"), layouts()[0], twice); },
                {"twice.h5", "'t'"}, "attribute given twice");
  EXPECT_FALSE(fs::exists(file("reserved.h5")));
  EXPECT_FALSE(fs::exists(file("twice.h5.tmp")));
}

TEST_F(ParticleIo, FailureAfterCreateRemovesTmpAndKeepsOldFile) {
  const std::string path = file("keep.h5");
  const auto counts = layouts()[0];
  const std::uint64_t total = writeLayout(path, counts);
  // An array named like a field fails in H5Dcreate2, i.e. after the file was created.
  tsunagi::GlobalArrays clash;
  clash.reals = {{"pressure", {1.0, 2.0}}};
  expectIoError([&] { writeLayout(path, layouts()[1], {}, clash); },
                {path + ".tmp", "H5Dcreate2", "pressure"}, "dataset name clash");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(tsunagi::particleCount(MPI_COMM_WORLD, path), total) << "old file damaged";

  // A successful write replaces the file.
  const std::uint64_t total2 = writeLayout(path, layouts()[1]);
  EXPECT_EQ(tsunagi::particleCount(MPI_COMM_WORLD, path), total2);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(ParticleIo, UnwritableTargetThrowsOnEveryRankWithoutHanging) {
  const std::string missing = file("no/such/dir/out.h5");
  expectIoError([&] { writeLayout(missing, layouts()[0]); }, {missing, "does not exist"},
                "non-existent directory on all ranks");

  // Only the last rank cannot create its file: the others must throw too, not wait.
  if (sizeOf() > 1) {
    const std::string good = file("good.h5");
    const std::string mine = rankOf() == sizeOf() - 1 ? missing : good;
    expectIoError([&] { writeLayout(mine, layouts()[0]); }, {missing, "does not exist"},
                  "non-existent directory on one rank");
    EXPECT_FALSE(fs::exists(good));
    EXPECT_FALSE(fs::exists(good + ".tmp"));
  }

  // A regular file where the directory should be (fails even for root).
  const std::string plain = file("plain");
  if (rankOf() == 0) std::ofstream(plain) << "not a directory\n";
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string under = plain + "/out.h5";
  expectIoError([&] { writeLayout(under, layouts()[1]); }, {under, "not a directory"},
                "parent is a regular file");
}

TEST_F(ParticleIo, BadReadsThrowOnEveryRank) {
  const std::string path = file("data.h5");
  const std::uint64_t total = writeLayout(path, layouts()[0]);
  std::vector<double> d;
  std::vector<std::int64_t> i;

  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, path, "density", {0, 1}, 1, d); },
                {path, "density"}, "missing dataset");
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, path, "position", {0, 1}, 1, d); },
                {path, "position", "component"}, "wrong components");
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, path, "pressure", {0, 1}, 3, d); },
                {path, "pressure", "component"}, "scalar read as vector");
  // Only the last rank asks past the end; every rank must throw (and nobody hang).
  const tsunagi::ReadSegment seg =
      rankOf() == sizeOf() - 1 ? tsunagi::ReadSegment{total, 1} : tsunagi::ReadSegment{0, 1};
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, path, "id", seg, 1, i); },
                {path, "id", "outside"}, "segment past the end on one rank");
  expectIoError([&] { tsunagi::readArray(MPI_COMM_WORLD, path, "position", d); },
                {path, "position", "1-D"}, "readArray of a 2-D dataset");

  const std::string none = file("absent.h5");
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, none, "position", {0, 0}, 3, d); },
                {none, "does not exist"}, "missing file");
  expectIoError([&] { tsunagi::particleCount(MPI_COMM_WORLD, none); }, {none},
                "particleCount of a missing file");

  const std::string text = file("text.h5"), cut = file("cut.h5");
  if (rankOf() == 0) {
    std::ofstream(text) << "this is not HDF5\n";
    fs::copy_file(path, cut);
    fs::resize_file(cut, fs::file_size(cut) / 2);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, text, "position", {0, 0}, 3, d); },
                {text, "H5Fopen"}, "non-HDF5 file");
  expectIoError([&] { tsunagi::readAttributes(MPI_COMM_WORLD, text); }, {text},
                "readAttributes of a non-HDF5 file");
  expectIoError([&] { tsunagi::readField(MPI_COMM_WORLD, cut, "position", {0, 1}, 3, d); },
                {cut}, "truncated file");

  // After all that the library still works (no stale state, no stuck collectives).
  tsunagi::readField(MPI_COMM_WORLD, path, "pressure", {0, total}, 1, d);
  expectSegment(d, {0, total}, 1, [](auto g, int) { return pressure(g); }, "pressure after errors");
}

TEST_F(ParticleIo, GlobalArraysAtomicAndAddedLater) {
  const std::vector<double> body = {1.5, -2.25, 1e-300, 0.1};
  const std::vector<std::int64_t> part = {0, 7, std::numeric_limits<std::int64_t>::min(), 3};
  tsunagi::GlobalArrays arrays;
  if (rankOf() == 0) {
    arrays.reals = {{"body_state", body}};
    arrays.ints = {{"partition", part}};
  } else {  // ignored
    arrays.reals = {{"other", {9.0}}};
  }
  const std::string path = file("ckpt.h5");
  const std::uint64_t total = writeLayout(path, layouts()[1], {}, arrays);
  std::vector<double> d;
  std::vector<std::int64_t> i;
  tsunagi::readArray(MPI_COMM_WORLD, path, "body_state", d);
  EXPECT_EQ(d, body);
  tsunagi::readArray(MPI_COMM_WORLD, path, "partition", i);
  EXPECT_EQ(i, part);
  expectIoError([&] { tsunagi::readArray(MPI_COMM_WORLD, path, "other", d); }, {path, "other"},
                "array given by another rank than 0");
  EXPECT_EQ(tsunagi::particleCount(MPI_COMM_WORLD, path), total);

  // writeArrays: added into the existing file, values from rank 0.
  const std::vector<double> extra = {3.0, 4.0};
  const std::vector<std::int64_t> ints = {-1, 2, 5};
  if (rankOf() == 0)
    tsunagi::writeArrays(MPI_COMM_WORLD, path, {{"extra", extra}, {"none", {}}}, {{"ints", ints}});
  else
    tsunagi::writeArrays(MPI_COMM_WORLD, path, {}, {});
  tsunagi::readArray(MPI_COMM_WORLD, path, "extra", d);
  EXPECT_EQ(d, extra);
  tsunagi::readArray(MPI_COMM_WORLD, path, "none", d);
  EXPECT_TRUE(d.empty());
  tsunagi::readArray(MPI_COMM_WORLD, path, "ints", d);  // converted to double
  EXPECT_EQ(d, (std::vector<double>{-1.0, 2.0, 5.0}));
  tsunagi::readField(MPI_COMM_WORLD, path, "pressure", {0, total}, 1, d);
  expectSegment(d, {0, total}, 1, [](auto g, int) { return pressure(g); }, "pressure kept");

  expectIoError([&] { tsunagi::writeArrays(MPI_COMM_WORLD, path, {{"extra", {1.0}}}, {}); },
                {path, "extra"}, "writeArrays of an existing name");
  const std::string none = file("absent.h5");
  expectIoError([&] { tsunagi::writeArrays(MPI_COMM_WORLD, none, {{"a", {1.0}}}, {}); },
                {none, "does not exist"}, "writeArrays into a missing file");
  expectIoError([&] { tsunagi::readArray(MPI_COMM_WORLD, path, "missing", i); },
                {path, "missing"}, "readArray of a missing dataset");
}

// ---- XDMF --------------------------------------------------------------------------------

/// The text of each <Grid GridType="Uniform"> ... </Grid> block.
std::vector<std::string> uniformGrids(const std::string& x) {
  std::vector<std::string> grids;
  for (std::size_t at = x.find("GridType=\"Uniform\""); at != std::string::npos;
       at = x.find("GridType=\"Uniform\"", at + 1)) {
    const std::size_t end = x.find("</Grid>", at);
    grids.push_back(x.substr(at, end == std::string::npos ? std::string::npos : end - at));
  }
  return grids;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(ParticleIo, XdmfIsWellFormed) {
  // Bookkeeping only; the HDF5 files need not exist for the text.
  Particles p(0, 0);
  auto fields = p.views();
  tsunagi::XdmfSeries series(dir_);
  series.add(0.0, "out_0000.h5", 7, fields);
  series.add(0.25, dir_ + "/out_0001.h5", 12, fields);  // absolute: made relative
  series.add(0.375, "out_empty.h5", 0, fields);           // no particles: left out
  std::vector<FieldView> noPosition(fields.begin() + 1, fields.end());
  expectIoError([&] { series.add(0.5, "x.h5", 1, noPosition); }, {"x.h5", "position"},
                "entry without position");

  const fs::path xmf = fs::path(dir_) / "particles.xmf";
  std::string text;
  int rc = 0;
  if (rankOf() == 0) {
    series.write();
    text = slurp(xmf);
    // Well-formed XML, checked by a real parser.
    rc = std::system(("/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; "
                      "E.parse(sys.argv[1])\" '" + xmf.string() + "'").c_str());
  }
  text = bcastString(text);
  rc = bcastInt(rc);
  EXPECT_EQ(rc, 0) << "not well-formed XML:\n" << text;
  EXPECT_FALSE(fs::exists(xmf.string() + ".tmp"));

  EXPECT_TRUE(has(text, "<Xdmf Version=\"3.0\">")) << text;
  EXPECT_TRUE(has(text, "GridType=\"Collection\" CollectionType=\"Temporal\"")) << text;
  const auto grids = uniformGrids(text);
  ASSERT_EQ(grids.size(), 2u) << text;
  EXPECT_FALSE(has(text, "out_empty.h5:/")) << text;
  const char* files[] = {"out_0000.h5", "out_0001.h5"};
  const char* times[] = {"<Time Value=\"0\"/>", "<Time Value=\"0.25\"/>"};
  const char* ns[] = {"7", "12"};
  for (int k = 0; k < 2; ++k) {
    const std::string& g = grids[k];
    const std::string n = ns[k], f = files[k];
    EXPECT_TRUE(has(g, times[k])) << g;
    EXPECT_TRUE(has(g, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\""))
        << g;
    EXPECT_TRUE(has(g, "<Geometry GeometryType=\"XYZ\">")) << g;
    EXPECT_TRUE(has(g, "<DataItem Dimensions=\"" + n +
                           " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + f +
                           ":/position</DataItem>"))
        << g;
    auto attr = [&](const std::string& name, const std::string& type, const std::string& dims,
                    const std::string& number) {
      EXPECT_TRUE(has(g, "<Attribute Name=\"" + name + "\" AttributeType=\"" + type +
                             "\" Center=\"Node\">\n          <DataItem Dimensions=\"" + dims +
                             "\" " + number + " Format=\"HDF\">" + f + ":/" + name +
                             "</DataItem>"))
          << name << " in\n" << g;
    };
    attr("velocity", "Vector", n + " 3", "NumberType=\"Float\" Precision=\"8\"");
    attr("pressure", "Scalar", n, "NumberType=\"Float\" Precision=\"8\"");
    attr("id", "Scalar", n, "NumberType=\"Int\" Precision=\"8\"");
    attr("cell", "Vector", n + " 3", "NumberType=\"Int\" Precision=\"4\"");
    attr("kind", "Scalar", n, "NumberType=\"UChar\" Precision=\"1\"");
    EXPECT_FALSE(has(g, "Name=\"position\"")) << "position is the geometry, not an attribute";
    EXPECT_FALSE(has(g, dir_)) << "absolute path in\n" << g;
  }

  // Rewritten in place after another output.
  if (rankOf() == 0) {
    series.add(0.5, "out_0002.h5", 3, fields);
    series.write();
    EXPECT_EQ(uniformGrids(slurp(xmf)).size(), 3u) << slurp(xmf);
    tsunagi::XdmfSeries nowhere(dir_ + "/missing");
    nowhere.add(0.0, "a.h5", 1, fields);
    expectIoError([&] { nowhere.write(); }, {dir_ + "/missing/particles.xmf"},
                  "XDMF into a missing directory");
  }
}

/// Runs the pvpython check (rank 0 only); returns its exit status, output in `log`.
int runParaViewCheck(const std::string& dir, const std::string& args, std::string& log) {
  std::string script;
  if (const char* src = std::getenv("TSUNAGI_SOURCE_DIR"))
    script = std::string(src) + "/tests/mpi/xdmf_paraview_check.py";
  else  // run by hand: next to this source file
    script = (fs::path(__FILE__).parent_path() / "xdmf_paraview_check.py").string();
  if (!fs::exists(script)) {
    log = "check script not found: " + script;
    return -1;
  }
  if (!fs::exists("/usr/bin/pvpython")) {
    log = "/usr/bin/pvpython not found (python3-paraview is a declared dependency)";
    return -1;
  }
  // The child must not believe it is part of this MPI job.
  std::string unset;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e, name = kv.substr(0, kv.find('='));
    const bool mpiVar = name.rfind("OMPI_", 0) == 0 || name.rfind("PMIX_", 0) == 0 ||
                        name.rfind("OPAL_", 0) == 0 || name.rfind("PMI_", 0) == 0;
    if (mpiVar && name.rfind("OMPI_ALLOW_RUN_AS_ROOT", 0) != 0) unset += " -u " + name;
  }
  const std::string out = dir + "/pvpython.log";
  const std::string cmd = "env" + unset + " /usr/bin/pvpython '" + script + "' '" + dir + "' " +
                          args + " > '" + out + "' 2>&1 < /dev/null";
  const int status = std::system(cmd.c_str());
  log = "$ /usr/bin/pvpython " + script + " " + dir + " " + args + "\n" + slurp(out);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

TEST_F(ParticleIo, ParaViewReadsSeries) {
  const std::string dir = file("series");
  if (rankOf() == 0) fs::create_directory(dir);
  MPI_Barrier(MPI_COMM_WORLD);

  tsunagi::XdmfSeries series(dir);
  std::vector<std::uint64_t> totals;
  int step = 0;
  for (const auto& counts : {layouts()[2], layouts()[1]}) {  // a small 2-step series
    const std::string name = "out_" + std::to_string(step) + ".h5";
    tsunagi::FileAttributes attrs;
    attrs.reals = {{"time", 0.5 * step}};
    totals.push_back(writeLayout(dir + "/" + name, counts, attrs));
    Particles none(0, 0);
    series.add(0.5 * step, name, totals.back(), none.views());
    ++step;
  }
  if (rankOf() == 0) series.write();
  MPI_Barrier(MPI_COMM_WORLD);

  const char* flag = std::getenv("TSUNAGI_PVPYTHON_CHECK");
  if (flag && std::string(flag) == "0") GTEST_SKIP() << "TSUNAGI_PVPYTHON_CHECK=0";

  std::string points;
  for (auto n : totals) points += (points.empty() ? "" : ",") + std::to_string(n);
  const std::string steps = std::to_string(totals.size());
  const std::string fields = "velocity,pressure,integral,id,cell,kind";
  int good = 0, bad = 0;
  std::string goodLog, badLog;
  if (rankOf() == 0) {
    good = runParaViewCheck(dir, steps + " " + points + " " + fields, goodLog);
    // The check must be able to fail: wrong expectations give a non-zero exit.
    bad = runParaViewCheck(dir, steps + " " + points + " " + fields + ",density", badLog);
  }
  good = bcastInt(good);
  bad = bcastInt(bad);
  goodLog = bcastString(goodLog);
  badLog = bcastString(badLog);
  EXPECT_EQ(good, 0) << goodLog;
  EXPECT_EQ(bad, 1) << badLog;
  if (rankOf() == 0) std::cout << goodLog << std::flush;
}

}  // namespace
