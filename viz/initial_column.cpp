#include "viz/initial_column.hpp"

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace mesosph::viz {

vtkSmartPointer<vtkPolyData> initial_column(const SceneDescription& scene) {
  const double dx = scene.spacing_m;
  // scene.json gives the lattice's own length and height (whole spacings), so the counts are
  // exact up to rounding.
  const auto count = [dx](double side) { return std::max(1L, std::lround(side / dx)); };
  const long nx = count(scene.column_length_m), ny = count(scene.column_height_m);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(nx * ny);
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i)
      points->InsertNextPoint(scene.column_offset_m + (static_cast<double>(i) + 0.5) * dx,
                              (static_cast<double>(j) + 0.5) * dx, 0.0);
  auto column = vtkSmartPointer<vtkPolyData>::New();
  column->SetPoints(points);
  return column;
}

}  // namespace mesosph::viz
