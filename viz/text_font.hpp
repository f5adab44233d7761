#pragma once
// The project's text font. VTK's embedded font drops Greek letters (sigma, tau, theta), so text is
// drawn from the DejaVu Sans TrueType file (Debian package fonts-dejavu-core).
#include <filesystem>

class vtkTextProperty;

namespace mesosph::viz {

// The DejaVu Sans file; throws std::runtime_error naming the path looked for when it is missing.
const std::filesystem::path& dejavu_sans_font_file();

// Points `text` at DejaVu Sans, keeping its size and colour.
void use_dejavu_sans(vtkTextProperty* text);

}  // namespace mesosph::viz
