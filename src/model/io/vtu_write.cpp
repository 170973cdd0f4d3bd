#include <cstring>

#include <fmt/format.h>

#include "model/io/vtk_hex.h"
#include "model/io/vtu.h"
#include "model/io/vtu_codec.h"

namespace igacast {

namespace {

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

struct Array {
  std::string type, name;
  int components = 1;
  std::vector<uint8_t> bytes;
  bool tuples = false;        // write NumberOfTuples (FieldData arrays need it)
  std::vector<double> ascii;  // the same values, for the ascii encoding
};

template <typename T>
Array makeArray(const char* type, std::string name, int components, const std::vector<T>& v) {
  Array a{type, std::move(name), components, {}, false, {}};
  a.bytes.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());  // little-endian host
  a.ascii.assign(v.begin(), v.end());
  return a;
}

class Writer {
 public:
  explicit Writer(const VtuWriteOptions& o) : o_(o) {}

  void array(std::string& out, const Array& a, const char* indent) {
    out += fmt::format("{}<DataArray type=\"{}\" Name=\"{}\"", indent, a.type, xmlEscape(a.name));
    if (a.components != 1) out += fmt::format(" NumberOfComponents=\"{}\"", a.components);
    if (a.tuples) out += fmt::format(" NumberOfTuples=\"{}\"", a.ascii.size() / a.components);
    if (o_.encoding == VtuEncoding::Ascii) {
      out += " format=\"ascii\">\n";
      out += indent;
      for (size_t i = 0; i < a.ascii.size(); ++i)
        out += fmt::format("{}{}", i ? " " : "  ", a.ascii[i]);
      out += fmt::format("\n{}</DataArray>\n", indent);
      return;
    }
    const vtu::EncodedArray e = vtu::encodeBlocks(
        a.bytes.data(), a.bytes.size(), o_.encoding == VtuEncoding::Compressed, o_.headerBytes);
    if (o_.appended) {
      out += fmt::format(" format=\"appended\" offset=\"{}\"/>\n", appended_.size());
      if (o_.rawAppended) {
        appended_.append(e.header.begin(), e.header.end());
        appended_.append(e.data.begin(), e.data.end());
      } else {
        appended_ += encoded(e);
      }
      return;
    }
    out += fmt::format(" format=\"binary\">\n{}  {}\n{}</DataArray>\n", indent, encoded(e), indent);
  }

  std::string encoded(const vtu::EncodedArray& e) const {
    if (o_.encoding == VtuEncoding::Compressed)  // two base64 streams, as VTK
      return vtu::base64Encode(e.header.data(), e.header.size()) +
             vtu::base64Encode(e.data.data(), e.data.size());
    std::vector<uint8_t> all = e.header;
    all.insert(all.end(), e.data.begin(), e.data.end());
    return vtu::base64Encode(all.data(), all.size());
  }

  const std::string& appended() const { return appended_; }

 private:
  const VtuWriteOptions& o_;
  std::string appended_;
};

}  // namespace

std::string writeVtuModel(const NurbsModel& model, const CellSet& cells, const VtuWriteOptions& o) {
  std::vector<int> keep;  // the model's own attributes, without x, y, z
  for (size_t a = 0; a < model.attributeNames.size(); ++a) {
    const std::string& n = model.attributeNames[a];
    if (n != "x" && n != "y" && n != "z") keep.push_back(static_cast<int>(a));
  }
  std::string weightName = "RationalWeights";
  while (model.attributeIndex(weightName) >= 0) weightName += "_";

  const size_t nc = cells.count();
  size_t np = 0;
  for (size_t c = 0; c < nc; ++c) np += static_cast<size_t>(cells.controlCount(c));
  std::vector<double> points, weights;
  std::vector<std::vector<double>> attrs(keep.size());
  std::vector<int64_t> connectivity, offsets, cellIds, patchIds;
  std::vector<int32_t> degrees;
  std::vector<uint8_t> types(nc, static_cast<uint8_t>(vtkhex::kBezierHexahedron));
  points.reserve(3 * np);
  weights.reserve(np);
  connectivity.reserve(np);
  for (size_t c = 0; c < nc; ++c) {
    const std::array<int, 3> deg = {cells.degree[c][0], cells.degree[c][1], cells.degree[c][2]};
    for (const int q : vtkhex::lexicographicOfVtk(deg)) {
      const glm::dvec3 x = cells.point(c, q);
      connectivity.push_back(static_cast<int64_t>(weights.size()));
      points.insert(points.end(), {x.x, x.y, x.z});
      weights.push_back(cells.weight(c, q));
      for (size_t a = 0; a < keep.size(); ++a) attrs[a].push_back(cells.attribute(keep[a], c, q));
    }
    offsets.push_back(static_cast<int64_t>(connectivity.size()));
    degrees.insert(degrees.end(), deg.begin(), deg.end());
    cellIds.push_back(static_cast<int64_t>(c));
    patchIds.push_back(cells.patch[c]);
  }

  Writer w(o);
  std::string s = "<?xml version=\"1.0\"?>\n";
  s += fmt::format(
      "<VTKFile type=\"UnstructuredGrid\" version=\"2.2\" byte_order=\"LittleEndian\" "
      "header_type=\"{}\"{}>\n",
      o.headerBytes == 4 ? "UInt32" : "UInt64",
      o.encoding == VtuEncoding::Compressed ? " compressor=\"vtkZLibDataCompressor\"" : "");
  s += "  <UnstructuredGrid>\n";
  if (!model.name.empty()) {
    s += "    <FieldData>\n";
    const std::vector<uint8_t> name(model.name.begin(), model.name.end());
    Array n{"UInt8", "model_name", 1, name, true, std::vector<double>(name.begin(), name.end())};
    w.array(s, n, "      ");
    s += "    </FieldData>\n";
  }
  s += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", weights.size(), nc);
  s += fmt::format("      <PointData RationalWeights=\"{}\">\n", xmlEscape(weightName));
  w.array(s, makeArray("Float64", weightName, 1, weights), "        ");
  for (size_t a = 0; a < keep.size(); ++a)
    w.array(s, makeArray("Float64", model.attributeNames[keep[a]], 1, attrs[a]), "        ");
  s += "      </PointData>\n";
  s += "      <CellData HigherOrderDegrees=\"HigherOrderDegrees\">\n";
  w.array(s, makeArray("Int32", "HigherOrderDegrees", 3, degrees), "        ");
  w.array(s, makeArray("Int64", "patch", 1, patchIds), "        ");
  w.array(s, makeArray("Int64", "cell", 1, cellIds), "        ");
  s += "      </CellData>\n      <Points>\n";
  w.array(s, makeArray("Float64", "Points", 3, points), "        ");
  s += "      </Points>\n      <Cells>\n";
  w.array(s, makeArray("Int64", "connectivity", 1, connectivity), "        ");
  w.array(s, makeArray("Int64", "offsets", 1, offsets), "        ");
  w.array(s, makeArray("UInt8", "types", 1, types), "        ");
  s += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  if (o.appended) {
    s += fmt::format("  <AppendedData encoding=\"{}\">\n   _", o.rawAppended ? "raw" : "base64");
    s += w.appended();
    s += "\n  </AppendedData>\n";
  }
  s += "</VTKFile>\n";
  return s;
}

}  // namespace igacast
