#include "viz/text_font.hpp"

#include <vtkTextProperty.h>

#include <stdexcept>

namespace mesosph::viz {

const std::filesystem::path& dejavu_sans_font_file() {
  static const std::filesystem::path file{MESOSPH_DEJAVU_SANS_FILE};
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error("font file " + file.string() +
                             " not found (install the Debian package fonts-dejavu-core)");
  return file;
}

void use_dejavu_sans(vtkTextProperty* text) {
  text->SetFontFamily(VTK_FONT_FILE);
  text->SetFontFile(dejavu_sans_font_file().c_str());
}

}  // namespace mesosph::viz
