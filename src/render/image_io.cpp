#include "render/image_io.h"

#include "render/exr_header.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <tbb/global_control.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast {

namespace {

Imath::V3d v3(const glm::dvec3& v) {
  return Imath::V3d(v.x, v.y, v.z);
}
glm::dvec3 v3(const Imath::V3d& v) {
  return glm::dvec3(v.x, v.y, v.z);
}

}  // namespace

const std::vector<float>* ExrImage::channel(const std::string& name) const {
  const auto it = channels.find(name);
  return it == channels.end() ? nullptr : &it->second;
}

void writeExr(const std::string& path, const Framebuffer& fb, const Camera& camera,
              const std::map<std::string, std::string>& info) {
  // OpenEXR compresses blocks of 16 lines on its own pool of threads, as many as the
  // render's (--threads, TBB's max_allowed_parallelism), so --threads 1 still means one
  // thread. A 1024x1024 frame's 15 channels took 908 ms on one thread and 486 ms on two
  // (2-core Zen 3), as long as the closeup's frame on one; the bytes do not depend on the
  // count (Cli.ThreadCountDoesNotChangeTheFile). The pool is the process's: one write at
  // a time sets it.
  static std::mutex poolMutex;
  const std::lock_guard<std::mutex> lock(poolMutex);
  const size_t limit =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  const int threads = limit > 1 ? static_cast<int>(limit) : 0;
  if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
  try {
    Imf::Header header(fb.width, fb.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (int c = 0; c < kChannelCount; ++c)
      header.channels().insert(kChannelNames[c], Imf::Channel(Imf::FLOAT));
    header.insert("igacast.eye", Imf::V3dAttribute(v3(camera.eye)));
    header.insert("igacast.target", Imf::V3dAttribute(v3(camera.target)));
    header.insert("igacast.up", Imf::V3dAttribute(v3(camera.up)));
    header.insert("igacast.fov_y_deg", Imf::DoubleAttribute(camera.fovYDeg));
    for (const auto& [k, v] : info) header.insert("igacast." + k, Imf::StringAttribute(v));
    Imf::FrameBuffer frame;
    for (int c = 0; c < kChannelCount; ++c)
      frame.insert(kChannelNames[c],
                   Imf::Slice(Imf::FLOAT, (char*)fb.plane[c].data(), sizeof(float),
                              sizeof(float) * static_cast<size_t>(fb.width)));
    Imf::OutputFile file(path.c_str(), header, threads);
    file.setFrameBuffer(frame);
    file.writePixels(fb.height);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot write EXR: {}", path, e.what()));
  }
}

namespace {

// The bytes of a file's start that readExr walks (walkExrHeader): first what holds the
// headers igacast writes (a few kB), then, only for a header longer than that, more than
// any header igacast meets (a 256 x 256 preview is 256 kB).
inline constexpr size_t kExrHeaderBytes[2] = {size_t(64) << 10, size_t(16) << 20};

// The header's declared sizes against the file, before OpenEXR allocates them.
void checkExrHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;  // OpenEXR names the missing file
  const auto size = static_cast<uint64_t>(in.tellg());
  ExrHeaderWalk walk;
  for (size_t bytes : kExrHeaderBytes) {
    std::vector<uint8_t> head(static_cast<size_t>(std::min<uint64_t>(size, bytes)));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    walk = walkExrHeader(head.data(), head.size(), size);
    if (!walk.truncated) break;
  }
  if (!walk.problem.empty())
    throw std::runtime_error(fmt::format("{}: cannot read EXR: {}", path, walk.problem));
}

}  // namespace

ExrImage readExr(const std::string& path) {
  checkExrHeader(path);
  ExrImage img;
  try {
    Imf::InputFile file(path.c_str(), 0);  // read on the calling thread
    const Imath::Box2i dw = file.header().dataWindow();
    // igacast's images start at pixel (0, 0), as it writes them; another origin, or a
    // size past 65536, is refused (it would also make the slice's base pointer, data
    // minus the origin, point outside the buffer: found by the exr fuzz target).
    if (dw.min.x != 0 || dw.min.y != 0 || dw.max.x < 0 || dw.max.y < 0 || dw.max.x >= 65536 ||
        dw.max.y >= 65536)
      throw std::runtime_error(fmt::format(
          "data window ({}, {}) - ({}, {}): igacast reads images from (0, 0) up to 65536 pixels "
          "wide and high",
          dw.min.x, dw.min.y, dw.max.x, dw.max.y));
    img.width = dw.max.x + 1;
    img.height = dw.max.y + 1;
    Imf::FrameBuffer frame;
    const size_t n = static_cast<size_t>(img.width) * img.height;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      std::vector<float>& v = img.channels[it.name()];
      v.assign(n, 0.0f);
      frame.insert(it.name(), Imf::Slice(Imf::FLOAT, (char*)v.data(), sizeof(float),
                                         sizeof(float) * static_cast<size_t>(img.width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(dw.min.y, dw.max.y);
    const auto* eye = file.header().findTypedAttribute<Imf::V3dAttribute>("igacast.eye");
    const auto* target = file.header().findTypedAttribute<Imf::V3dAttribute>("igacast.target");
    const auto* up = file.header().findTypedAttribute<Imf::V3dAttribute>("igacast.up");
    const auto* fov = file.header().findTypedAttribute<Imf::DoubleAttribute>("igacast.fov_y_deg");
    if (eye && target && up && fov) {
      Camera c;
      c.eye = v3(eye->value());
      c.target = v3(target->value());
      c.up = v3(up->value());
      c.fovYDeg = fov->value();
      c.width = img.width;
      c.height = img.height;
      img.camera = c;
    }
    for (auto it = file.header().begin(); it != file.header().end(); ++it) {
      const std::string name = it.name();
      if (name.rfind("igacast.", 0) != 0) continue;
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        img.info[name.substr(8)] = s->value();
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot read EXR: {}", path, e.what()));
  }
  return img;
}

namespace {

void putBigEndian(std::vector<unsigned char>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

void chunk(std::vector<unsigned char>& png, const char* type,
           const std::vector<unsigned char>& data) {
  putBigEndian(png, static_cast<uint32_t>(data.size()));
  const size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, png.data() + start, static_cast<uInt>(png.size() - start));
  putBigEndian(png, static_cast<uint32_t>(crc));
}

}  // namespace

void writePng(const std::string& path, const Framebuffer& fb) {
  // PNG: signature, IHDR, one zlib-compressed IDAT of filter-0 rows, IEND.
  std::vector<unsigned char> raw;
  raw.reserve(static_cast<size_t>(fb.height) * (1 + 3 * fb.width));
  const float bg = 0.92f;
  for (int r = 0; r < fb.height; ++r) {
    raw.push_back(0);
    for (int c = 0; c < fb.width; ++c) {
      const float a = fb.at(kA, r, c);
      for (int k = 0; k < 3; ++k) {
        float v = fb.at(static_cast<Channel>(kR + k), r, c) + (1.0f - a) * bg;  // premultiplied
        v = std::pow(std::clamp(v, 0.0f, 1.0f), 1.0f / 2.2f);
        raw.push_back(static_cast<unsigned char>(std::lround(v * 255.0f)));
      }
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> z(size);
  if (compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error(fmt::format("{}: PNG compression failed", path));
  z.resize(size);
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  putBigEndian(ihdr, static_cast<uint32_t>(fb.width));
  putBigEndian(ihdr, static_cast<uint32_t>(fb.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter choice, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", {});
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  const size_t written = std::fwrite(png.data(), 1, png.size(), f);
  const bool ok = std::fclose(f) == 0 && written == png.size();
  if (!ok) throw std::runtime_error(fmt::format("{}: write failed", path));
}

}  // namespace igacast
