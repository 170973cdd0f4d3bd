// The SPIR-V modules compiled from src/gpu/shaders/ at build time and embedded in
// the binary (shaders.cmake, embed_spv.cmake): found by name, so the executable
// runs from any directory with no shader files beside it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace igacast::gpu {

struct EmbeddedShader {
  const char* name;       // "selftest_float": the stem, plus _float/_double for scalar pairs
  const uint32_t* words;  // SPIR-V words, the magic number first
  std::size_t wordCount;
};

// Every embedded module, in the order CMake added them.
std::span<const EmbeddedShader> embeddedShaders();

// The module called `name`; GpuError listing the known names when there is none.
const EmbeddedShader& embeddedShader(std::string_view name);

namespace detail {
// Defined in the generated embedded_shaders.cpp.
extern const EmbeddedShader kEmbeddedShaders[];
extern const std::size_t kEmbeddedShaderCount;
}  // namespace detail

}  // namespace igacast::gpu
