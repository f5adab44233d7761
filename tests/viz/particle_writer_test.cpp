// Round trip of the particle output contract: .vtp files read back with VTK's own reader, the
// .pvd collection parsed as XML, every array checked for name, type, components and values.
#include "viz/particle_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;

fs::path fresh_directory(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("mesosph_viz_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Five particles with one array of every kind the solver writes.
PointCloud sample_cloud(double shift) {
  constexpr int points = 5;
  PointCloud cloud;
  PointArray pressure{"pressure", 1, ArrayType::Float32, {}};
  PointArray velocity{"velocity", 3, ArrayType::Float64, {}};
  PointArray stress{"stress", 9, ArrayType::Float32, {}};
  PointArray id{"id", 1, ArrayType::Int32, {}};
  PointArray global_id{"global_id", 1, ArrayType::Int64, {}};
  for (int i = 0; i < points; ++i) {
    cloud.xyz.insert(cloud.xyz.end(), {0.1 * i + shift, 0.2 * i, 1.0 / 3.0 + i});
    pressure.values.push_back(-1.5e3 * i + 0.25);
    velocity.values.insert(velocity.values.end(), {1.0 / 7.0 * i, -2.5 + shift, 1e-12 * i});
    for (int c = 0; c < 9; ++c) stress.values.push_back(100.0 * i + c + 0.5);
    id.values.push_back(i - 2);
    global_id.values.push_back(5'000'000'000.0 + i);  // beyond 32 bits
  }
  cloud.arrays = {pressure, velocity, stress, id, global_id};
  return cloud;
}

int vtk_type_of(ArrayType type) {
  switch (type) {
    case ArrayType::Float32:
      return VTK_FLOAT;
    case ArrayType::Float64:
      return VTK_DOUBLE;
    case ArrayType::Int32:
      return VTK_TYPE_INT32;
    case ArrayType::Int64:
      return VTK_TYPE_INT64;
  }
  return -1;
}

// What a value looks like after storage in its declared type.
double stored(ArrayType type, double value) {
  return type == ArrayType::Float32 ? static_cast<double>(static_cast<float>(value)) : value;
}

void expect_same_cloud(const fs::path& file, const PointCloud& cloud) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  const vtkIdType points = static_cast<vtkIdType>(cloud.xyz.size() / 3);
  ASSERT_EQ(data->GetNumberOfPoints(), points) << file;
  EXPECT_EQ(data->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(data->GetNumberOfVerts(), points) << "one vertex cell per particle";
  for (vtkIdType p = 0; p < points; ++p) {
    double xyz[3];
    data->GetPoint(p, xyz);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(xyz[k], cloud.xyz[static_cast<std::size_t>(3 * p + k)]);
  }
  ASSERT_EQ(data->GetPointData()->GetNumberOfArrays(), static_cast<int>(cloud.arrays.size()));
  for (const auto& expected : cloud.arrays) {
    SCOPED_TRACE(expected.name);
    vtkDataArray* array = data->GetPointData()->GetArray(expected.name.c_str());
    ASSERT_NE(array, nullptr);
    EXPECT_EQ(array->GetDataType(), vtk_type_of(expected.type));
    ASSERT_EQ(array->GetNumberOfComponents(), expected.components);
    ASSERT_EQ(array->GetNumberOfTuples(), points);
    for (vtkIdType p = 0; p < points; ++p)
      for (int c = 0; c < expected.components; ++c) {
        const auto index = static_cast<std::size_t>(p * expected.components + c);
        EXPECT_EQ(array->GetComponent(p, c), stored(expected.type, expected.values[index]));
      }
  }
}

TEST(PvdSeriesWriter, RoundTripsEveryArrayAndTheCollection) {
  const auto dir = fresh_directory("round_trip") / "out";  // created by the writer
  const double times[] = {0.0, 1.0 / 3.0, 0.125};
  {
    PvdSeriesWriter writer(dir);
    for (int frame = 0; frame < 3; ++frame) {
      writer.write(times[frame], sample_cloud(frame));
      EXPECT_EQ(writer.frames(), static_cast<std::size_t>(frame + 1));
    }
  }

  for (int frame = 0; frame < 3; ++frame) {
    const auto file = dir / ("particles_00000" + std::to_string(frame) + ".vtp");
    SCOPED_TRACE(file.string());
    expect_same_cloud(file, sample_cloud(frame));
    const std::string text = read_text(file);
    EXPECT_EQ(text.find("<AppendedData"), std::string::npos) << "must be inline, not appended";
    EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
    EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(text.find("compressor=\"vtkLZ4DataCompressor\""), std::string::npos);
  }

  // The collection lists every frame with its exact time, in order, by relative file name.
  std::unique_ptr<vtkXMLDataElement, void (*)(vtkXMLDataElement*)> root(
      vtkXMLUtilities::ReadElementFromFile((dir / "particles.pvd").c_str()),
      [](vtkXMLDataElement* element) { element->Delete(); });
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
  for (int frame = 0; frame < 3; ++frame) {
    vtkXMLDataElement* dataset = collection->GetNestedElement(frame);
    EXPECT_STREQ(dataset->GetName(), "DataSet");
    EXPECT_EQ(std::strtod(dataset->GetAttribute("timestep"), nullptr), times[frame]);
    EXPECT_EQ(std::string(dataset->GetAttribute("file")),
              "particles_00000" + std::to_string(frame) + ".vtp");
  }

  // Nothing but the finished files is left behind.
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
  }
  EXPECT_EQ(entries, 4);
  fs::remove_all(dir.parent_path());
}

TEST(PvdSeriesWriter, CustomStemAndEmptyCloud) {
  const auto dir = fresh_directory("stem");
  PvdSeriesWriter writer(dir, "walls");
  writer.write(2.5, PointCloud{});
  EXPECT_TRUE(fs::exists(dir / "walls_000000.vtp"));
  EXPECT_NE(read_text(dir / "walls.pvd").find("file=\"walls_000000.vtp\""), std::string::npos);
  expect_same_cloud(dir / "walls_000000.vtp", PointCloud{});
  fs::remove_all(dir);
}

TEST(PvdSeriesWriter, RejectsMalformedCloudNamingFileAndArray) {
  const auto dir = fresh_directory("malformed");
  PvdSeriesWriter writer(dir);
  PointCloud cloud = sample_cloud(0.0);
  cloud.arrays[2].values.pop_back();
  try {
    writer.write(0.0, cloud);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("particles_000000.vtp"), std::string::npos) << message;
    EXPECT_NE(message.find("stress"), std::string::npos) << message;
  }
  EXPECT_EQ(writer.frames(), 0u);
  EXPECT_FALSE(fs::exists(dir / "particles_000000.vtp"));

  cloud = sample_cloud(0.0);
  cloud.arrays[3].values[0] = 0.5;  // not an integer
  EXPECT_THROW(writer.write(0.0, cloud), std::runtime_error);
  cloud = sample_cloud(0.0);
  cloud.arrays[1].name = "pressure";  // repeated
  EXPECT_THROW(writer.write(0.0, cloud), std::runtime_error);
  cloud = sample_cloud(0.0);
  cloud.arrays[4].values[0] = 9.3e18;  // beyond Int64
  EXPECT_THROW(writer.write(0.0, cloud), std::runtime_error);
  cloud = sample_cloud(0.0);
  cloud.arrays[0].components = 0;
  EXPECT_THROW(writer.write(0.0, cloud), std::runtime_error);
  cloud = sample_cloud(0.0);
  cloud.xyz.pop_back();
  EXPECT_THROW(writer.write(0.0, cloud), std::runtime_error);
  EXPECT_THROW(writer.write(std::nan(""), sample_cloud(0.0)), std::runtime_error);
  EXPECT_EQ(writer.frames(), 0u);
  EXPECT_FALSE(fs::exists(dir / "particles.pvd"));

  EXPECT_THROW(PvdSeriesWriter(dir, "a/b"), std::runtime_error);
  EXPECT_THROW(PvdSeriesWriter(dir, "say\"hi"), std::runtime_error);
  EXPECT_THROW(PvdSeriesWriter(dir, ""), std::runtime_error);
  fs::remove_all(dir);
}

// An unstable run must still be inspectable: NaN in float data is written, not refused.
TEST(PvdSeriesWriter, KeepsNanInFloatArrays) {
  const auto dir = fresh_directory("nan");
  PointCloud cloud = sample_cloud(0.0);
  cloud.arrays[0].values[1] = std::nan("");
  cloud.arrays[1].values[4] = std::nan("");
  PvdSeriesWriter writer(dir);
  writer.write(0.0, cloud);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / "particles_000000.vtp").c_str());
  reader->Update();
  vtkPointData* data = reader->GetOutput()->GetPointData();
  EXPECT_TRUE(std::isnan(data->GetArray("pressure")->GetComponent(1, 0)));
  EXPECT_TRUE(std::isnan(data->GetArray("velocity")->GetComponent(1, 1)));
  EXPECT_EQ(data->GetArray("pressure")->GetComponent(2, 0), stored(ArrayType::Float32, -2999.75));
  fs::remove_all(dir);
}

TEST(PvdSeriesWriter, FailedWriteNamesTheFileAndLeavesNoTemporary) {
  const auto dir = fresh_directory("blocked");
  PvdSeriesWriter writer(dir);
  writer.write(0.0, sample_cloud(0.0));
  // A directory where the next frame should go: the final rename must fail.
  fs::create_directories(dir / "particles_000001.vtp" / "blocker");
  try {
    writer.write(1.0, sample_cloud(1.0));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("particles_000001.vtp"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(writer.frames(), 1u);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_NE(entry.path().filename().string().front(), '.') << "temporary left: " << entry.path();
  // The collection still lists only the frame that exists.
  const std::string pvd = read_text(dir / "particles.pvd");
  EXPECT_NE(pvd.find("particles_000000.vtp"), std::string::npos);
  EXPECT_EQ(pvd.find("particles_000001.vtp"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mesosph::viz
