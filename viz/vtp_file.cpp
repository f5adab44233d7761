#include "viz/vtp_file.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "solver/scenario/atomic_write.hpp"

namespace mesosph::viz {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& reason) {
  throw std::runtime_error("cannot write " + file.string() + ": " + reason);
}

template <typename Integer>
bool holds_integers_of(const std::vector<double>& values) {
  // [min, -min) is exactly the type's range in doubles: -min = max + 1 is a power of two, whereas
  // max itself rounds up to it for 64-bit types.
  constexpr double lowest = static_cast<double>(std::numeric_limits<Integer>::min());
  constexpr double beyond = -lowest;
  for (const double value : values)
    if (!(value >= lowest && value < beyond) || std::trunc(value) != value) return false;
  return true;
}

template <typename VtkArray, typename Element>
vtkSmartPointer<vtkDataArray> make_array(const PointArray& source) {
  auto array = vtkSmartPointer<VtkArray>::New();
  array->SetName(source.name.c_str());
  array->SetNumberOfComponents(source.components);
  array->SetNumberOfValues(static_cast<vtkIdType>(source.values.size()));
  Element* out = array->GetPointer(0);
  for (std::size_t i = 0; i < source.values.size(); ++i)
    out[i] = static_cast<Element>(source.values[i]);
  return array;
}

vtkSmartPointer<vtkDataArray> make_array(const PointArray& source) {
  switch (source.type) {
    case ArrayType::Float32:
      return make_array<vtkFloatArray, float>(source);
    case ArrayType::Float64:
      return make_array<vtkDoubleArray, double>(source);
    case ArrayType::Int32:
      return make_array<vtkTypeInt32Array, vtkTypeInt32>(source);
    case ArrayType::Int64:
      return make_array<vtkTypeInt64Array, vtkTypeInt64>(source);
  }
  throw std::logic_error("unknown ArrayType");
}

vtkSmartPointer<vtkPolyData> make_poly_data(const PointCloud& cloud) {
  const auto points = static_cast<vtkIdType>(cloud.xyz.size() / 3);

  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfValues(static_cast<vtkIdType>(cloud.xyz.size()));
  std::copy(cloud.xyz.begin(), cloud.xyz.end(), xyz->GetPointer(0));
  vtkNew<vtkPoints> positions;
  positions->SetData(xyz);

  // One vertex cell per particle; 32-bit connectivity and offsets halve their size on disk.
  vtkNew<vtkTypeInt32Array> offsets;
  vtkNew<vtkTypeInt32Array> connectivity;
  offsets->SetNumberOfValues(points + 1);
  connectivity->SetNumberOfValues(points);
  for (vtkIdType i = 0; i < points; ++i) {
    offsets->SetValue(i, static_cast<vtkTypeInt32>(i));
    connectivity->SetValue(i, static_cast<vtkTypeInt32>(i));
  }
  offsets->SetValue(points, static_cast<vtkTypeInt32>(points));
  vtkNew<vtkCellArray> vertices;
  vertices->SetData(offsets, connectivity);

  auto poly_data = vtkSmartPointer<vtkPolyData>::New();
  poly_data->SetPoints(positions);
  poly_data->SetVerts(vertices);
  for (const auto& array : cloud.arrays) poly_data->GetPointData()->AddArray(make_array(array));
  return poly_data;
}

}  // namespace

void validate_point_cloud(const PointCloud& cloud, const std::filesystem::path& file) {
  if (cloud.xyz.size() % 3 != 0)
    fail(file, "xyz holds " + std::to_string(cloud.xyz.size()) + " values, not a multiple of 3");
  const std::size_t points = cloud.xyz.size() / 3;
  if (points >= static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max()))
    fail(file, std::to_string(points) + " points exceed the 32-bit cell connectivity");
  std::set<std::string> names;
  for (const auto& array : cloud.arrays) {
    const std::string which = "array '" + array.name + "'";
    if (array.name.empty()) fail(file, "an array has an empty name");
    if (!names.insert(array.name).second) fail(file, which + " appears twice");
    if (array.components < 1)
      fail(file, which + " has " + std::to_string(array.components) + " components");
    const std::size_t expected = points * static_cast<std::size_t>(array.components);
    if (array.values.size() != expected)
      fail(file, which + " holds " + std::to_string(array.values.size()) + " values, expected " +
                     std::to_string(expected) + " (" + std::to_string(points) + " points x " +
                     std::to_string(array.components) + " components)");
    if (array.type == ArrayType::Int32 && !holds_integers_of<std::int32_t>(array.values))
      fail(file, which + " is Int32 but holds values that are not 32-bit integers");
    if (array.type == ArrayType::Int64 && !holds_integers_of<std::int64_t>(array.values))
      fail(file, which + " is Int64 but holds values that are not 64-bit integers");
  }
}

void write_vtp_file(const std::filesystem::path& file, const PointCloud& cloud,
                    VtpCompressor compressor) {
  validate_point_cloud(cloud, file);
  const auto poly_data = make_poly_data(cloud);
  scenario::write_file_atomically(file, [&](const std::filesystem::path& temporary) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(poly_data);
    writer->SetFileName(temporary.c_str());
    writer->SetDataModeToBinary();
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt64();
    switch (compressor) {
      case VtpCompressor::None:
        writer->SetCompressorTypeToNone();
        break;
      case VtpCompressor::Lz4:
        writer->SetCompressorTypeToLZ4();
        break;
      case VtpCompressor::Zlib:
        writer->SetCompressorTypeToZLib();
        break;
    }
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
      fail(file, "vtkXMLPolyDataWriter failed (error code " +
                     std::to_string(writer->GetErrorCode()) + ")");
  });
}

}  // namespace mesosph::viz
