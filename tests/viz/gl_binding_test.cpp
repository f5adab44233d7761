// The start-up check that OpenGL resolved into OSMesa and GLEW's proc-address lookup into the shim.
#include "viz/gl_binding.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace mesosph::viz {
namespace {

std::string failure_of(const GlBinding& binding) {
  try {
    require_osmesa_binding(binding);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return {};
}

TEST(GlBinding, TestExecutableBindsToOsmesaAndTheShim) {
  const GlBinding binding = current_gl_binding();
  EXPECT_TRUE(
      std::filesystem::path(binding.gl_library).filename().string().starts_with("libOSMesa"))
      << binding.gl_library;
  EXPECT_FALSE(binding.shim_library.empty());
  EXPECT_EQ(binding.proc_address_library, binding.shim_library);
  EXPECT_NO_THROW(require_osmesa_binding(binding));
}

TEST(GlBinding, GlvndBindingFailsNamingBothLibraries) {
  // A real lookup through glvnd's libOpenGL, as a wrongly linked executable would see it.
  void* glvnd = dlopen("libOpenGL.so.0", RTLD_LAZY | RTLD_LOCAL);
  ASSERT_NE(glvnd, nullptr) << dlerror();
  GlBinding binding = current_gl_binding();
  binding.gl_library = library_defining(glvnd, "glGetString");
  dlclose(glvnd);
  ASSERT_NE(binding.gl_library.find("libOpenGL.so.0"), std::string::npos) << binding.gl_library;

  const std::string message = failure_of(binding);
  EXPECT_NE(message.find("glGetString resolved into"), std::string::npos) << message;
  EXPECT_NE(message.find("libOpenGL.so.0"), std::string::npos) << message;
  EXPECT_NE(message.find("expected libOSMesa"), std::string::npos) << message;
}

TEST(GlBinding, UnexportedShimFails) {
  GlBinding binding = current_gl_binding();
  binding.proc_address_library = "/usr/lib/x86_64-linux-gnu/libGLX.so.0";
  const std::string message = failure_of(binding);
  EXPECT_NE(message.find("glXGetProcAddressARB resolved into"), std::string::npos) << message;
  EXPECT_NE(message.find("libGLX.so.0"), std::string::npos) << message;

  binding = current_gl_binding();
  binding.gl_library.clear();
  EXPECT_NE(failure_of(binding).find("resolved into 'nothing'"), std::string::npos);
}

// The same executable with glvnd's libOpenGL preloaded binds glGetString wrongly: the render
// context must refuse to start, loudly, instead of drawing black images.
TEST(GlBinding, PreloadedGlvndMakesTheContextRefuseToRender) {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string command =
      "LD_PRELOAD=libOpenGL.so.0 ASAN_OPTIONS=\"$ASAN_OPTIONS:verify_asan_link_order=0\" '" +
      self.string() + "' --gtest_filter=OsmesaRenderContext.RendersAKnownSceneIntoTheBuffer 2>&1";
  FILE* child = popen(command.c_str(), "r");
  ASSERT_NE(child, nullptr);
  std::string output;
  std::array<char, 4096> chunk{};
  while (std::fgets(chunk.data(), static_cast<int>(chunk.size()), child) != nullptr)
    output += chunk.data();
  const int status = pclose(child);
  EXPECT_NE(status, 0) << output;
  EXPECT_NE(output.find("refusing to render"), std::string::npos) << output;
  EXPECT_NE(output.find("libOpenGL.so.0"), std::string::npos) << output;
}

}  // namespace
}  // namespace mesosph::viz
