#include "viz/png_file.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <stdexcept>
#include <string>

#include "solver/scenario/atomic_write.hpp"

namespace mesosph::viz {

void write_rgba_png(const std::filesystem::path& file, int width, int height,
                    std::span<const std::uint8_t> rgba_bottom_up) {
  const auto expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
  if (width <= 0 || height <= 0 || rgba_bottom_up.size() != expected)
    throw std::runtime_error("cannot write " + file.string() + ": image of " +
                             std::to_string(width) + "x" + std::to_string(height) + " needs " +
                             std::to_string(expected) + " RGBA bytes, got " +
                             std::to_string(rgba_bottom_up.size()));

  // The writer only reads the pixels, so the caller's buffer is wrapped without a copy.
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(4);
  pixels->SetArray(const_cast<std::uint8_t*>(rgba_bottom_up.data()),
                   static_cast<vtkIdType>(expected), 1);
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(pixels);

  scenario::write_file_atomically(file, [&](const std::filesystem::path& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetCompressionLevel(1);
    writer->SetFileName(temporary.c_str());
    writer->Write();
    if (writer->GetErrorCode() != 0)
      throw std::runtime_error("cannot write " + file.string() + ": vtkPNGWriter error " +
                               std::to_string(writer->GetErrorCode()));
  });
}

}  // namespace mesosph::viz
