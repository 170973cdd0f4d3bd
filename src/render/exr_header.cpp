#include "render/exr_header.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include <fmt/format.h>

namespace igacast {

namespace {

// The bytes of a value of a type that OpenEXR 3.1 reads by its type alone (its typed
// attributes' readValueFrom), or -1 for the types whose size it uses (string,
// stringvector, floatvector, opaque types) or that end otherwise (chlist, preview).
int fixedValueBytes(const std::string& type) {
  static constexpr std::pair<const char*, int> kFixed[] = {
      {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
      {"compression", 1}, {"double", 8},   {"envmap", 1},
      {"float", 4},       {"int", 4},      {"keycode", 28},
      {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
      {"m44f", 64},       {"m44d", 128},   {"rational", 8},
      {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
      {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
      {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  for (const auto& [name, bytes] : kFixed)
    if (type == name) return bytes;
  return -1;
}

class Walker {
 public:
  Walker(const uint8_t* d, size_t n, uint64_t fileSize) : d_(d), n_(n), size_(fileSize) {}

  ExrHeaderWalk run() {
    if (n_ < 8 || d_[0] != 0x76 || d_[1] != 0x2f || d_[2] != 0x31 || d_[3] != 0x01) return r_;
    const bool multipart = d_[5] & 0x10;  // version flags, bit 12
    p_ = 8;
    while (r_.problem.empty()) {
      if (p_ >= n_) {
        r_.truncated = n_ < size_;
        fail(r_.truncated ? "a header longer than igacast reads" : "the header is cut short");
        break;
      }
      if (d_[p_] == 0) {  // the end of one header; multipart files end with an empty one
        ++p_;
        if (!multipart || p_ >= n_ || d_[p_] == 0) break;
        continue;
      }
      attribute();
    }
    return r_;
  }

 private:
  void fail(const std::string& why) {
    if (r_.problem.empty()) r_.problem = why;
  }
  // Bytes of the file after the walk's position (the file may go on past `available`).
  uint64_t fileLeft() const { return size_ - p_; }
  bool left(size_t k) const { return k <= n_ - p_; }

  bool string(std::string* out) {
    const size_t start = p_;
    while (p_ < n_ && d_[p_] && p_ - start <= 255) ++p_;
    if (p_ >= n_ || p_ - start > 255) {
      fail("an attribute name or type longer than 255 characters, or cut short");
      return false;
    }
    out->assign(reinterpret_cast<const char*>(d_ + start), p_ - start);
    ++p_;
    return true;
  }
  bool int32(int32_t* v) {
    if (!left(4)) {
      fail("the header is cut short");
      return false;
    }
    std::memcpy(v, d_ + p_, 4);  // little endian, as the file and x86
    p_ += 4;
    return true;
  }

  void attribute() {
    std::string name, type;
    int32_t size = 0;
    if (!string(&name) || !string(&type) || !int32(&size)) return;
    if (size < 0 || static_cast<uint64_t>(size) > fileLeft()) {
      fail(
          fmt::format("header attribute '{}' ({}) declares {} bytes, but the file has {} "
                      "after it",
                      name, type, size, fileLeft()));
      return;
    }
    if (!left(static_cast<size_t>(size))) {
      r_.truncated = true;
      fail("a header longer than igacast reads");
      return;
    }
    const size_t end = p_ + static_cast<size_t>(size);
    // OpenEXR reads a value of these types by its type, whatever the size says, and reads
    // the next attribute from where that value ends: a v2d declared 24 bytes long made it
    // take the next attribute's bytes "doub" as a size of 1.65 GB (fuzz/regression/exr).
    if (const int fixed = fixedValueBytes(type); fixed >= 0 && size != fixed)
      return fail(fmt::format("header attribute '{}' ({}) declares {} bytes; a {} has {}", name,
                              type, size, type, fixed));
    // Two types that OpenEXR 3.1 reads to another end than the size says: a floatvector's
    // size / 4 floats, an idmanifest's size + 4 bytes (OpenEXR 3.2 mends the latter).
    if (type == "floatvector" && size % 4 != 0)
      return fail(fmt::format(
          "header attribute '{}' (floatvector) declares {} bytes, not a whole number of floats",
          name, size));
    if (type == "idmanifest")
      return fail(
          fmt::format("header attribute '{}' (idmanifest): OpenEXR 3.1 reads 4 bytes "
                      "more than such an attribute declares",
                      name));
    if (type == "chlist") {  // OpenEXR reads up to its empty name, whatever the size says
      while (p_ < n_ && d_[p_] != 0) {
        std::string channel;
        if (!string(&channel)) return;
        if (!left(16)) return fail("the header is cut short");
        p_ += 16;  // pixel type, linear, reserved, x and y sampling
        ++r_.channels;
      }
      ++p_;
      return;
    }
    if (type == "preview") {
      int32_t w = 0, h = 0;
      if (!int32(&w) || !int32(&h)) return;
      const uint64_t bytes = 4ull * static_cast<uint32_t>(w) * static_cast<uint32_t>(h);
      if (p_ > end || bytes != end - p_)  // (OpenEXR 3.1.5 refuses such a preview too)
        return fail(
            fmt::format("header attribute '{}' declares a {} x {} preview, {} bytes, "
                        "in an attribute of {} bytes",
                        name, static_cast<uint32_t>(w), static_cast<uint32_t>(h), bytes, size));
    }
    if (name == "dataWindow" && type == "box2i") {
      int32_t box[4];
      for (int32_t& v : box)
        if (!int32(&v)) return;
      const double width = double(box[2]) - box[0] + 1;
      r_.width = std::max(r_.width, width);
      r_.pixels = std::max(r_.pixels, width * (double(box[3]) - box[1] + 1));
    }
    if (name == "tiles" && type == "tiledesc") {
      int32_t xy[2];
      for (int32_t& v : xy)
        if (!int32(&v)) return;
      const double x = static_cast<uint32_t>(xy[0]), y = static_cast<uint32_t>(xy[1]);
      r_.tilePixels = std::max(r_.tilePixels, x * y);
      r_.tileHeight = std::max(r_.tileHeight, y);
    }
    if (type == "stringvector") {
      for (int32_t len = 0; p_ + 4 <= end && int32(&len);) {
        if (len < 0 || static_cast<uint64_t>(len) > end - p_)
          return fail(
              fmt::format("a string of header attribute '{}' declares {} bytes, but "
                          "the attribute has {} after it",
                          name, len, end - p_));
        p_ += static_cast<size_t>(len);
      }
    }
    p_ = end;
  }

  const uint8_t* d_;
  size_t n_, p_ = 0;
  uint64_t size_;
  ExrHeaderWalk r_;
};

}  // namespace

ExrHeaderWalk walkExrHeader(const uint8_t* data, size_t available, uint64_t fileSize) {
  return Walker(data, available, fileSize).run();
}

}  // namespace igacast
