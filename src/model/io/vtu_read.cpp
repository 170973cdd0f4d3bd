// VTK XML UnstructuredGrid (.vtu) of Bezier (79) and Lagrange (72) hexahedra as a model:
// every cell one NURBS patch of one Bezier element (knots [0..0, 1..1]); neighbouring
// cells are joined by the face matcher (their faces' control points agree). Ascii,
// binary and zlib-compressed base64 arrays, inline or appended (raw or base64),
// header_type UInt32 or UInt64, either byte order; files before version 2.2 have the
// last two k-edges swapped (docs/toolchain.md).
#include <zlib.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "model/error.h"
#include "model/io/model_io.h"
#include "model/io/vtk_hex.h"
#include "model/io/vtu_codec.h"
#include "model/io/xml.h"

namespace igacast {

namespace {

struct TypeInfo {
  const char* name;
  int bytes;
  bool isFloat, isSigned;
};
// Bytes of the data behind a compression header, or nullopt past 2^40 (no real file).
std::optional<uint64_t> uncompressedSize(uint64_t blocks, uint64_t blockSize, uint64_t last) {
  constexpr uint64_t kMax = uint64_t(1) << 40;
  if (blocks == 0) return 0;
  if (blockSize == 0 || blockSize > kMax || last > blockSize || blocks - 1 > kMax / blockSize)
    return std::nullopt;
  return (blocks - 1) * blockSize + (last ? last : blockSize);
}

constexpr TypeInfo kTypes[] = {
    {"Int8", 1, false, true},    {"UInt8", 1, false, false},  {"Int16", 2, false, true},
    {"UInt16", 2, false, false}, {"Int32", 4, false, true},   {"UInt32", 4, false, false},
    {"Int64", 8, false, true},   {"UInt64", 8, false, false}, {"Float32", 4, true, true},
    {"Float64", 8, true, true},
};

class VtuReader {
 public:
  VtuReader(const std::string& content, const std::string& path) : path_(path) {
    // The appended data may be raw bytes: cut it out before parsing the XML.
    std::string text = content;
    const size_t ad = content.find("<AppendedData");
    if (ad != std::string::npos) {
      const size_t gt = content.find('>', ad);
      const size_t us = gt == std::string::npos ? gt : content.find('_', gt);
      const size_t end = content.rfind("</AppendedData>");
      if (us == std::string::npos || end == std::string::npos || end < us)
        fail("AppendedData", "no '_' followed by the data and </AppendedData>");
      appended_ = std::string_view(content).substr(us + 1, end - us - 1);
      text = content.substr(0, us + 1) + content.substr(end);
    }
    try {
      doc_ = xml::parse(text);
    } catch (const std::exception& e) {
      fail("XML", e.what());
    }
  }

  NurbsModel read() {
    const xml::Element* file = doc_->firstChild("VTKFile");
    if (!file) fail("VTKFile", "no <VTKFile> element");
    const std::string type = attr(*file, "type", "VTKFile");
    if (type != "UnstructuredGrid")
      fail("VTKFile", fmt::format("type '{}' is not UnstructuredGrid", type));
    const std::string version = optAttr(*file, "version", "0.1");
    int major = 0, minor = 0;
    if (std::sscanf(version.c_str(), "%d.%d", &major, &minor) < 1)
      fail("VTKFile", fmt::format("version '{}' is not MAJOR.MINOR", version));
    oldKEdges_ = major < 2 || (major == 2 && minor < 2);
    const std::string order = optAttr(*file, "byte_order", "LittleEndian");
    if (order != "LittleEndian" && order != "BigEndian")
      fail("VTKFile", fmt::format("byte_order '{}' is neither LittleEndian nor BigEndian", order));
    bigEndian_ = order == "BigEndian";
    const std::string header = optAttr(*file, "header_type", "UInt32");
    if (header != "UInt32" && header != "UInt64")
      fail("VTKFile", fmt::format("header_type '{}' is neither UInt32 nor UInt64", header));
    headerBytes_ = header == "UInt64" ? 8 : 4;
    const std::string compressor = optAttr(*file, "compressor", "");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
      fail("VTKFile",
           fmt::format("compressor '{}' is not supported (vtkZLibDataCompressor is)", compressor));
    compressed_ = !compressor.empty();
    if (const xml::Element* ad = file->firstChild("AppendedData")) {
      const std::string enc = optAttr(*ad, "encoding", "raw");
      if (enc != "raw" && enc != "base64")
        fail("AppendedData", fmt::format("encoding '{}' is neither raw nor base64", enc));
      appendedBase64_ = enc == "base64";
    }
    const xml::Element* grid = file->firstChild("UnstructuredGrid");
    if (!grid) fail("UnstructuredGrid", "no <UnstructuredGrid> element");

    NurbsModel m;
    m.source = path_;
    m.name = std::filesystem::path(path_).stem().string();
    if (const xml::Element* fd = grid->firstChild("FieldData"))
      for (const xml::Element* a : fd->childrenNamed("DataArray"))
        if (optAttr(*a, "Name", "") == "model_name" && optAttr(*a, "type", "") == "UInt8") {
          const std::vector<double> v = values(*a, "FieldData model_name", std::nullopt, 1);
          m.name.clear();
          for (const double b : v) {
            if (!(b >= 0 && b <= 255 && b == std::floor(b)))
              fail("FieldData model_name", fmt::format("{} is not a byte", b));
            m.name += static_cast<char>(static_cast<unsigned char>(b));
          }
        }
    const auto pieces = grid->childrenNamed("Piece");
    if (pieces.empty()) fail("UnstructuredGrid", "no <Piece>");
    for (size_t pi = 0; pi < pieces.size(); ++pi) readPiece(*pieces[pi], pi, m);
    if (m.patches.empty()) fail("Piece", "no cells");
    if (lagrangeWeights_)
      m.warnings.push_back(fmt::format(
          "{}: RationalWeights on Lagrange hexahedra (72) are ignored, as VTK ignores them",
          path_));
    for (const std::string& n : skipped_)
      m.warnings.push_back(fmt::format("{}: PointData '{}' is not read: {}", path_, n,
                                       n == "x" || n == "y" || n == "z"
                                           ? "x, y, z are the coordinates, which every model has"
                                           : "not a 1-component array"));
    return m;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw ModelError(path_, -1, field, msg);
  }
  std::string attr(const xml::Element& e, const char* key, const std::string& where) const {
    const std::string* v = e.attribute(key);
    if (!v) fail(where, fmt::format("<{}> on line {} has no {}", e.name, e.line, key));
    return *v;
  }
  static std::string optAttr(const xml::Element& e, const char* key, const std::string& dflt) {
    const std::string* v = e.attribute(key);
    return v ? *v : dflt;
  }
  size_t count(const xml::Element& e, const char* key, const std::string& where) const {
    const std::string v = attr(e, key, where);
    char* end = nullptr;
    const long long n = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 0)
      fail(where, fmt::format("{} '{}' is not a count", key, v));
    return static_cast<size_t>(n);
  }

  // The bytes of a binary array: the first n of its stream.
  std::vector<uint8_t> bytes(const std::string& where, size_t n, const std::string& inlineText,
                             std::optional<size_t> offset) {
    std::vector<uint8_t> out;
    std::string err;
    if (!offset) {
      if (!inlineDecoded_) {
        if (!vtu::base64Decode(inlineText, 0, std::nullopt, inline_, err))
          fail(where, "binary data: " + err);
        inlineDecoded_ = true;
      }
      if (inline_.size() < n)
        fail(where, fmt::format("the binary data ends after {} of {} bytes", inline_.size(), n));
      return std::vector<uint8_t>(inline_.begin(), inline_.begin() + n);
    }
    if (*offset > appended_.size())
      fail(where, fmt::format("offset {} is past the {} bytes of AppendedData", *offset,
                              appended_.size()));
    const size_t left = appended_.size() - *offset;
    if (!appendedBase64_) {
      if (left < n)
        fail(where, fmt::format("the appended data ends after {} of {} bytes", left, n));
      out.assign(appended_.begin() + *offset, appended_.begin() + *offset + n);
      return out;
    }
    if (n > left / 4 * 3 + 3) fail(where, fmt::format("the appended data ends before {} bytes", n));
    if (!vtu::base64Decode(appended_, *offset, n, out, err)) fail(where, "appended data: " + err);
    return out;
  }

  uint64_t word(const std::vector<uint8_t>& b, size_t at) const {
    uint64_t v = 0;
    for (int i = 0; i < headerBytes_; ++i) {
      const int shift = bigEndian_ ? 8 * (headerBytes_ - 1 - i) : 8 * i;
      v |= uint64_t(b[at + i]) << shift;
    }
    return v;
  }

  // The uncompressed data of a binary or appended array of `expect` bytes.
  std::vector<uint8_t> binary(const std::string& where, size_t expect, const std::string& text,
                              std::optional<size_t> offset) {
    inlineDecoded_ = false;
    const size_t hb = headerBytes_;
    if (!compressed_) {
      const uint64_t n = word(bytes(where, hb, text, offset), 0);
      if (n != expect)
        fail(where, fmt::format("the header gives {} bytes, {} expected", n, expect));
      std::vector<uint8_t> b = bytes(where, hb + n, text, offset);
      return std::vector<uint8_t>(b.begin() + hb, b.end());
    }
    const std::vector<uint8_t> h3 = bytes(where, 3 * hb, text, offset);
    const uint64_t nb = word(h3, 0), bs = word(h3, hb), last = word(h3, 2 * hb);
    const std::optional<uint64_t> total = uncompressedSize(nb, bs, last);
    if (nb > (1u << 30) || !total || *total != expect)
      fail(where, fmt::format("the compression header ({} blocks of {} bytes, last {}) does not "
                              "hold the {} bytes expected",
                              nb, bs, last, expect));
    const std::vector<uint8_t> h = bytes(where, (3 + nb) * hb, text, offset);
    uint64_t zsum = 0;
    for (uint64_t b = 0; b < nb; ++b) {
      const uint64_t z = word(h, (3 + b) * hb);
      zsum += z;
      if (z > (uint64_t(1) << 40) || zsum > (uint64_t(1) << 40))
        fail(where, fmt::format("block {}: compressed size {} is absurd", b, z));
    }
    if (expect > 1100 * zsum + 1024)
      fail(where, fmt::format("{} compressed bytes cannot hold {} bytes", zsum, expect));
    const std::vector<uint8_t> all = bytes(where, (3 + nb) * hb + zsum, text, offset);
    std::vector<uint8_t> out(expect);
    size_t in = (3 + nb) * hb, at = 0;
    for (uint64_t b = 0; b < nb; ++b) {
      const uint64_t z = word(h, (3 + b) * hb);
      const size_t want = b + 1 == nb && last ? last : bs;
      uLongf got = want;
      if (uncompress(out.data() + at, &got, all.data() + in, z) != Z_OK || got != want)
        fail(where, fmt::format("zlib block {} of {} does not inflate to {} bytes", b, nb, want));
      in += z;
      at += want;
    }
    return out;
  }

  // Every value of a DataArray as double; `tuples` (if known) x `components` of them.
  std::vector<double> values(const xml::Element& e, const std::string& where,
                             std::optional<size_t> tuples, int components) {
    const std::string type = attr(e, "type", where);
    const TypeInfo* t = nullptr;
    for (const TypeInfo& k : kTypes)
      if (type == k.name) t = &k;
    if (!t) fail(where, fmt::format("type '{}' is not a numeric VTK type", type));
    const std::string nc = optAttr(e, "NumberOfComponents", "1");
    if (nc != std::to_string(components))
      fail(where, fmt::format("NumberOfComponents {} where {} is expected", nc, components));
    const std::string format = attr(e, "format", where);
    std::vector<double> v;
    if (format == "ascii") {
      const char* s = e.text.c_str();
      while (true) {
        while (std::isspace(static_cast<unsigned char>(*s))) ++s;
        if (!*s) break;
        char* end = nullptr;
        const double x = std::strtod(s, &end);
        if (end == s)
          fail(where,
               fmt::format("'{}' is not a number", std::string(s, std::strcspn(s, " \n\t"))));
        v.push_back(x);
        s = end;
      }
      if (tuples && v.size() != *tuples * components)
        fail(where,
             fmt::format("{} values where {} x {} are expected", v.size(), *tuples, components));
    } else if (format == "binary" || format == "appended") {
      std::optional<size_t> offset;
      if (format == "appended") {
        if (appended_.data() == nullptr) fail(where, "format appended without <AppendedData>");
        offset = count(e, "offset", where);
      }
      if (!tuples) {  // read the header for the count
        const std::vector<uint8_t> h =
            (inlineDecoded_ = false,
             bytes(where, compressed_ ? 3 * headerBytes_ : headerBytes_, e.text, offset));
        uint64_t n = word(h, 0);
        if (compressed_) {
          const std::optional<uint64_t> s =
              uncompressedSize(n, word(h, headerBytes_), word(h, 2 * headerBytes_));
          if (!s)
            fail(where, fmt::format("the compression header ({} blocks of {} bytes, last {}) is "
                                    "inconsistent",
                                    n, word(h, headerBytes_), word(h, 2 * headerBytes_)));
          n = *s;
        }
        if (n > (uint64_t(1) << 40) || n % (t->bytes * components) != 0)
          fail(where, fmt::format("{} bytes is not a whole number of {} values", n, type));
        tuples = n / (t->bytes * components);
      }
      const size_t n = *tuples * components;
      if (n > (uint64_t(1) << 40) / t->bytes) fail(where, fmt::format("{} values is absurd", n));
      const std::vector<uint8_t> b = binary(where, n * t->bytes, e.text, offset);
      v.resize(n);
      for (size_t i = 0; i < n; ++i) v[i] = scalar(*t, b.data() + i * t->bytes);
    } else {
      fail(where, fmt::format("format '{}' is not ascii, binary or appended", format));
    }
    for (size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) fail(where, fmt::format("value {} is not finite", i));
    return v;
  }

  double scalar(const TypeInfo& t, const uint8_t* p) const {
    uint8_t b[8];
    for (int i = 0; i < t.bytes; ++i) b[i] = bigEndian_ ? p[t.bytes - 1 - i] : p[i];
    if (t.isFloat) {
      if (t.bytes == 4) {
        float f;
        std::memcpy(&f, b, 4);
        return f;
      }
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    uint64_t u = 0;
    for (int i = 0; i < t.bytes; ++i) u |= uint64_t(b[i]) << (8 * i);
    if (t.isSigned && t.bytes < 8 && (u >> (8 * t.bytes - 1)))
      u |= ~uint64_t(0) << (8 * t.bytes);  // sign extension
    return t.isSigned ? static_cast<double>(static_cast<int64_t>(u)) : static_cast<double>(u);
  }

  const xml::Element* named(const xml::Element& group, const std::string& name) const {
    for (const xml::Element* a : group.childrenNamed("DataArray"))
      if (optAttr(*a, "Name", "") == name) return a;
    return nullptr;
  }

  static bool isIndex(double v, double n) { return v >= 0 && v < n && v == std::floor(v); }

  void readPiece(const xml::Element& piece, size_t pi, NurbsModel& m) {
    const std::string P = fmt::format("Piece {}", pi);
    const size_t np = count(piece, "NumberOfPoints", P), nc = count(piece, "NumberOfCells", P);
    const xml::Element* pointsEl = piece.firstChild("Points");
    const xml::Element* cellsEl = piece.firstChild("Cells");
    if (!pointsEl || !pointsEl->firstChild("DataArray")) fail(P, "no <Points> DataArray");
    if (!cellsEl) fail(P, "no <Cells>");
    const std::vector<double> x = values(*pointsEl->firstChild("DataArray"), P + ": Points", np, 3);
    const auto cellArray = [&](const char* name) {
      const xml::Element* a = named(*cellsEl, name);
      if (!a) fail(P + ": Cells", fmt::format("no DataArray '{}'", name));
      return a;
    };
    const std::vector<double> types = values(*cellArray("types"), P + ": Cells types", nc, 1);
    const std::vector<double> offsets = values(*cellArray("offsets"), P + ": Cells offsets", nc, 1);
    const std::vector<double> conn =
        values(*cellArray("connectivity"), P + ": Cells connectivity", std::nullopt, 1);

    // Point data: the weights (by the RationalWeights marker) and the attributes.
    std::vector<double> weights;
    std::vector<std::pair<std::string, std::vector<double>>> attrs;
    if (const xml::Element* pd = piece.firstChild("PointData")) {
      const std::string wname = optAttr(*pd, "RationalWeights", "");
      for (const xml::Element* a : pd->childrenNamed("DataArray")) {
        const std::string name = optAttr(*a, "Name", "");
        const std::string where = fmt::format("{}: PointData '{}'", P, name);
        if (!wname.empty() && name == wname) {
          weights = values(*a, where, np, 1);
          for (size_t i = 0; i < np; ++i)
            if (!(weights[i] > 0))
              fail(where, fmt::format("weight {} is {}, not positive", i, weights[i]));
          continue;
        }
        if (optAttr(*a, "NumberOfComponents", "1") != "1" || name == "x" || name == "y" ||
            name == "z" || name.empty()) {
          if (pi == 0) skipped_.push_back(name);
          continue;
        }
        attrs.emplace_back(name, values(*a, where, np, 1));
      }
      if (!wname.empty() && weights.empty())
        fail(P + ": PointData",
             fmt::format("RationalWeights names '{}', which is not there", wname));
    }
    if (pi == 0) {
      for (const auto& [name, v] : attrs) m.attributeNames.push_back(name);
    } else {
      bool same = attrs.size() == m.attributeNames.size();
      for (size_t a = 0; same && a < attrs.size(); ++a)
        same = attrs[a].first == m.attributeNames[a];
      if (!same) fail(P + ": PointData", "the arrays differ from Piece 0's");
    }
    // Cell data: the degrees (by the HigherOrderDegrees marker).
    std::vector<double> degrees;
    if (const xml::Element* cd = piece.firstChild("CellData")) {
      const std::string dname = optAttr(*cd, "HigherOrderDegrees", "");
      if (!dname.empty()) {
        const xml::Element* a = named(*cd, dname);
        if (!a)
          fail(P + ": CellData",
               fmt::format("HigherOrderDegrees names '{}', which is not there", dname));
        degrees = values(*a, fmt::format("{}: CellData '{}'", P, dname), nc, 3);
      }
    }

    const size_t na = attrs.size();
    size_t begin = 0;
    for (size_t c = 0; c < nc; ++c) {
      const std::string C = fmt::format("{}: cell {}", P, c);
      const int type = static_cast<int>(types[c]);
      if (types[c] != type ||
          (type != vtkhex::kBezierHexahedron && type != vtkhex::kLagrangeHexahedron))
        fail(C, fmt::format("cell type {} is not a Bezier (79) or Lagrange (72) hexahedron",
                            types[c]));
      const double end = offsets[c];
      if (end != std::floor(end) || end < static_cast<double>(begin) ||
          end > static_cast<double>(conn.size()))
        fail(C, fmt::format("offset {} is not in [{}, {}] (the connectivity's length)", end, begin,
                            conn.size()));
      const size_t npts = static_cast<size_t>(end) - begin;
      std::array<int, 3> deg{};
      if (!degrees.empty()) {
        for (int d = 0; d < 3; ++d) {
          const double v = degrees[3 * c + d];
          if (v != std::floor(v) || v < 1 || v > kMaxSupportedDegree)
            fail(C, fmt::format("HigherOrderDegrees[{}] = {} is not a degree in 1..{}", d, v,
                                kMaxSupportedDegree));
          deg[d] = static_cast<int>(v);
        }
      } else {  // VTK: equal degrees from the point count
        const int n = static_cast<int>(std::lround(std::cbrt(static_cast<double>(npts))));
        if (static_cast<size_t>(n) * n * n != npts || n < 2 || n > kMaxSupportedDegree + 1)
          fail(C, fmt::format("{} points is not (n+1)^3 for a degree n in 1..{} (and there is no "
                              "HigherOrderDegrees)",
                              npts, kMaxSupportedDegree));
        deg = {n - 1, n - 1, n - 1};
      }
      const size_t want = static_cast<size_t>(deg[0] + 1) * (deg[1] + 1) * (deg[2] + 1);
      if (npts != want)
        fail(C, fmt::format("{} points, but degrees {}x{}x{} need {}", npts, deg[0], deg[1], deg[2],
                            want));
      const std::vector<int> lex = vtkhex::lexicographicOfVtk(deg, oldKEdges_);
      const bool lagrange = type == vtkhex::kLagrangeHexahedron;
      const int stride = 4 + static_cast<int>(na);
      std::vector<double> v(want * stride);
      for (size_t q = 0; q < want; ++q) {
        const double id = conn[begin + q];
        if (!isIndex(id, static_cast<double>(np)))
          fail(C, fmt::format("point {} is {}, not in [0, {})", q, id, np));
        const size_t pt = static_cast<size_t>(id);
        double* o = &v[static_cast<size_t>(lex[q]) * stride];
        o[0] = x[3 * pt];
        o[1] = x[3 * pt + 1];
        o[2] = x[3 * pt + 2];
        o[3] = lagrange || weights.empty() ? 1.0 : weights[pt];
        if (lagrange && !weights.empty() && weights[pt] != 1.0) lagrangeWeights_ = true;
        for (size_t a = 0; a < na; ++a) o[4 + a] = attrs[a].second[pt];
      }
      if (lagrange) vtkhex::lagrangeToBezier(deg, stride, v);
      NurbsPatch p;
      p.degree = deg;
      for (int d = 0; d < 3; ++d) {
        p.size[d] = deg[d] + 1;
        p.knots[d].assign(deg[d] + 1, 0.0);
        p.knots[d].resize(2 * (deg[d] + 1), 1.0);
      }
      p.control.resize(want);
      p.attributes.assign(na, std::vector<double>(want));
      for (size_t q = 0; q < want; ++q) {
        const double* o = &v[q * stride];
        p.control[q] = glm::dvec4(o[0], o[1], o[2], o[3]);
        for (size_t a = 0; a < na; ++a) p.attributes[a][q] = o[4 + a];
      }
      m.patches.push_back(std::move(p));
      begin = static_cast<size_t>(end);
    }
  }

  std::string path_;
  std::unique_ptr<xml::Element> doc_;
  std::string_view appended_;
  bool appendedBase64_ = false, oldKEdges_ = false, bigEndian_ = false, compressed_ = false;
  int headerBytes_ = 4;
  std::vector<uint8_t> inline_;
  bool inlineDecoded_ = false;
  bool lagrangeWeights_ = false;
  std::vector<std::string> skipped_;
};

}  // namespace

NurbsModel readVtuModel(const std::string& content, const std::string& path) {
  return VtuReader(content, path).read();
}

}  // namespace igacast
