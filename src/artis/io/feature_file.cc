#include "artis/io/feature_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <new>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "artis/io/matrix_file.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/version.h"

namespace artis::io {
namespace {

constexpr const char* kDataset = "features";

// Switches HDF5's automatic error printing off for this thread while alive
// (errors are turned into IoError instead) and restores it afterwards.
class SilenceHdf5 {
 public:
  SilenceHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  SilenceHdf5(const SilenceHdf5&) = delete;
  SilenceHdf5& operator=(const SilenceHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The innermost messages of HDF5's current error stack, "" when empty.
std::string Hdf5ErrorText() {
  std::string text;
  H5Ewalk2(
      H5E_DEFAULT,
      H5E_WALK_DOWNWARD,
      [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
        auto* out = static_cast<std::string*>(data);
        if (n < 2 && err->desc != nullptr) {
          if (!out->empty()) *out += "; ";
          *out += err->desc;
        }
        return 0;
      },
      &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  const std::string detail = Hdf5ErrorText();
  throw IoError(path + ": " + what +
                (detail.empty() ? "" : " (HDF5: " + detail + ")"));
}

// Owns an HDF5 identifier.
class Hid {
 public:
  Hid() = default;
  Hid(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Hid() { Reset(); }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  Hid(Hid&& o) noexcept : id_(o.id_), close_(o.close_) {
    o.id_ = H5I_INVALID_HID;
  }
  Hid& operator=(Hid&& o) noexcept {
    if (this != &o) {
      Reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now and reports whether closing succeeded.
  bool Close() {
    if (id_ < 0) return true;
    const herr_t status = close_(id_);
    id_ = H5I_INVALID_HID;
    return status >= 0;
  }

 private:
  void Reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

void CheckJsonObject(const std::string& text, const char* field) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("FeatureFileMeta::") + field +
                                " is not valid JSON: " + e.what());
  }
  ARTIS_THROW_CHECK(
      j.is_object(),
      "FeatureFileMeta::" << field << " must be a JSON object, got " << text);
}

// Writing.

void WriteStringAttr(hid_t obj,
                     const char* name,
                     const std::string& value,
                     const std::string& path) {
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    Fail(path, std::string("cannot make the string type of attribute ") + name);
  }
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid attr(
      H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  const char* data = value.c_str();
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), &data) < 0) {
    Fail(path, std::string("cannot write attribute ") + name);
  }
}

template <typename T>
void WriteScalarAttr(hid_t obj,
                     const char* name,
                     hid_t file_type,
                     hid_t mem_type,
                     T value,
                     const std::string& path) {
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid attr(
      H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), mem_type, &value) < 0) {
    Fail(path, std::string("cannot write attribute ") + name);
  }
}

void WriteMetaAttributes(hid_t d,
                         const FeatureFileMeta& meta,
                         int64_t rows,
                         const std::string& path) {
  WriteStringAttr(d, "method", meta.method, path);
  WriteStringAttr(d, "options", meta.options_json, path);
  WriteStringAttr(d, "source", meta.source, path);
  WriteScalarAttr<int64_t>(
      d, "frame_count", H5T_STD_I64LE, H5T_NATIVE_INT64, rows, path);
  WriteScalarAttr<double>(
      d, "fps", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, meta.fps, path);
  WriteScalarAttr<int64_t>(d,
                           "frame_width",
                           H5T_STD_I64LE,
                           H5T_NATIVE_INT64,
                           meta.frame_width,
                           path);
  WriteScalarAttr<int64_t>(d,
                           "frame_height",
                           H5T_STD_I64LE,
                           H5T_NATIVE_INT64,
                           meta.frame_height,
                           path);
  WriteScalarAttr<int64_t>(
      d, "grid_cols", H5T_STD_I64LE, H5T_NATIVE_INT64, meta.grid_cols, path);
  WriteScalarAttr<int64_t>(
      d, "grid_rows", H5T_STD_I64LE, H5T_NATIVE_INT64, meta.grid_rows, path);
  WriteStringAttr(d, "artis_version", Version(), path);
  WriteStringAttr(d, "extra", meta.extra_json, path);
}

// Reading.

Hid OpenAttr(hid_t obj, const char* name, const std::string& path) {
  const htri_t exists = H5Aexists(obj, name);
  if (exists <= 0)
    Fail(path, std::string("attribute ") + name + " of features is missing");
  Hid attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) Fail(path, std::string("cannot open attribute ") + name);
  Hid space(H5Aget_space(attr.get()), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1) {
    Fail(path, std::string("attribute ") + name + " must be a scalar");
  }
  return attr;
}

std::string ReadStringAttr(hid_t obj,
                           const char* name,
                           const std::string& path) {
  Hid attr = OpenAttr(obj, name, path);
  Hid type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING) {
    Fail(path, std::string("attribute ") + name + " must be a string");
  }
  const htri_t is_variable = H5Tis_variable_str(type.get());
  if (is_variable < 0)
    Fail(path, std::string("cannot read the type of attribute ") + name);
  if (is_variable > 0) {
    Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    char* data = nullptr;
    if (H5Aread(attr.get(), mem.get(), &data) < 0) {
      Fail(path, std::string("cannot read attribute ") + name);
    }
    std::string value = data != nullptr ? data : "";
    Hid space(H5Aget_space(attr.get()), H5Sclose);
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, &data);
    return value;
  }
  const size_t size = H5Tget_size(type.get());
  std::vector<char> buffer(size + 1, '\0');
  Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.get(), size + 1);
  H5Tset_strpad(mem.get(), H5T_STR_NULLTERM);
  if (H5Aread(attr.get(), mem.get(), buffer.data()) < 0) {
    Fail(path, std::string("cannot read attribute ") + name);
  }
  return std::string(buffer.data());
}

int64_t ReadIntAttr(hid_t obj, const char* name, const std::string& path) {
  Hid attr = OpenAttr(obj, name, path);
  Hid type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_INTEGER) {
    Fail(path, std::string("attribute ") + name + " must be an integer");
  }
  int64_t value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0) {
    Fail(path, std::string("cannot read attribute ") + name);
  }
  return value;
}

double ReadFloatAttr(hid_t obj, const char* name, const std::string& path) {
  Hid attr = OpenAttr(obj, name, path);
  Hid type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_FLOAT) {
    Fail(path, std::string("attribute ") + name + " must be a float");
  }
  double value = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    Fail(path, std::string("cannot read attribute ") + name);
  }
  return value;
}

// Chunking of a 2-D dataset: chunk shape and number of chunks (0 when the
// dataset is not chunked).
struct ChunkGrid {
  hsize_t rows = 0, cols = 0, chunks = 0;
};
constexpr hsize_t kMaxUnstoredChunks = 65536;
constexpr hsize_t kChunksPerRead = 8192;

ChunkGrid DatasetChunks(hid_t dset, const hsize_t dims[2]) {
  ChunkGrid g;
  Hid dcpl(H5Dget_create_plist(dset), H5Pclose);
  hsize_t chunk[2] = {0, 0};
  if (!dcpl.valid() || H5Pget_layout(dcpl.get()) != H5D_CHUNKED ||
      H5Pget_chunk(dcpl.get(), 2, chunk) != 2 || chunk[0] == 0 ||
      chunk[1] == 0) {
    return g;
  }
  g.rows = chunk[0];
  g.cols = chunk[1];
  g.chunks = ((dims[0] + chunk[0] - 1) / chunk[0]) *
             ((dims[1] + chunk[1] - 1) / chunk[1]);
  return g;
}

// Sizes the destination of a 2-D float dataset read, from dimensions a
// damaged file may hold anything in (found by tests/fuzz: a tiny file with a
// huge extent gave std::bad_alloc, or a read of gigabytes of fill values):
// a dataset with no data stored, one whose stored bytes cannot hold its
// extent (even deflated: deflate's largest ratio is 1032:1), or one that does
// not fit in memory, is an IoError naming the file. (Debian's HDF5 1.10 says
// PART_ALLOCATED for complete chunked datasets with a partial edge chunk, so
// that status is accepted.)
void AllocateForRead(const std::string& path,
                     const char* name,
                     hid_t dset,
                     const hsize_t dims[2],
                     Descriptors* out) {
  const std::string what = std::string("dataset ") + name + " of " +
                           std::to_string(dims[0]) + " x " +
                           std::to_string(dims[1]) + " floats";
  constexpr hsize_t kMax = static_cast<hsize_t>(PTRDIFF_MAX) / sizeof(float);
  if (dims[1] > 0 && dims[0] > kMax / dims[1])
    Fail(path, what + " is too large");
  const hsize_t bytes = dims[0] * dims[1] * sizeof(float);
  if (bytes > 0) {
    H5D_space_status_t status = H5D_SPACE_STATUS_ERROR;
    const hsize_t stored = H5Dget_storage_size(dset);
    if (H5Dget_space_status(dset, &status) < 0 ||
        status == H5D_SPACE_STATUS_NOT_ALLOCATED ||
        status == H5D_SPACE_STATUS_ERROR || bytes / 1100 > stored) {
      Fail(path,
           what + " is not (completely) stored in the file (" +
               std::to_string(stored) + " bytes stored)");
    }
  }
  // A chunked dataset whose chunks were mostly never written (a valid file:
  // found by fuzz_feature_file_structured, 2^21 x 1 floats in chunks of one
  // value, 4096 written) costs libhdf5 ~6 KB and ~15 us per chunk on
  // reading, fill-value chunks included: 8 GB and 40 s for a 60 KB file. The
  // unwritten chunks are bounded; the written ones are bounded by the file's
  // size, and ReadRows reads a bounded number of chunks at a time.
  if (bytes > 0) {
    const ChunkGrid grid = DatasetChunks(dset, dims);
    hsize_t stored_chunks = 0;
    Hid space(grid.chunks > 0 ? H5Dget_space(dset) : H5I_INVALID_HID, H5Sclose);
    if (grid.chunks > 0 &&
        (!space.valid() ||
         H5Dget_num_chunks(dset, space.get(), &stored_chunks) < 0 ||
         grid.chunks - std::min(stored_chunks, grid.chunks) >
             kMaxUnstoredChunks)) {
      Fail(path,
           what + " is chunked in " + std::to_string(grid.chunks) +
               " chunks of which only " + std::to_string(stored_chunks) +
               " are stored (at most " + std::to_string(kMaxUnstoredChunks) +
               " may be missing)");
    }
  }
  try {
    out->resize(static_cast<Eigen::Index>(dims[0]),
                static_cast<Eigen::Index>(dims[1]));
  } catch (const std::bad_alloc&) {
    Fail(path, what + " does not fit in memory");
  }
}

// Reads the 2-D float dataset into `out` (sized by AllocateForRead) in
// blocks of rows that cover at most kChunksPerRead chunks each, so that
// libhdf5's per-chunk bookkeeping stays bounded; false when a read fails.
// `check` is called on each block (first row, rows) as soon as it is read.
template <typename Check>
bool ReadRows(hid_t dset,
              const hsize_t dims[2],
              Descriptors* out,
              Check&& check) {
  if (out->size() == 0) return true;
  const ChunkGrid grid = DatasetChunks(dset, dims);
  hsize_t block = dims[0];
  if (grid.chunks > 0) {
    const hsize_t across = (dims[1] + grid.cols - 1) / grid.cols;
    block = grid.rows * std::max<hsize_t>(1, kChunksPerRead / across);
  }
  for (hsize_t r0 = 0; r0 < dims[0]; r0 += block) {
    const hsize_t n = std::min(block, dims[0] - r0);
    const hsize_t start[2] = {r0, 0}, count[2] = {n, dims[1]};
    Hid file_space(H5Dget_space(dset), H5Sclose);
    Hid mem_space(H5Screate_simple(2, count, nullptr), H5Sclose);
    if (!file_space.valid() || !mem_space.valid() ||
        H5Sselect_hyperslab(
            file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) <
            0 ||
        H5Dread(dset,
                H5T_NATIVE_FLOAT,
                mem_space.get(),
                file_space.get(),
                H5P_DEFAULT,
                out->row(static_cast<Eigen::Index>(r0)).data()) < 0) {
      return false;
    }
    check(static_cast<Eigen::Index>(r0), static_cast<Eigen::Index>(n));
  }
  return true;
}

void CheckJsonAttr(const std::string& text,
                   const char* name,
                   const std::string& path) {
  nlohmann::json j =
      nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    throw IoError(path + ": attribute " + name +
                  " must hold a JSON object, got '" + text + "'");
  }
}

}  // namespace

// ---- FeatureFileWriter
struct FeatureFileWriter::Impl {
  std::string path;
  int dim = 0;
  int chunk_rows = 0;
  ScopedTemporaryFile tmp;
  Hid file;
  Hid dset;
  std::vector<float> buffer;  // rows not yet written, row-major
  int64_t buffered = 0;
  int64_t written = 0;
  bool committed = false;

  Impl(const std::string& p, int d, int chunk)
      : path(p), dim(d), chunk_rows(chunk), tmp(TemporaryPathFor(p)) {}

  void Flush() {
    if (buffered == 0 || dim == 0) {
      written += buffered;
      buffered = 0;
      return;
    }
    const hsize_t new_dims[2] = {static_cast<hsize_t>(written + buffered),
                                 static_cast<hsize_t>(dim)};
    if (H5Dset_extent(dset.get(), new_dims) < 0)
      Fail(path, "cannot extend dataset features");
    Hid space(H5Dget_space(dset.get()), H5Sclose);
    const hsize_t start[2] = {static_cast<hsize_t>(written), 0};
    const hsize_t count[2] = {static_cast<hsize_t>(buffered),
                              static_cast<hsize_t>(dim)};
    Hid mem(H5Screate_simple(2, count, nullptr), H5Sclose);
    if (!space.valid() || !mem.valid() ||
        H5Sselect_hyperslab(
            space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dwrite(dset.get(),
                 H5T_NATIVE_FLOAT,
                 mem.get(),
                 space.get(),
                 H5P_DEFAULT,
                 buffer.data()) < 0) {
      Fail(path, "cannot write dataset features");
    }
    written += buffered;
    buffered = 0;
  }

  void WriteRow(int64_t row, const float* values) {
    Hid space(H5Dget_space(dset.get()), H5Sclose);
    const hsize_t start[2] = {static_cast<hsize_t>(row), 0};
    const hsize_t count[2] = {1, static_cast<hsize_t>(dim)};
    Hid mem(H5Screate_simple(2, count, nullptr), H5Sclose);
    if (!space.valid() || !mem.valid() ||
        H5Sselect_hyperslab(
            space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dwrite(dset.get(),
                 H5T_NATIVE_FLOAT,
                 mem.get(),
                 space.get(),
                 H5P_DEFAULT,
                 values) < 0) {
      Fail(path, "cannot rewrite row " + std::to_string(row) + " of features");
    }
  }
};

namespace {

void CheckFiniteRow(const std::string& path,
                    const float* values,
                    int dim,
                    int64_t row) {
  for (int c = 0; c < dim; ++c) {
    if (!std::isfinite(values[c])) {
      throw std::invalid_argument(
          path + ": features hold a non-finite value at row " +
          std::to_string(row) + ", column " + std::to_string(c));
    }
  }
}

}  // namespace

FeatureFileWriter::FeatureFileWriter(const std::string& path,
                                     int dim,
                                     int chunk_rows) {
  ARTIS_THROW_CHECK(dim >= 0, "FeatureFileWriter: dim = " << dim);
  ARTIS_THROW_CHECK(chunk_rows > 0,
                    "FeatureFileWriter: chunk_rows = " << chunk_rows);
  SilenceHdf5 silence;
  const std::filesystem::path target(path);
  RemoveStaleTemporaryFiles(target.has_parent_path() ? target.parent_path()
                                                     : ".");
  impl_ = std::make_unique<Impl>(path, dim, chunk_rows);
  Impl& w = *impl_;
  w.file = Hid(
      H5Fcreate(w.tmp.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
      H5Fclose);
  if (!w.file.valid()) Fail(path, "cannot create the file");
  if (dim == 0) return;  // created at Commit(): a chunk cannot be 0 wide
  const hsize_t dims[2] = {0, static_cast<hsize_t>(dim)};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(dim)};
  Hid space(H5Screate_simple(2, dims, max_dims), H5Sclose);
  Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!space.valid() || !dcpl.valid())
    Fail(path, "cannot create the dataspace");
  const hsize_t chunk[2] = {static_cast<hsize_t>(chunk_rows),
                            static_cast<hsize_t>(dim)};
  if (H5Pset_chunk(dcpl.get(), 2, chunk) < 0) Fail(path, "cannot set chunking");
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 &&
      H5Pset_deflate(dcpl.get(), 4) < 0) {
    Fail(path, "cannot set compression");
  }
  w.dset = Hid(H5Dcreate2(w.file.get(),
                          kDataset,
                          H5T_IEEE_F32LE,
                          space.get(),
                          H5P_DEFAULT,
                          dcpl.get(),
                          H5P_DEFAULT),
               H5Dclose);
  if (!w.dset.valid()) Fail(path, "cannot create dataset features");
  w.buffer.resize(static_cast<size_t>(chunk_rows) * static_cast<size_t>(dim));
}

FeatureFileWriter::~FeatureFileWriter() {
  if (impl_ != nullptr) {
    SilenceHdf5 silence;
    impl_->dset.Close();
    impl_->file.Close();
    H5Eclear2(H5E_DEFAULT);
  }  // ~ScopedTemporaryFile removes the temporary unless committed
}

int64_t FeatureFileWriter::rows() const {
  return impl_->written + impl_->buffered;
}

int FeatureFileWriter::dim() const { return impl_->dim; }

void FeatureFileWriter::Append(const float* row) {
  Impl& w = *impl_;
  ARTIS_THROW_CHECK(!w.committed, w.path << ": Append after Commit");
  CheckFiniteRow(w.path, row, w.dim, rows());
  if (w.dim > 0) {
    std::copy(
        row,
        row + w.dim,
        w.buffer.begin() + static_cast<std::ptrdiff_t>(w.buffered * w.dim));
  }
  ++w.buffered;
  if (w.buffered == w.chunk_rows) {
    SilenceHdf5 silence;
    w.Flush();
  }
}

void FeatureFileWriter::Rewrite(int64_t row, const float* values) {
  Impl& w = *impl_;
  ARTIS_THROW_CHECK(!w.committed, w.path << ": Rewrite after Commit");
  ARTIS_THROW_CHECK(row >= 0 && row < rows(),
                    w.path << ": Rewrite of row " << row << " of " << rows());
  CheckFiniteRow(w.path, values, w.dim, row);
  if (w.dim == 0) return;
  if (row >= w.written) {
    std::copy(values,
              values + w.dim,
              w.buffer.begin() +
                  static_cast<std::ptrdiff_t>((row - w.written) * w.dim));
    return;
  }
  SilenceHdf5 silence;
  w.WriteRow(row, values);
}

void FeatureFileWriter::Commit(const FeatureFileMeta& meta) {
  CheckJsonObject(meta.options_json, "options_json");
  CheckJsonObject(meta.extra_json, "extra_json");
  Impl& w = *impl_;
  ARTIS_THROW_CHECK(!w.committed, w.path << ": Commit called twice");
  SilenceHdf5 silence;
  if (w.dim == 0) {
    w.written += w.buffered;
    w.buffered = 0;
    const hsize_t dims[2] = {static_cast<hsize_t>(w.written), 0};
    Hid space(H5Screate_simple(2, dims, nullptr), H5Sclose);
    if (!space.valid()) Fail(w.path, "cannot create the dataspace");
    w.dset = Hid(H5Dcreate2(w.file.get(),
                            kDataset,
                            H5T_IEEE_F32LE,
                            space.get(),
                            H5P_DEFAULT,
                            H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose);
    if (!w.dset.valid()) Fail(w.path, "cannot create dataset features");
  } else {
    w.Flush();
  }
  WriteMetaAttributes(w.dset.get(), meta, w.written, w.path);
  if (!w.dset.Close()) Fail(w.path, "cannot close the dataset");
  if (!w.file.Close()) Fail(w.path, "cannot close (flush) the file");
  std::error_code ec;
  std::filesystem::rename(w.tmp.path(), w.path, ec);
  if (ec) {
    throw IoError("Cannot write " + w.path +
                  ": rename failed: " + ec.message());
  }
  w.tmp.Release();
  w.committed = true;
}

void WriteFeatureFile(const std::string& path,
                      const Descriptors& features,
                      const FeatureFileMeta& meta) {
  CheckJsonObject(meta.options_json, "options_json");
  CheckJsonObject(meta.extra_json, "extra_json");
  const int chunk =
      static_cast<int>(std::clamp<Eigen::Index>(features.rows(), 1, 256));
  FeatureFileWriter writer(path, static_cast<int>(features.cols()), chunk);
  for (Eigen::Index r = 0; r < features.rows(); ++r)
    writer.Append(features.row(r).data());
  writer.Commit(meta);
}

Descriptors ReadFeatureFile(const std::string& path, FeatureFileMeta* meta) {
  SilenceHdf5 silence;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw IoError(path + ": no such feature file");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw IoError(path + ": not an HDF5 file (or truncated)");
  }
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    Fail(path, "cannot open the HDF5 file (damaged or truncated?)");
  if (H5Lexists(file.get(), kDataset, H5P_DEFAULT) <= 0) {
    Fail(path, "dataset features is missing");
  }
  Hid dset(H5Dopen2(file.get(), kDataset, H5P_DEFAULT), H5Dclose);
  if (!dset.valid()) Fail(path, "cannot open dataset features");
  Hid type(H5Dget_type(dset.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_FLOAT ||
      H5Tget_size(type.get()) != 4) {
    Fail(path, "dataset features must be float32");
  }
  Hid space(H5Dget_space(dset.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank != 2) {
    Fail(path,
         "dataset features must be 2-D (frames x dims), got rank " +
             std::to_string(rank));
  }
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  Descriptors features;
  AllocateForRead(path, "features", dset.get(), dims, &features);
  const bool read = ReadRows(
      dset.get(), dims, &features, [&](Eigen::Index r0, Eigen::Index n) {
        const Eigen::Index cols = features.cols();
        const float* v = features.row(r0).data();
        for (Eigen::Index i = 0; i < n * cols; ++i) {
          if (!std::isfinite(v[i])) {
            throw IoError(path +
                          ": dataset features holds a non-finite value "
                          "(NaN/Inf) at row " +
                          std::to_string(r0 + i / cols) + ", column " +
                          std::to_string(i % cols));
          }
        }
      });
  if (!read) Fail(path, "cannot read dataset features (damaged or truncated?)");
  FeatureFileMeta m;
  const hid_t d = dset.get();
  m.method = ReadStringAttr(d, "method", path);
  m.options_json = ReadStringAttr(d, "options", path);
  CheckJsonAttr(m.options_json, "options", path);
  m.source = ReadStringAttr(d, "source", path);
  m.frame_count = ReadIntAttr(d, "frame_count", path);
  m.fps = ReadFloatAttr(d, "fps", path);
  m.frame_width = ReadIntAttr(d, "frame_width", path);
  m.frame_height = ReadIntAttr(d, "frame_height", path);
  m.grid_cols = ReadIntAttr(d, "grid_cols", path);
  m.grid_rows = ReadIntAttr(d, "grid_rows", path);
  m.artis_version = ReadStringAttr(d, "artis_version", path);
  m.extra_json = ReadStringAttr(d, "extra", path);
  CheckJsonAttr(m.extra_json, "extra", path);
  if (m.frame_count != features.rows()) {
    throw IoError(path + ": attribute frame_count = " +
                  std::to_string(m.frame_count) + " but dataset features has " +
                  std::to_string(features.rows()) + " rows");
  }
  if (meta != nullptr) *meta = std::move(m);
  return features;
}

}  // namespace artis::io

// ---- Matrix files (matrix_file.h), sharing the HDF5 helpers above.
// ------------
namespace artis::io {

void WriteMatrixFile(const std::string& path,
                     const MatrixXf& matrix,
                     const std::string& attributes_json) {
  CheckJsonObject(attributes_json, "attributes_json");
  SilenceHdf5 silence;
  const Descriptors rows = matrix;  // row-major on disk
  WriteFileAtomically(path, [&](const std::filesystem::path& tmp) {
    Hid file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
             H5Fclose);
    if (!file.valid()) Fail(path, "cannot create the file");
    const hsize_t dims[2] = {static_cast<hsize_t>(rows.rows()),
                             static_cast<hsize_t>(rows.cols())};
    Hid space(H5Screate_simple(2, dims, nullptr), H5Sclose);
    if (!space.valid()) Fail(path, "cannot create the dataspace");
    Hid dset(H5Dcreate2(file.get(),
                        "matrix",
                        H5T_IEEE_F32LE,
                        space.get(),
                        H5P_DEFAULT,
                        H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose);
    if (!dset.valid()) Fail(path, "cannot create dataset matrix");
    if (rows.size() > 0 && H5Dwrite(dset.get(),
                                    H5T_NATIVE_FLOAT,
                                    H5S_ALL,
                                    H5S_ALL,
                                    H5P_DEFAULT,
                                    rows.data()) < 0) {
      Fail(path, "cannot write dataset matrix");
    }
    WriteStringAttr(dset.get(), "attributes", attributes_json, path);
    WriteStringAttr(dset.get(), "artis_version", Version(), path);
    if (!dset.Close() || !space.Close()) Fail(path, "cannot close the dataset");
    if (!file.Close()) Fail(path, "cannot close (flush) the file");
  });
}

MatrixXf ReadMatrixFile(const std::string& path, std::string* attributes_json) {
  SilenceHdf5 silence;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) Fail(path, "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) Fail(path, "not an HDF5 file");
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) Fail(path, "cannot open the file");
  if (H5Lexists(file.get(), "matrix", H5P_DEFAULT) <= 0)
    Fail(path, "no dataset 'matrix'");
  Hid dset(H5Dopen2(file.get(), "matrix", H5P_DEFAULT), H5Dclose);
  Hid space(H5Dget_space(dset.get()), H5Sclose);
  if (!dset.valid() || !space.valid()) Fail(path, "cannot open dataset matrix");
  if (H5Sget_simple_extent_ndims(space.get()) != 2)
    Fail(path, "dataset matrix is not 2-D");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  Descriptors rows;
  AllocateForRead(path, "matrix", dset.get(), dims, &rows);
  if (!ReadRows(dset.get(), dims, &rows, [](Eigen::Index, Eigen::Index) {})) {
    Fail(path, "cannot read dataset matrix");
  }
  if (attributes_json != nullptr) {
    *attributes_json = ReadStringAttr(dset.get(), "attributes", path);
  }
  return rows;
}

}  // namespace artis::io
