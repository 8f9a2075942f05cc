#pragma once
// Parallel HDF5 output of particle fields (one file per output time, written collectively
// with MPI-IO hyperslabs) and the XDMF 3 index that makes ParaView read the run as a time
// series. Plain arrays in, no knowledge of the solver's particle container.
//
// File layout (all at the root group):
//   /<field>          per-particle dataset, [N] for scalars, [N, components] otherwise,
//                     rank r's particles at rows [sum of nLocal of ranks < r, ...)
//   /<array>          1-D non-per-particle arrays (GlobalArrays / writeArrays)
//   @particle_count   int64 root attribute N (reserved name, hidden by readAttributes)
//   @<name>           the FileAttributes (scalar double / int64 / fixed-length string)
//
// Error model: every function here that takes a communicator is collective. Any failure on
// any rank (HDF5 call < 0, bad arguments, missing file or dataset, ...) is agreed across the
// ranks before the next collective operation, so that every rank throws an IoError carrying
// the same message (the one of the lowest failing rank), naming the file and the operation;
// no rank is left waiting in a collective call. HDF5's automatic error printing is switched
// off while these functions run (the HDF5 detail goes into the message instead).
#include <mpi.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tsunagi {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One per-particle field of the `nLocal` particles this rank writes.
struct FieldView {
  enum class Type { Int64, Int32, UInt8, Float64 };
  std::string name;     // dataset name, e.g. "position"
  Type type;
  int components;       // 1 for scalars, 3 for vectors (stored as N x 3)
  const void* data;     // nLocal * components values, row-major (may be null if nLocal == 0)
};

/// Scalar attributes stored on the file's root group (time, step, ...).
/// The name "particle_count" is reserved (see the file layout above).
struct FileAttributes {
  std::vector<std::pair<std::string, double>> reals;
  std::vector<std::pair<std::string, std::int64_t>> integers;
  std::vector<std::pair<std::string, std::string>> strings;
};

/// 1-D arrays that are not per-particle (rigid-body states, partition data, ...), stored as
/// datasets of their own length. Only rank 0's names and values count; other ranks may pass
/// anything (e.g. empty vectors).
struct GlobalArrays {
  std::vector<std::pair<std::string, std::vector<double>>> reals;
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> ints;
};

/// Collective. Writes `fields` of the nLocal particles of every rank (concatenated in rank
/// order) to `path`. Written to `path + ".tmp"` first, then renamed by rank 0 after every
/// rank closed it successfully, so `path` is either complete or absent (an existing `path` is
/// replaced). Ranks with nLocal == 0 take part. Every HDF5 call is checked; failure throws
/// IoError on every rank (the error is agreed across ranks) naming the file and the
/// operation, and removes the temporary file. The directory of `path` must exist.
/// All ranks must pass the same path and the same field list (names, types, components, in
/// the same order; checked). `attrs` and `arrays` are taken from rank 0.
/// `arrays` is the atomic way to store checkpoint arrays: they land in the same file before
/// the rename (prefer it to writeArrays, which modifies a finished file in place).
void writeParticleFile(MPI_Comm comm, const std::string& path, std::uint64_t nLocal,
                       const std::vector<FieldView>& fields, const FileAttributes& attrs,
                       const GlobalArrays& arrays = {});

/// Collective read of a file written by writeParticleFile: returns this rank's segment of
/// dataset `name` (elements [offset, offset+count) in particles, all components), as raw
/// values converted to the requested type. Segments may differ per rank, overlap or be
/// empty. `components` must match the dataset (1 for an [N] dataset). Stored integers are
/// converted to double (exact below 2^53); stored floats are accepted into int64 only if
/// every value read is integral and in range (IoError otherwise). `out` is resized to
/// count * components.
struct ReadSegment { std::uint64_t offset = 0, count = 0; };
/// Global particle count N of the file (the particle_count attribute; for files without it,
/// the first dimension of /position).
std::uint64_t particleCount(MPI_Comm comm, const std::string& path);
void readField(MPI_Comm comm, const std::string& path, const std::string& name,
               ReadSegment seg, int components, std::vector<double>& out);
void readField(MPI_Comm comm, const std::string& path, const std::string& name,
               ReadSegment seg, int components, std::vector<std::int64_t>& out);
/// The root attributes, each list in creation order (files from writeParticleFile track it;
/// otherwise name order), without the reserved particle_count. Floating-point attributes
/// go to `reals`, integer ones to `integers`, strings to `strings`; others are ignored.
FileAttributes readAttributes(MPI_Comm comm, const std::string& path);

/// Store 1-D double or int64 arrays that are not per-particle (body states, partition),
/// written by rank 0's values (names and values of other ranks are ignored). Collective.
/// Opens the EXISTING file `path` (normally written by writeParticleFile) read-write and adds
/// the datasets in place: NOT atomic; a failure may leave `path` with some of the arrays.
/// A name that already exists in the file is an error.
void writeArrays(MPI_Comm comm, const std::string& path,
                 const std::vector<std::pair<std::string, std::vector<double>>>& reals,
                 const std::vector<std::pair<std::string, std::vector<std::int64_t>>>& ints);
/// Collective. Read a whole 1-D dataset (written by writeArrays or GlobalArrays) on every
/// rank, converted like readField.
void readArray(MPI_Comm comm, const std::string& path, const std::string& name,
               std::vector<double>& out);
void readArray(MPI_Comm comm, const std::string& path, const std::string& name,
               std::vector<std::int64_t>& out);

/// Keeps the list of written output files and rewrites `dir/particles.xmf` atomically
/// (tmp + rename) on rank 0 after each output: a Temporal collection of Polyvertex grids
/// whose attributes point into the HDF5 files by relative path. Every entry needs a
/// "position" field of type Float64 with 3 components (the Geometry); every other field
/// becomes a node-centred Attribute. The field list is kept per entry, so it may change
/// between outputs. An output with no particles is left out of the XDMF (as a comment):
/// ParaView's XDMF reader fails on empty grids. Not collective: add() on any rank, write()
/// on one rank (rank 0).
class XdmfSeries {
 public:
  XdmfSeries(std::string directory, std::string xmfName = "particles.xmf");
  /// Record an output written with writeParticleFile. `fileName` is relative to the
  /// directory (an absolute name is made relative to it, so the directory can be moved).
  /// Throws IoError if there is no suitable "position" field.
  void add(double time, const std::string& fileName, std::uint64_t totalParticles,
           const std::vector<FieldView>& fields);
  void write() const;  // rank 0 only; throws IoError naming the file
  std::size_t size() const { return entries_.size(); }  // outputs recorded so far

 private:
  struct Field { std::string name; FieldView::Type type; int components; };
  struct Entry { double time; std::string file; std::uint64_t n; std::vector<Field> fields; };
  std::string dir_, xmf_;
  std::vector<Entry> entries_;
};

}  // namespace tsunagi
