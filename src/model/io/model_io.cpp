#include "model/io/model_io.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "model/error.h"

namespace igacast {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, -1, "file", "cannot be opened for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ModelFormat detectFormat(const std::string& c) {
  size_t i = 0;
  while (i < c.size() && std::isspace(static_cast<unsigned char>(c[i]))) ++i;
  if (i < c.size() && c[i] == '{') {
    // The project's model format names itself in the "format" field.
    if (c.find("\"nurbs-volume-model\"") != std::string::npos) return ModelFormat::Json;
    return ModelFormat::Unknown;
  }
  if (c.compare(i, 10, "MFEM NURBS") == 0) return ModelFormat::Mfem;
  // A .vtu names its root element near the top (appended data may follow in raw bytes).
  if (i < c.size() && c[i] == '<' && c.substr(0, 4096).find("<VTKFile") != std::string::npos)
    return ModelFormat::Vtu;
  if (i < c.size() && c[i] == '<' && c.find("<Geometry") != std::string::npos)
    return ModelFormat::Gismo;
  return ModelFormat::Unknown;
}

const char* formatName(ModelFormat f) {
  switch (f) {
    case ModelFormat::Json:
      return "nurbs-volume-model (JSON)";
    case ModelFormat::Gismo:
      return "G+Smo XML";
    case ModelFormat::Mfem:
      return "MFEM NURBS mesh";
    case ModelFormat::Vtu:
      return "VTK .vtu";
    case ModelFormat::Unknown:
      break;
  }
  return "unknown";
}

NurbsModel loadModel(const std::string& path, const std::vector<AttributeFile>& extra) {
  const std::string content = readTextFile(path);
  const ModelFormat f = detectFormat(content);
  NurbsModel m;
  MfemDofMap dofs;
  switch (f) {
    case ModelFormat::Json:
      m = readJsonModel(content, path);
      break;
    case ModelFormat::Gismo:
      m = readGismoModel(content, path);
      break;
    case ModelFormat::Mfem:
      m = readMfemModel(content, path, &dofs);
      break;
    case ModelFormat::Vtu:
      m = readVtuModel(content, path);
      break;
    case ModelFormat::Unknown:
      throw ModelError(path, -1, "format",
                       "not a recognised model file (expected nurbs-volume-model JSON, G+Smo "
                       "XML, an MFEM NURBS mesh or a VTK .vtu of Bezier or Lagrange hexahedra)");
  }
  for (const AttributeFile& a : extra) {
    if (f != ModelFormat::Mfem)
      throw ModelError(a.path, -1, "--attribute-file",
                       fmt::format("attribute files are MFEM GridFunctions; {} is a {} model", path,
                                   formatName(f)));
    addMfemGridFunction(m, dofs, a.name, a.path);
  }
  validateModel(m);
  addCoordinateAttributes(m);
  return m;
}

}  // namespace igacast
