#include "artis/io/feature_file.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "artis/util/check.h"
#include "artis/util/version.h"
#include "test_util/test_util.h"

namespace artis::io {
namespace {
namespace fs = std::filesystem;

Descriptors Sample(int n = 5, int d = 4) {
  Descriptors x(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j)
      x(i, j) = 0.5f * static_cast<float>(i * d + j) - 3.0f;
  return x;
}

FeatureFileMeta SampleMeta() {
  FeatureFileMeta m;
  m.method = "fhdof";
  m.options_json = R"({"grid_cols":2,"grid_rows":2})";
  m.source = "/videos/kallax_01.mp4";
  m.fps = 29.97;
  m.frame_width = 1920;
  m.frame_height = 1080;
  m.grid_cols = 2;
  m.grid_rows = 2;
  m.extra_json = R"({"note":"ünïcode ok"})";
  return m;
}

void ExpectIoErrorNaming(const std::string& path, const std::string& needle) {
  try {
    ReadFeatureFile(path);
    FAIL() << "no error for " << path;
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fs::path(path).filename().string()), std::string::npos)
        << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

// ---- Hand-made files through the HDF5 C API --------------------------------

struct Writer {
  hid_t file;
  explicit Writer(const std::string& path) {
    file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(file, 0);
  }
  ~Writer() { H5Fclose(file); }
  hid_t Dataset(const char* name,
                hid_t type,
                std::vector<hsize_t> dims,
                const void* data) {
    hid_t space =
        H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t d = H5Dcreate2(
        file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Sclose(space);
    return d;
  }
};

void StringAttr(hid_t obj, const char* name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = value.c_str();
  H5Awrite(a, type, &p);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

void FixedStringAttr(hid_t obj, const char* name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

void IntAttr(hid_t obj, const char* name, int64_t v) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a =
      H5Acreate2(obj, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT64, &v);
  H5Aclose(a);
  H5Sclose(space);
}

void DoubleAttr(hid_t obj, const char* name, double v) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a =
      H5Acreate2(obj, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Sclose(space);
}

// All attributes except `skip`; `frame_count_as_string` makes one wrongly
// typed.
void AllAttrs(hid_t d,
              int64_t rows,
              const std::string& skip = "",
              bool frame_count_as_string = false,
              bool fixed_strings = false) {
  auto str = [&](const char* name, const std::string& v) {
    if (skip == name) return;
    fixed_strings ? FixedStringAttr(d, name, v) : StringAttr(d, name, v);
  };
  auto num = [&](const char* name, int64_t v) {
    if (skip != name) IntAttr(d, name, v);
  };
  str("method", "fhdof");
  str("options", "{}");
  str("source", "x.mp4");
  if (frame_count_as_string) {
    StringAttr(d, "frame_count", std::to_string(rows));
  } else {
    num("frame_count", rows);
  }
  if (skip != "fps") DoubleAttr(d, "fps", 25.0);
  num("frame_width", 64);
  num("frame_height", 48);
  num("grid_cols", 2);
  num("grid_rows", 2);
  str("artis_version", "0.0.1");
  str("extra", "{}");
}

// A chunked dataset of `rows` x `cols` floats in chunks of `chunk_rows` x
// `chunk_cols`, of which rows [0, written) are written (values r * cols + c,
// `nan_at` (row) NaN when >= 0), with every attribute.
void ChunkedFile(const std::string& path,
                 hsize_t rows,
                 hsize_t cols,
                 hsize_t chunk_rows,
                 hsize_t chunk_cols,
                 hsize_t written,
                 int64_t nan_at = -1) {
  Writer w(path);
  const hsize_t dims[2] = {rows, cols};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, cols};
  const hsize_t chunk[2] = {chunk_rows, chunk_cols};
  hid_t space = H5Screate_simple(2, dims, max_dims);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 2, chunk);
  hid_t d = H5Dcreate2(w.file,
                       "features",
                       H5T_IEEE_F32LE,
                       space,
                       H5P_DEFAULT,
                       dcpl,
                       H5P_DEFAULT);
  std::vector<float> v(written * cols);
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i);
  if (nan_at >= 0)
    v[nan_at * cols + 1] = std::numeric_limits<float>::quiet_NaN();
  const hsize_t start[2] = {0, 0}, count[2] = {written, cols};
  hid_t mem = H5Screate_simple(2, count, nullptr);
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  H5Dwrite(d, H5T_NATIVE_FLOAT, mem, space, H5P_DEFAULT, v.data());
  AllAttrs(d, static_cast<int64_t>(rows));
  H5Sclose(mem);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Dclose(d);
}

// Found by fuzz_feature_file_structured (corpus file
// many_unstored_chunks_2097152x1): 2^21 x 1 floats in chunks of one value,
// 4096 written: a 60 KB file that libhdf5 took 8 GB and 40 s to read.
TEST(FeatureFile, MostlyUnstoredChunksAreRefusedBeforeReading) {
  const std::string path = test::TempDir() + "/sparse.h5";
  ChunkedFile(path, 200000, 1, 1, 1, 4096);
  ExpectIoErrorNaming(path, "chunked in 200000 chunks of which only 4096");
  // Up to 65536 missing chunks (fill values) are still read.
  ChunkedFile(path, 60000, 1, 1, 1, 1000);
  const Descriptors f = ReadFeatureFile(path);
  ASSERT_EQ(f.rows(), 60000);
  EXPECT_EQ(f(999, 0), 999.0f);
  EXPECT_EQ(f(59999, 0), 0.0f);
}

// Datasets of many chunks are read a bounded number of chunks at a time:
// the blocks join up, and a NaN in a later block names its row.
TEST(FeatureFile, ManyChunksAreReadInBlocks) {
  const std::string path = test::TempDir() + "/rows.h5";
  ChunkedFile(path, 20001, 3, 1, 2, 20001);  // 40002 chunks
  const Descriptors f = ReadFeatureFile(path);
  ASSERT_EQ(f.rows(), 20001);
  ASSERT_EQ(f.cols(), 3);
  for (Eigen::Index i = 0; i < f.size(); ++i)
    ASSERT_EQ(f.data()[i], static_cast<float>(i)) << i;
  ChunkedFile(path, 20001, 3, 1, 2, 20001, /*nan_at=*/17000);
  ExpectIoErrorNaming(path, "at row 17000, column 1");
}

TEST(FeatureFile, RoundTrip) {
  const std::string path = test::TempDir() + "/f.h5";
  const Descriptors x = Sample();
  WriteFeatureFile(path, x, SampleMeta());
  FeatureFileMeta m;
  const Descriptors y = ReadFeatureFile(path, &m);
  EXPECT_EQ(y, x);
  const FeatureFileMeta e = SampleMeta();
  EXPECT_EQ(m.method, e.method);
  EXPECT_EQ(m.options_json, e.options_json);
  EXPECT_EQ(m.source, e.source);
  EXPECT_EQ(m.frame_count, 5);
  EXPECT_DOUBLE_EQ(m.fps, 29.97);
  EXPECT_EQ(m.frame_width, 1920);
  EXPECT_EQ(m.frame_height, 1080);
  EXPECT_EQ(m.grid_cols, 2);
  EXPECT_EQ(m.grid_rows, 2);
  EXPECT_EQ(m.artis_version, Version());
  EXPECT_EQ(m.extra_json, e.extra_json);
  // Overwriting works and gives the new content.
  WriteFeatureFile(path, Sample(3, 4), SampleMeta());
  EXPECT_EQ(ReadFeatureFile(path).rows(), 3);
}

TEST(FeatureFile, EmptyAndLargeDescriptors) {
  const std::string dir = test::TempDir();
  WriteFeatureFile(dir + "/empty.h5", Descriptors(0, 2304), SampleMeta());
  const Descriptors e = ReadFeatureFile(dir + "/empty.h5");
  EXPECT_EQ(e.rows(), 0);
  EXPECT_EQ(e.cols(), 2304);
  Descriptors big = Descriptors::Random(700, 2304);  // several chunks
  WriteFeatureFile(dir + "/big.h5", big, SampleMeta());
  EXPECT_EQ(ReadFeatureFile(dir + "/big.h5"), big);
}

TEST(FeatureFile, FixedLengthStringsAreReadToo) {
  const std::string path = test::TempDir() + "/fixed.h5";
  {
    Writer w(path);
    const std::vector<float> data(8, 1.0f);
    hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 4}, data.data());
    AllAttrs(d, 2, "", false, /*fixed_strings=*/true);
    H5Dclose(d);
  }
  FeatureFileMeta m;
  EXPECT_EQ(ReadFeatureFile(path, &m).rows(), 2);
  EXPECT_EQ(m.method, "fhdof");
  EXPECT_EQ(m.artis_version, "0.0.1");
}

TEST(FeatureFile, FailedWriteLeavesNoPartialFile) {
  const std::string dir = test::TempDir();
  const std::string path = dir + "/f.h5";
  Descriptors bad = Sample();
  bad(3, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(WriteFeatureFile(path, bad, SampleMeta()),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
  // An existing file is left untouched by a failed write.
  WriteFeatureFile(path, Sample(), SampleMeta());
  EXPECT_THROW(WriteFeatureFile(path, bad, SampleMeta()),
               std::invalid_argument);
  EXPECT_EQ(ReadFeatureFile(path), Sample());
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);  // no temporary file left over
  // Bad meta JSON.
  FeatureFileMeta m = SampleMeta();
  m.options_json = "{not json";
  EXPECT_THROW(WriteFeatureFile(dir + "/g.h5", Sample(), m),
               std::invalid_argument);
  m = SampleMeta();
  m.extra_json = "[1]";
  EXPECT_THROW(WriteFeatureFile(dir + "/g.h5", Sample(), m),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir + "/g.h5"));
  // Folder missing: IoError naming the file.
  try {
    WriteFeatureFile(dir + "/no/such/dir/h.h5", Sample(), SampleMeta());
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("h.h5"), std::string::npos)
        << e.what();
  }
}

TEST(FeatureFile, MalformedFilesAreRejectedNamingTheFile) {
  const std::string dir = test::TempDir();
  ExpectIoErrorNaming(dir + "/missing.h5", "no such");
  std::ofstream(dir + "/text.h5") << "this is not HDF5";
  ExpectIoErrorNaming(dir + "/text.h5", "HDF5");

  const std::vector<double> d64(8, 1.0);
  const std::vector<float> f32(8, 1.0f);
  {
    Writer w(dir + "/float64.h5");
    hid_t d = w.Dataset("features", H5T_NATIVE_DOUBLE, {2, 4}, d64.data());
    AllAttrs(d, 2);
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/float64.h5", "float32");
  {
    Writer w(dir + "/int.h5");
    const std::vector<int32_t> i32(8, 1);
    hid_t d = w.Dataset("features", H5T_NATIVE_INT32, {2, 4}, i32.data());
    AllAttrs(d, 2);
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/int.h5", "float32");
  {
    Writer w(dir + "/3d.h5");
    hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 2, 2}, f32.data());
    AllAttrs(d, 2);
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/3d.h5", "2-D");
  {
    Writer w(dir + "/nodata.h5");
    hid_t d = w.Dataset("other", H5T_NATIVE_FLOAT, {2, 4}, f32.data());
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/nodata.h5", "features is missing");
  for (const char* attr :
       {"method", "options", "fps", "grid_rows", "artis_version"}) {
    const std::string p = dir + "/no_" + attr + ".h5";
    {
      Writer w(p);
      hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 4}, f32.data());
      AllAttrs(d, 2, attr);
      H5Dclose(d);
    }
    ExpectIoErrorNaming(p, std::string(attr) + " of features is missing");
  }
  {
    Writer w(dir + "/wrongtype.h5");
    hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 4}, f32.data());
    AllAttrs(d, 2, "", /*frame_count_as_string=*/true);
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/wrongtype.h5", "frame_count must be an integer");
  {
    Writer w(dir + "/count.h5");
    hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 4}, f32.data());
    AllAttrs(d, 3);
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/count.h5", "frame_count");
  {
    Writer w(dir + "/nan.h5");
    std::vector<float> nan = f32;
    nan[5] = std::numeric_limits<float>::quiet_NaN();
    hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 4}, nan.data());
    AllAttrs(d, 2);
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/nan.h5", "row 1, column 1");
  {
    Writer w(dir + "/badjson.h5");
    hid_t d = w.Dataset("features", H5T_NATIVE_FLOAT, {2, 4}, f32.data());
    AllAttrs(d, 2, "options");
    StringAttr(d, "options", "{oops");
    H5Dclose(d);
  }
  ExpectIoErrorNaming(dir + "/badjson.h5", "options");
}

TEST(FeatureFile, TruncatedFileIsRejected) {
  const std::string dir = test::TempDir();
  const std::string full = dir + "/full.h5";
  WriteFeatureFile(full, Descriptors::Random(500, 512), SampleMeta());
  const auto size = fs::file_size(full);
  for (double fraction : {0.9, 0.5, 0.1, 0.001}) {
    const std::string cut = dir + "/cut" +
                            std::to_string(static_cast<int>(fraction * 1000)) +
                            ".h5";
    {
      std::ifstream in(full, std::ios::binary);
      std::string bytes(
          static_cast<size_t>(static_cast<double>(size) * fraction), '\0');
      in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      std::ofstream(cut, std::ios::binary) << bytes;
    }
    ExpectIoErrorNaming(cut, "");
  }
}

// FeatureFileWriter streams rows chunk by chunk into the same format.
TEST(FeatureFileWriter, StreamsRowsAndReadsBackLikeWriteFeatureFile) {
  const std::string dir = test::TempDir();
  const Descriptors x = Sample(1000, 6);
  {
    FeatureFileWriter w(dir + "/s.h5", 6, /*chunk_rows=*/64);
    for (int r = 0; r < x.rows(); ++r) w.Append(x.row(r).data());
    EXPECT_EQ(w.rows(), 1000);
    // Nothing under the target name until Commit().
    EXPECT_FALSE(fs::exists(dir + "/s.h5"));
    w.Commit(SampleMeta());
  }
  FeatureFileMeta m;
  const Descriptors y = ReadFeatureFile(dir + "/s.h5", &m);
  EXPECT_EQ(y, x);
  EXPECT_EQ(m.frame_count, 1000);
  EXPECT_EQ(m.method, "fhdof");
  // Only the published file is left.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(FeatureFileWriter, RewriteChangesFlushedAndBufferedRows) {
  const std::string dir = test::TempDir();
  Descriptors x = Sample(10, 3);
  FeatureFileWriter w(dir + "/r.h5", 3, /*chunk_rows=*/4);
  for (int r = 0; r < x.rows(); ++r) w.Append(x.row(r).data());
  const float row[3] = {9.0f, 8.0f, 7.0f};
  w.Rewrite(0, row);  // flushed chunk
  w.Rewrite(9, row);  // still buffered
  w.Commit(SampleMeta());
  x.row(0) << 9.0f, 8.0f, 7.0f;
  x.row(9) << 9.0f, 8.0f, 7.0f;
  EXPECT_EQ(ReadFeatureFile(dir + "/r.h5"), x);
}

TEST(FeatureFileWriter, WithoutCommitNothingIsLeft) {
  const std::string dir = test::TempDir();
  const Descriptors x = Sample(300, 4);
  {
    FeatureFileWriter w(dir + "/gone.h5", 4, 16);
    for (int r = 0; r < x.rows(); ++r) w.Append(x.row(r).data());
  }  // destroyed (exception, stop) before Commit
  EXPECT_TRUE(fs::is_empty(dir));
  Descriptors bad = Sample(40, 4);
  bad(33, 2) = std::numeric_limits<float>::quiet_NaN();
  try {
    FeatureFileWriter w(dir + "/nan.h5", 4, 16);
    for (int r = 0; r < bad.rows(); ++r) w.Append(bad.row(r).data());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 33, column 2"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(FeatureFileWriter(dir + "/no/such/folder/x.h5", 4), IoError);
}

TEST(FeatureFileWriter, DatasetIsExtendibleAndChunked) {
  const std::string dir = test::TempDir();
  WriteFeatureFile(dir + "/c.h5", Sample(700, 5), SampleMeta());
  const hid_t f = H5Fopen((dir + "/c.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "features", H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t dims[2], max_dims[2];
  H5Sget_simple_extent_dims(space, dims, max_dims);
  EXPECT_EQ(dims[0], 700u);
  EXPECT_EQ(max_dims[0], H5S_UNLIMITED);
  EXPECT_EQ(max_dims[1], 5u);
  const hid_t dcpl = H5Dget_create_plist(d);
  hsize_t chunk[2] = {0, 0};
  EXPECT_EQ(H5Pget_chunk(dcpl, 2, chunk), 2);
  EXPECT_EQ(chunk[0], 256u);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

}  // namespace
}  // namespace artis::io
