// The OSMesa context renders a known scene into its own buffer: a red square on white.
#include "viz/osmesa_render_context.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace mesosph::viz {
namespace {

using Rgba = std::array<int, 4>;

Rgba pixel(const OsmesaRenderContext& context, int x, int y_from_bottom) {
  const auto at = static_cast<std::size_t>(y_from_bottom * context.width() + x) * 4;
  const auto rgba = context.rgba();
  return {rgba[at], rgba[at + 1], rgba[at + 2], rgba[at + 3]};
}

testing::AssertionResult near(const Rgba& actual, const Rgba& expected) {
  for (int k = 0; k < 4; ++k)
    if (std::abs(actual[static_cast<std::size_t>(k)] - expected[static_cast<std::size_t>(k)]) > 2)
      return testing::AssertionFailure() << "pixel is (" << actual[0] << ", " << actual[1] << ", "
                                         << actual[2] << ", " << actual[3] << ")";
  return testing::AssertionSuccess();
}

// A unit square facing the camera, flat-coloured (no lighting) so its pixels are exact, seen by a
// parallel camera that shows a 2 x 2 window: the square covers the middle half in x and y.
struct SquareScene {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkActor> actor;

  explicit SquareScene(OsmesaRenderContext& context) {
    vtkNew<vtkPlaneSource> square;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(square->GetOutputPort());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
    renderer->SetBackground(1.0, 1.0, 1.0);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetPosition(0.0, 0.0, 5.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(1.0);
    renderer->ResetCameraClippingRange();
    context.window()->AddRenderer(renderer);
  }
};

constexpr Rgba red{255, 0, 0, 255};
constexpr Rgba white{255, 255, 255, 255};
constexpr Rgba blue{0, 0, 255, 255};

TEST(OsmesaRenderContext, RendersAKnownSceneIntoTheBuffer) {
  OsmesaRenderContext context(120, 120);
  SquareScene scene(context);
  context.render();

  ASSERT_EQ(context.rgba().size(), 120u * 120u * 4u);
  EXPECT_TRUE(near(pixel(context, 60, 60), red)) << "centre";
  EXPECT_TRUE(near(pixel(context, 35, 35), red)) << "inside, near the corner";
  EXPECT_TRUE(near(pixel(context, 5, 5), white)) << "background";
  EXPECT_TRUE(near(pixel(context, 115, 60), white)) << "right of the square";

  // The square spans the middle half: count its pixels (60 x 60, edges may round either way).
  int red_pixels = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x) red_pixels += near(pixel(context, x, y), red) ? 1 : 0;
  EXPECT_NEAR(red_pixels, 3600, 250);

  // A second render into the same buffer shows the change.
  scene.actor->GetProperty()->SetColor(0.0, 0.0, 1.0);
  context.render();
  EXPECT_TRUE(near(pixel(context, 60, 60), blue));
}

// GLEW (inside VTK) initialises completely only when the shim answers its GLX probe; otherwise VTK
// falls back to OpenGL 2.0 and re-runs glewInit on every Render.
TEST(OsmesaRenderContext, VtkSeesLlvmpipeWithModernOpenGl) {
  OsmesaRenderContext context(32, 32);
  SquareScene scene(context);
  context.render();
  int major = 0;
  int minor = 0;
  context.window()->GetOpenGLVersion(major, minor);
  EXPECT_GE(major * 10 + minor, 32) << major << "." << minor;
  const std::string capabilities = context.window()->ReportCapabilities();
  EXPECT_NE(capabilities.find("llvmpipe"), std::string::npos) << capabilities.substr(0, 300);
}

TEST(OsmesaRenderContext, RowsRunBottomUp) {
  OsmesaRenderContext context(100, 80);
  SquareScene scene(context);
  scene.actor->SetPosition(0.0, 0.75, 0.0);  // push the square up: it then fills the top rows
  context.render();
  EXPECT_TRUE(near(pixel(context, 50, 75), red)) << "top rows are last in the buffer";
  EXPECT_TRUE(near(pixel(context, 50, 5), white));
}

TEST(OsmesaRenderContext, WritesThePngAtomically) {
  OsmesaRenderContext context(64, 48);
  SquareScene scene(context);
  context.render();
  const auto dir =
      std::filesystem::temp_directory_path() / ("mesosph_viz_png_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "square.png";
  context.write_png(file);

  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 64);
  EXPECT_EQ(dims[1], 48);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 4);
  const auto* centre = static_cast<unsigned char*>(image->GetScalarPointer(32, 24, 0));
  EXPECT_TRUE(near({centre[0], centre[1], centre[2], centre[3]}, red));
  const auto* corner = static_cast<unsigned char*>(image->GetScalarPointer(1, 1, 0));
  EXPECT_TRUE(near({corner[0], corner[1], corner[2], corner[3]}, white));

  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "no temporary left beside the PNG";

  EXPECT_THROW(context.write_png(dir / "missing" / "square.png"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mesosph::viz
