// Fuzz target: ARTiS's checks of HDF5 feature files (io::ReadFeatureFile,
// io::ReadMatrixFile, and the streaming writer on what was read), on *valid*
// HDF5 files. Unlike fuzz_feature_file (raw bytes as a file, which mostly
// exercises libhdf5's own parser, see docs/TESTING.md), the fuzz bytes here
// are decoded into a description of a file that the HDF5 C API writes:
//  * the dataset "features" (or none, a group of that name, a misspelt
//    name) and optionally "matrix": float32 LE/BE, float64, int32, int64,
//    uint8, fixed and variable-length strings; rank 0..3; dimensions 0,
//    small, or huge but bounded (up to 2^31 per axis, with at most 4096
//    values actually written, so the file stays small); contiguous,
//    compact, chunked or chunked + deflate; fixed or unlimited maximum
//    shape; fill value 0, NaN or 7.5; values incl. NaN, +-Inf, -0,
//    denormals, FLT_MAX;
//  * every attribute of io/feature_file.h present, missing, on the root
//    group instead of the dataset, of the wrong class, non-scalar (2
//    values, a null dataspace) or 1-element 1-D, in an alternative valid
//    type (fixed strings, int32/uint8/uint64, float32); values: strings
//    with NULs and non-UTF-8 bytes, options/extra JSON that is an object,
//    another JSON value or garbage, integers at INT64_MIN/MAX, frame counts
//    that disagree with the data, fps NaN/Inf/negative; extra attributes.
// Oracle (each violation aborts, i.e. is a finding):
//  * every failure is artis::IoError whose message starts with the file's
//    path (no other exception escapes, no crash, no sanitizer report);
//  * an accepted file gives frame_count == rows, finite values, options and
//    extra that are JSON objects, and exactly the values written (data,
//    fill values of unwritten parts, strings up to their first NUL,
//    integers), and survives FeatureFileWriter + ReadFeatureFile unchanged;
//  * a file that follows io/feature_file.h's layout (decided from the
//    description, not by the reader) is accepted.
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "artis/io/feature_file.h"
#include "artis/io/matrix_file.h"
#include "artis/util/check.h"
#include "fuzz_util.h"

namespace {

[[noreturn]] void Finding(const char* what) {
  std::fprintf(stderr, "feature_file_structured: %s\n", what);
  std::abort();
}

// Reads decisions from the fuzz bytes; 0 once they run out, and a 0 byte
// always means the valid, ordinary choice.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t U8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint32_t U32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(U8()) << (8 * i);
    return v;
  }
  uint64_t U64() { return U32() | (static_cast<uint64_t>(U32()) << 32); }
  // 0 (the ordinary choice) for bytes below 160, else 1..n-1.
  int Variant(int n) {
    const int v = U8();
    return v < 160 ? 0 : 1 + (v - 160) % (n - 1);
  }
  std::string Text(size_t max_len) {
    const size_t n = U8() % (max_len + 1);
    std::string s;
    for (size_t i = 0; i < n; ++i) {
      const uint8_t c = U8();
      s.push_back(c == 0 ? 'a' : static_cast<char>(c));
      if (c == 1) s.back() = '\0';  // NULs now and then
    }
    return s;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// Owns an HDF5 identifier.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Id() {
    if (id >= 0) close(id);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
};

std::string UpToNul(const std::string& s) { return std::string(s.c_str()); }

bool IsJsonObject(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  return !j.is_discarded() && j.is_object();
}

enum class Kind { kString, kInt, kFloat };
struct AttrSpec {
  const char* name;
  Kind kind;
};
constexpr AttrSpec kAttrs[] = {
    {"method", Kind::kString},
    {"options", Kind::kString},
    {"source", Kind::kString},
    {"frame_count", Kind::kInt},
    {"fps", Kind::kFloat},
    {"frame_width", Kind::kInt},
    {"frame_height", Kind::kInt},
    {"grid_cols", Kind::kInt},
    {"grid_rows", Kind::kInt},
    {"artis_version", Kind::kString},
    {"extra", Kind::kString},
};
constexpr int kNumAttrs = sizeof(kAttrs) / sizeof(kAttrs[0]);

// What the generator wrote, for the oracle.
struct Expected {
  bool follows_layout = true;  // a reader must accept the file
  bool complete = true;        // every value written (else fill values)
  uint64_t rows = 0, cols = 0;
  std::vector<float> values;  // row-major, rows x cols when stored
  float fill = 0.0f;
  std::string strings[kNumAttrs];
  int64_t ints[kNumAttrs] = {};
  bool have_ints[kNumAttrs] = {};
};

std::string JsonText(Bytes* in) {
  switch (in->Variant(9)) {
    case 0:
      return "{}";
    case 1:
      return "{\"method\":\"fhdof\",\"scale\":[1,2.5],\"on\":true}";
    case 2:
      return "[]";
    case 3:
      return "null";
    case 4:
      return "{\"n\":8e888}";
    case 5:
      return "{\"a\":";
    case 6: {
      const int depth = 1 + in->U8() * 8;
      return std::string(depth, '[') + std::string(depth, ']');
    }
    case 7:
      return "{\"k\":\"" + in->Text(12) + "\"}";
    default:
      return in->Text(40);
  }
}

float Value(Bytes* in) {
  const uint8_t v = in->U8();
  if (v < 200) return (static_cast<int>(v) - 100) / 8.0f;
  switch (v % 8) {
    case 0:
      return std::numeric_limits<float>::quiet_NaN();
    case 1:
      return std::numeric_limits<float>::infinity();
    case 2:
      return -std::numeric_limits<float>::infinity();
    case 3:
      return -0.0f;
    case 4:
      return std::numeric_limits<float>::max();
    case 5:
      return std::numeric_limits<float>::denorm_min();
    case 6:
      return 1e30f;
    default: {
      const uint32_t bits = in->U32();
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
  }
}

uint64_t Dim(Bytes* in) {
  const uint8_t v = in->U8();
  if (v < 200) return 1 + v % 6;  // 0 bytes: 1
  if (v < 220) return 0;
  if (v < 240) return 7 + (v - 220) * 15;
  return uint64_t{1} << (20 + (v - 240) % 12);  // 2^20 .. 2^31
}

// Writes one dataset `name` described by the bytes; fills `e` (data part).
void WriteDataset(Bytes* in, hid_t file, const char* name, Expected* e) {
  const int dtype = in->Variant(8);
  hid_t file_type = H5T_IEEE_F32LE;
  Id owned_type(-1, H5Tclose);
  switch (dtype) {
    case 1:
      file_type = H5T_IEEE_F32BE;
      break;
    case 2:
      file_type = H5T_IEEE_F64LE;
      break;
    case 3:
      file_type = H5T_STD_I32LE;
      break;
    case 4:
      file_type = H5T_STD_I64LE;
      break;
    case 5:
      file_type = H5T_STD_U8LE;
      break;
    case 6:
    case 7:
      owned_type.id = H5Tcopy(H5T_C_S1);
      H5Tset_size(owned_type.id, dtype == 6 ? 8 : H5T_VARIABLE);
      file_type = owned_type.id;
      break;
    default:
      break;
  }
  const bool is_float32 = dtype <= 1;
  if (!is_float32) e->follows_layout = false;

  int rank = 2;
  switch (in->Variant(4)) {
    case 1:
      rank = 0;
      break;
    case 2:
      rank = 1;
      break;
    case 3:
      rank = 3;
      break;
    default:
      break;
  }
  if (rank != 2) e->follows_layout = false;
  hsize_t dims[3] = {1, 1, 1}, max_dims[3] = {1, 1, 1};
  const bool unlimited = in->Variant(2) != 0;
  uint64_t total = 1;
  bool huge = false;
  for (int k = 0; k < rank; ++k) {
    dims[k] = Dim(in);
    max_dims[k] = dims[k];
    if (dims[k] > 0 && total > (uint64_t{1} << 62) / dims[k]) huge = true;
    total = huge ? total : total * dims[k];
  }
  if (huge) total = std::numeric_limits<uint64_t>::max();

  // Layout: 0 chunked, 1 contiguous, 2 chunked + deflate, 3 compact.
  int layout = in->Variant(4);
  if (layout == 3 && total > 1024) layout = 1;
  if (unlimited && rank > 0) layout = layout == 2 ? 2 : 0;
  if (rank == 0 && layout != 1) layout = 1;
  const bool chunked = layout == 0 || layout == 2;
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (chunked) {
    hsize_t chunk[3];
    for (int k = 0; k < rank; ++k) {
      chunk[k] = 1 + in->U8() % 64;
      if (k == rank - 1 && dims[k] > 0 && dims[k] <= 4096) chunk[k] = dims[k];
      // A chunk may not exceed a fixed dimension; 0-sized dimensions are
      // unlimited so that they can be chunked at all.
      if (dims[k] == 0 || unlimited) {
        max_dims[k] = H5S_UNLIMITED;
      } else if (chunk[k] > dims[k]) {
        chunk[k] = dims[k];
      }
    }
    H5Pset_chunk(dcpl.id, rank, chunk);
    if (layout == 2) H5Pset_deflate(dcpl.id, 1 + in->U8() % 9);
  } else if (layout == 3) {
    H5Pset_layout(dcpl.id, H5D_COMPACT);
  }
  const int fill_choice = in->Variant(3);
  e->fill = fill_choice == 1   ? std::numeric_limits<float>::quiet_NaN()
            : fill_choice == 2 ? 7.5f
                               : 0.0f;
  if (fill_choice != 0 && is_float32) {
    H5Pset_fill_value(dcpl.id, H5T_NATIVE_FLOAT, &e->fill);
  } else if (fill_choice != 0) {
    e->fill = 0.0f;
  }

  Id space(rank == 0 ? H5Screate(H5S_SCALAR)
                     : H5Screate_simple(rank, dims, max_dims),
           H5Sclose);
  Id dset(
      H5Dcreate2(
          file, name, file_type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT),
      H5Dclose);
  if (dset.id < 0) {
    e->follows_layout = false;
    return;
  }
  e->rows = rank >= 1 ? dims[0] : 1;
  e->cols = rank >= 2 ? dims[1] : 1;
  // Values: all of them when there are at most 4096, else (chunked only)
  // the first rows that hold at most 4096 values, else none.
  uint64_t rows_written = 0;
  if (total <= 4096) {
    rows_written = rank >= 1 ? dims[0] : 1;
  } else if (chunked && rank >= 1) {
    const uint64_t per_row = total / dims[0];
    rows_written = per_row <= 4096 ? 4096 / per_row : 0;
    e->complete = false;
  } else {
    e->complete = false;
  }
  if (rows_written == 0 || total == 0) {
    if (total > 0) e->complete = false;
  }
  // A partly written dataset (fill values elsewhere) may be refused.
  if (!e->complete) e->follows_layout = false;
  if (rows_written == 0 || total == 0) return;
  const uint64_t per_row = rank >= 1 ? total / dims[0] : 1;
  const uint64_t n = rows_written * per_row;
  std::vector<float> values(n);
  for (auto& v : values) {
    v = Value(in);
    if (!std::isfinite(v)) e->follows_layout = false;
  }
  herr_t status;
  Id mem_space(
      rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, nullptr),
      H5Sclose);
  Id file_space(H5Dget_space(dset.id), H5Sclose);
  if (rank >= 1 && rows_written < dims[0]) {
    hsize_t start[3] = {0, 0, 0}, count[3] = {rows_written, dims[1], dims[2]};
    H5Sselect_hyperslab(
        file_space.id, H5S_SELECT_SET, start, nullptr, count, nullptr);
    H5Sclose(mem_space.id);
    mem_space.id = H5Screate_simple(rank, count, nullptr);
  }
  if (dtype >= 6) {
    // Strings: the values' decimal text.
    std::vector<std::string> text(n);
    for (uint64_t i = 0; i < n; ++i) text[i] = std::to_string(values[i]);
    if (dtype == 6) {
      std::vector<char> buf(n * 8, '\0');
      for (uint64_t i = 0; i < n; ++i)
        std::strncpy(&buf[i * 8], text[i].c_str(), 8);
      status = H5Dwrite(dset.id,
                        file_type,
                        mem_space.id,
                        file_space.id,
                        H5P_DEFAULT,
                        buf.data());
    } else {
      std::vector<const char*> ptrs(n);
      for (uint64_t i = 0; i < n; ++i) ptrs[i] = text[i].c_str();
      status = H5Dwrite(dset.id,
                        file_type,
                        mem_space.id,
                        file_space.id,
                        H5P_DEFAULT,
                        ptrs.data());
    }
  } else if (dtype == 3 || dtype == 4 || dtype == 5) {
    std::vector<double> d(values.begin(), values.end());
    for (auto& v : d) v = std::isfinite(v) ? std::fmod(v, 100.0) : 0.0;
    status = H5Dwrite(dset.id,
                      H5T_NATIVE_DOUBLE,
                      mem_space.id,
                      file_space.id,
                      H5P_DEFAULT,
                      d.data());
  } else {
    status = H5Dwrite(dset.id,
                      H5T_NATIVE_FLOAT,
                      mem_space.id,
                      file_space.id,
                      H5P_DEFAULT,
                      values.data());
  }
  if (status < 0) {
    e->follows_layout = false;
    e->complete = false;
    return;
  }
  e->values = std::move(values);
}

// Writes attribute `a` on `obj` as described by the bytes.
void WriteAttribute(Bytes* in, hid_t obj, hid_t root, int a, Expected* e) {
  const AttrSpec& spec = kAttrs[a];
  // 0 usual type, 1 missing, 2 wrong class, 3 two values / null space,
  // 4 another valid type, 5 1-element 1-D, 6 on the root group instead.
  const int how = in->Variant(7);
  if (how == 1) {
    e->follows_layout = false;
    return;
  }
  hid_t target = obj;
  if (how == 6) {
    target = root;
    e->follows_layout = false;
  }
  Kind kind = spec.kind;
  if (how == 2) {
    kind = static_cast<Kind>((static_cast<int>(kind) + 1 + in->U8() % 2) % 3);
    e->follows_layout = false;
  }
  hsize_t one = 1, two = 2;
  Id space(how == 3   ? (in->U8() % 2 ? H5Screate_simple(1, &two, nullptr)
                                      : H5Screate(H5S_NULL))
           : how == 5 ? H5Screate_simple(1, &one, nullptr)
                      : H5Screate(H5S_SCALAR),
           H5Sclose);
  if (how == 3) e->follows_layout = false;
  const bool alt = how == 4;
  if (kind == Kind::kString) {
    std::string value;
    if (a == 1 || a == 10) {
      value = JsonText(in);
    } else if (a == 9) {
      value = in->Variant(2) ? in->Text(20) : "0.0.1";
    } else {
      value = in->Variant(2) ? in->Text(40) : "fhdof";
    }
    if (kind == spec.kind) e->strings[a] = UpToNul(value);
    if (kind == spec.kind && (a == 1 || a == 10) &&
        !IsJsonObject(UpToNul(value))) {
      e->follows_layout = false;
    }
    Id type(H5Tcopy(H5T_C_S1), H5Tclose);
    if (alt) {
      // Fixed length: NUL-terminated or NUL-padded.
      const bool nullterm = in->U8() % 2 == 0;
      H5Tset_size(type.id, value.size() + (nullterm ? 1 : 0) + (value.empty()));
      H5Tset_strpad(type.id, nullterm ? H5T_STR_NULLTERM : H5T_STR_NULLPAD);
    } else {
      H5Tset_size(type.id, H5T_VARIABLE);
      H5Tset_cset(type.id, H5T_CSET_UTF8);
    }
    Id attr(H5Acreate2(
                target, spec.name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose);
    if (attr.id < 0) {
      e->follows_layout = false;
      return;
    }
    if (alt) {
      const size_t size = H5Tget_size(type.id);
      std::vector<char> buf(size * 2, '\0');
      std::memcpy(buf.data(), value.data(), std::min(size, value.size()));
      std::memcpy(
          buf.data() + size, value.data(), std::min(size, value.size()));
      H5Awrite(attr.id, type.id, buf.data());
    } else {
      const char* ptrs[2] = {value.c_str(), value.c_str()};
      H5Awrite(attr.id, type.id, ptrs);
    }
  } else if (kind == Kind::kInt) {
    int64_t value = 0;
    switch (in->Variant(6)) {
      case 0:
        value = a == 3 ? static_cast<int64_t>(e->rows) : 64;
        break;
      case 1:
        value = static_cast<int64_t>(e->rows) + 1;
        break;
      case 2:
        value = -1;
        break;
      case 3:
        value = std::numeric_limits<int64_t>::min();
        break;
      case 4:
        value = std::numeric_limits<int64_t>::max();
        break;
      default:
        value = static_cast<int64_t>(in->U64());
        break;
    }
    // Alternative types hold only values they can represent.
    hid_t file_type = H5T_STD_I64LE;
    if (alt) {
      switch (in->U8() % 3) {
        case 0:
          file_type = H5T_STD_I32BE;
          value = static_cast<int32_t>(value);
          break;
        case 1:
          file_type = H5T_STD_U8LE;
          value = static_cast<uint8_t>(value);
          break;
        default:
          file_type = H5T_STD_U64LE;
          if (value < 0) value = -(value + 1);
          break;
      }
    }
    if (kind == spec.kind) {
      e->ints[a] = value;
      e->have_ints[a] = true;
      if (a == 3 && (e->rows > static_cast<uint64_t>(INT64_MAX) ||
                     value != static_cast<int64_t>(e->rows))) {
        e->follows_layout = false;
      }
    }
    Id attr(
        H5Acreate2(
            target, spec.name, file_type, space.id, H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    if (attr.id < 0) {
      e->follows_layout = false;
      return;
    }
    const int64_t values[2] = {value, value};
    H5Awrite(attr.id, H5T_NATIVE_INT64, values);
  } else {
    double value = 25.0;
    switch (in->Variant(6)) {
      case 1:
        value = 0.0;
        break;
      case 2:
        value = -5.0;
        break;
      case 3:
        value = std::numeric_limits<double>::quiet_NaN();
        break;
      case 4:
        value = std::numeric_limits<double>::infinity();
        break;
      case 5:
        value = 1e300;
        break;
      default:
        break;
    }
    Id attr(H5Acreate2(target,
                       spec.name,
                       alt ? H5T_IEEE_F32BE : H5T_IEEE_F64LE,
                       space.id,
                       H5P_DEFAULT,
                       H5P_DEFAULT),
            H5Aclose);
    if (attr.id < 0) {
      e->follows_layout = false;
      return;
    }
    const double values[2] = {value, value};
    H5Awrite(attr.id, H5T_NATIVE_DOUBLE, values);
  }
}

// Builds the file at `path`; returns what a reader must find.
Expected WriteFile(Bytes* in, const std::string& path) {
  Expected e;
  Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
          H5Fclose);
  if (file.id < 0) Finding("cannot create the scratch file");
  // 0 dataset "features", 1 none, 2 a group "features", 3 "Features".
  const int where = in->Variant(4);
  hid_t obj = -1;
  Id dset(-1, H5Dclose), group(-1, H5Gclose);
  if (where == 2) {
    group.id =
        H5Gcreate2(file.id, "features", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    obj = group.id;
    e.follows_layout = false;
  } else if (where != 1) {
    const char* name = where == 3 ? "Features" : "features";
    WriteDataset(in, file.id, name, &e);
    dset.id = H5Dopen2(file.id, name, H5P_DEFAULT);
    obj = dset.id;
    if (where == 3) e.follows_layout = false;
  } else {
    e.follows_layout = false;
  }
  if (obj >= 0) {
    for (int a = 0; a < kNumAttrs; ++a) WriteAttribute(in, obj, file.id, a, &e);
    // Extra attributes nobody reads.
    for (int k = in->Variant(3); k > 0; --k) {
      const std::string name = "x" + std::to_string(k) + in->Text(6);
      Id space(H5Screate(H5S_SCALAR), H5Sclose);
      Id attr(H5Acreate2(obj,
                         UpToNul(name).c_str(),
                         H5T_STD_I64LE,
                         space.id,
                         H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Aclose);
    }
  }
  // Sometimes a "matrix" dataset too (io/matrix_file.h).
  if (in->Variant(2) != 0) {
    Expected m;
    WriteDataset(in, file.id, "matrix", &m);
    Id md(H5Dopen2(file.id, "matrix", H5P_DEFAULT), H5Dclose);
    if (md.id >= 0 && in->U8() % 2 == 0) {
      const std::string json = JsonText(in);
      Id type(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(type.id, H5T_VARIABLE);
      Id space(H5Screate(H5S_SCALAR), H5Sclose);
      Id attr(
          H5Acreate2(
              md.id, "attributes", type.id, space.id, H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
      const char* p = json.c_str();
      if (attr.id >= 0) H5Awrite(attr.id, type.id, &p);
    }
  }
  return e;
}

bool Same(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0.0f && b == 0.0f);
}

// An IoError must name the file; anything else escaping is a finding.
template <typename F>
bool Accepts(const std::string& path, F&& read) {
  try {
    read();
    return true;
  } catch (const artis::IoError& e) {
    if (std::getenv("ARTIS_FUZZ_VERBOSE") != nullptr)
      std::fprintf(stderr, "  rejected: %s\n", e.what());
    if (std::string(e.what()).find(path) == std::string::npos) {
      std::fprintf(stderr, "message: %s\n", e.what());
      Finding("IoError does not name the file");
    }
    return false;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "exception: %s\n", e.what());
    Finding("an exception other than IoError escaped");
  }
}

void CheckAccepted(const Expected& e,
                   const artis::Descriptors& f,
                   const artis::io::FeatureFileMeta& meta) {
  if (meta.frame_count != f.rows()) Finding("frame_count != rows");
  for (Eigen::Index i = 0; i < f.size(); ++i)
    if (!std::isfinite(f.data()[i])) Finding("non-finite value accepted");
  if (!IsJsonObject(meta.options_json) || !IsJsonObject(meta.extra_json))
    Finding("options/extra accepted that are not JSON objects");
  if (static_cast<uint64_t>(f.rows()) != e.rows ||
      static_cast<uint64_t>(f.cols()) != e.cols) {
    Finding("shape differs from the dataset's");
  }
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const float want = static_cast<size_t>(i) < e.values.size()
                           ? e.values[static_cast<size_t>(i)]
                           : e.fill;
    if (!Same(f.data()[i], want)) Finding("a value differs from the written");
  }
  const std::string* s = e.strings;
  if (meta.method != s[0] || meta.options_json != s[1] || meta.source != s[2] ||
      meta.artis_version != s[9] || meta.extra_json != s[10]) {
    Finding("a string attribute differs from the written");
  }
  const int64_t got[kNumAttrs] = {0,
                                  0,
                                  0,
                                  meta.frame_count,
                                  0,
                                  meta.frame_width,
                                  meta.frame_height,
                                  meta.grid_cols,
                                  meta.grid_rows,
                                  0,
                                  0};
  for (int a = 0; a < kNumAttrs; ++a)
    if (e.have_ints[a] && got[a] != e.ints[a])
      Finding("an integer attribute differs from the written");
}

// What was read, written again with the streaming writer and read back.
void RoundTrip(const artis::Descriptors& f,
               const artis::io::FeatureFileMeta& meta) {
  const std::string path = artis::fuzz::ScratchDir() + "/roundtrip.h5";
  artis::io::FeatureFileMeta back;
  artis::Descriptors g;
  try {
    // Small chunks (partial last chunks) for short files.
    const int chunk = f.rows() <= 64 ? 1 + static_cast<int>(f.rows() % 7) : 256;
    artis::io::FeatureFileWriter writer(
        path, static_cast<int>(f.cols()), chunk);
    for (Eigen::Index r = 0; r < f.rows(); ++r) writer.Append(f.row(r).data());
    writer.Commit(meta);
    g = artis::io::ReadFeatureFile(path, &back);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "round trip: %s\n", e.what());
    Finding("an accepted file does not survive writer + reader");
  }
  if (g.rows() != f.rows() || g.cols() != f.cols() ||
      (f.size() > 0 &&
       std::memcmp(g.data(), f.data(), sizeof(float) * f.size()) != 0) ||
      back.method != meta.method || back.options_json != meta.options_json ||
      back.source != meta.source || back.frame_count != meta.frame_count ||
      !(back.fps == meta.fps ||
        (std::isnan(back.fps) && std::isnan(meta.fps))) ||
      back.frame_width != meta.frame_width ||
      back.frame_height != meta.frame_height ||
      back.grid_cols != meta.grid_cols || back.grid_rows != meta.grid_rows ||
      back.extra_json != meta.extra_json) {
    Finding("writer + reader changed an accepted file");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the generator's errors
  const std::string path = artis::fuzz::ScratchDir() + "/structured.h5";
  Bytes in(data, size);
  const Expected e = WriteFile(&in, path);

  artis::Descriptors f;
  artis::io::FeatureFileMeta meta;
  const bool accepted =
      Accepts(path, [&] { f = artis::io::ReadFeatureFile(path, &meta); });
  if (std::getenv("ARTIS_FUZZ_VERBOSE") != nullptr) {
    std::fprintf(stderr,
                 "  written: %llu x %llu (%zu values); follows the layout: %d, "
                 "accepted: %d (%lld x %lld)\n",
                 static_cast<unsigned long long>(e.rows),
                 static_cast<unsigned long long>(e.cols),
                 e.values.size(),
                 e.follows_layout,
                 accepted,
                 static_cast<long long>(f.rows()),
                 static_cast<long long>(f.cols()));
  }
  if (e.follows_layout && !accepted)
    Finding("a file in the documented layout was rejected");
  if (accepted) {
    CheckAccepted(e, f, meta);
    // (Mostly fill values beyond 64 Ki values: writing them again would
    // take seconds under ASan and test nothing new.)
    if (f.size() <= 65536 && f.rows() <= 65536) RoundTrip(f, meta);
  }
  Accepts(path, [&] {
    std::string attributes;
    (void)artis::io::ReadMatrixFile(path, &attributes);
  });
  H5Eclear2(H5E_DEFAULT);
  return 0;
}
