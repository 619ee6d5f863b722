// io::WriteMatrixFile / ReadMatrixFile (matrix_file.h): a round trip keeps
// every cell (non-finite ones included), the orientation and the attributes;
// malformed files are rejected with an IoError naming the file.
#include "artis/io/matrix_file.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "artis/io/feature_file.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::io {
namespace {
namespace fs = std::filesystem;

void ExpectIoErrorNaming(const std::string& path, const std::string& needle) {
  try {
    ReadMatrixFile(path);
    FAIL() << "no error for " << path;
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fs::path(path).filename().string()), std::string::npos)
        << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

// A hand-made file: dataset `name` of `dims` floats (1.0) and, when
// `attributes` is non-null, the string attribute "attributes".
void WriteRaw(const std::string& path,
              const char* name,
              const std::vector<hsize_t>& dims,
              const char* attributes) {
  hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  const std::vector<float> ones(n, 1.0f);
  hid_t space =
      H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(
      file, name, H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, ones.data());
  if (attributes != nullptr) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(d, "attributes", type, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, &attributes);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(type);
  }
  H5Dclose(d);
  H5Sclose(space);
  H5Fclose(file);
}

TEST(MatrixFile, RoundTripKeepsCellsOrientationAndAttributes) {
  const std::string path = test::TempDir() + "/m.h5";
  MatrixXf m(3, 5);  // rows = reference frames, columns = observation frames
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 5; ++j) m(i, j) = 10.0f * i + j + 0.25f;
  m(1, 2) = -std::numeric_limits<float>::infinity();  // below a threshold
  m(2, 4) = std::numeric_limits<float>::quiet_NaN();
  const std::string attrs = R"({"method":"fhdof","ref_frame_offset":4})";
  WriteMatrixFile(path, m, attrs);
  std::string got_attrs;
  const MatrixXf back = ReadMatrixFile(path, &got_attrs);
  ASSERT_EQ(back.rows(), 3);
  ASSERT_EQ(back.cols(), 5);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (i == 2 && j == 4) {
        EXPECT_TRUE(std::isnan(back(i, j)));
      } else {
        EXPECT_EQ(back(i, j), m(i, j)) << i << "," << j;
      }
    }
  }
  EXPECT_EQ(got_attrs, attrs);
  EXPECT_EQ(back(0, 3), 3.25f);  // reference 0, observation 3: not transposed
  // The default attributes are an empty JSON object; null pointer is fine.
  WriteMatrixFile(path, MatrixXf::Zero(0, 0));
  EXPECT_EQ(ReadMatrixFile(path, &got_attrs).size(), 0);
  EXPECT_EQ(got_attrs, "{}");
  EXPECT_EQ(ReadMatrixFile(path).size(), 0);
}

TEST(MatrixFile, NonJsonAttributesAreRefusedAndNothingIsWritten) {
  const std::string path = test::TempDir() + "/bad.h5";
  EXPECT_THROW(WriteMatrixFile(path, MatrixXf::Ones(2, 2), "[1, 2]"),
               std::invalid_argument);
  EXPECT_THROW(WriteMatrixFile(path, MatrixXf::Ones(2, 2), "{oops"),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST(MatrixFile, MalformedFilesAreRejectedNamingTheFile) {
  const std::string dir = test::TempDir();
  ExpectIoErrorNaming(dir + "/missing.h5", "no such file");
  std::ofstream(dir + "/text.h5") << "this is not HDF5";
  ExpectIoErrorNaming(dir + "/text.h5", "not an HDF5 file");
  WriteRaw(dir + "/other.h5", "features", {2, 3}, "{}");
  ExpectIoErrorNaming(dir + "/other.h5", "no dataset 'matrix'");
  WriteRaw(dir + "/3d.h5", "matrix", {2, 2, 2}, "{}");
  ExpectIoErrorNaming(dir + "/3d.h5", "not 2-D");
  WriteRaw(dir + "/noattr.h5", "matrix", {2, 3}, nullptr);
  try {
    std::string attrs;
    ReadMatrixFile(dir + "/noattr.h5", &attrs);
    FAIL() << "a matrix file without attributes was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("attributes"), std::string::npos)
        << e.what();
  }
  // A valid hand-made file reads (the helper is not the reason for the
  // errors above).
  WriteRaw(dir + "/ok.h5", "matrix", {2, 3}, "{}");
  EXPECT_EQ(ReadMatrixFile(dir + "/ok.h5").sum(), 6.0f);
}

TEST(MatrixFile, TruncatedFileIsRejected) {
  const std::string dir = test::TempDir();
  const std::string full = dir + "/full.h5";
  WriteMatrixFile(full, MatrixXf::Random(200, 300), "{}");
  const auto size = fs::file_size(full);
  for (double fraction : {0.9, 0.5, 0.01}) {
    const std::string cut =
        dir + "/cut" + std::to_string(static_cast<int>(fraction * 100)) + ".h5";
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

// Found by fuzz_feature_file: a small file whose dataset claims a huge extent
// made the readers allocate it (std::bad_alloc, or gigabytes of fill values
// read). A dataset whose data was never written is an IoError now.
TEST(MatrixFile, DatasetWithoutStoredDataIsRejected) {
  for (const char* name : {"matrix", "features"}) {
    const std::string path = test::TempDir() + "/unwritten_" + name + ".h5";
    {
      hid_t file =
          H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      const hsize_t dims[2] = {1000000, 500000};  // 2 TB of floats
      hid_t space = H5Screate_simple(2, dims, nullptr);
      hid_t d = H5Dcreate2(file,
                           name,
                           H5T_IEEE_F32LE,
                           space,
                           H5P_DEFAULT,
                           H5P_DEFAULT,
                           H5P_DEFAULT);
      H5Dclose(d);
      H5Sclose(space);
      H5Fclose(file);
    }
    EXPECT_LT(fs::file_size(path), 100000u);
    try {
      if (std::string(name) == "matrix") {
        ReadMatrixFile(path);
      } else {
        ReadFeatureFile(path);
      }
      FAIL() << "an unwritten " << name << " dataset was read";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("not (completely) stored"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace artis::io
