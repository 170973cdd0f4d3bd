#include "gpu/shader_registry.h"

#include <string>

#include "gpu/error.h"

namespace igacast::gpu {

std::span<const EmbeddedShader> embeddedShaders() {
  return {detail::kEmbeddedShaders, detail::kEmbeddedShaderCount};
}

const EmbeddedShader& embeddedShader(std::string_view name) {
  for (const EmbeddedShader& s : embeddedShaders())
    if (name == s.name) return s;
  std::string known;
  for (const EmbeddedShader& s : embeddedShaders())
    known += (known.empty() ? "" : ", ") + std::string(s.name);
  throw GpuError("no embedded shader named '" + std::string(name) +
                 "' (embedded: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace igacast::gpu
