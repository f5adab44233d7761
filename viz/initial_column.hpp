#pragma once
// The column at t = 0 rebuilt from scene.json, for pictures of a run that wrote no particle files
// (`output.particles = false`): the cell-centred lattice the run starts from, one layer of it in
// the x-y plane (the side view every picture takes), without the stress tests' jitter.
#include <vtkSmartPointer.h>

#include "viz/scene_file.hpp"

class vtkPolyData;

namespace mesosph::viz {

// Points at (offset + (i + 1/2) dx, (j + 1/2) dx, 0) for i < length / dx and j < height / dx,
// the counts rounded as the run rounds them.
vtkSmartPointer<vtkPolyData> initial_column(const SceneDescription& scene);

}  // namespace mesosph::viz
