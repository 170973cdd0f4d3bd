// The OpenEXR reader of `igacast diff` (readExr), whose documented error is
// std::runtime_error naming the file.
//
// Debian's OpenEXR 3.1.5 allocates what a header attribute declares before reading it:
// a string's or an unknown type's size (up to 2 GB), a preview's width x height pixels,
// each string of a stringvector. A 1 kB file can so make it allocate 1.9 GB (under
// Imf::Header::readFrom): that is the library's, found by this target and reported in
// the README, not igacast's. Inputs whose header declares more than the rest of the
// input holds are skipped, so that the fuzzer spends its time on what follows. So are
// images whose channels would take more than 512 MB (readExr allocates what the data
// window and channel list declare, as an image reader must: a 100-byte file can declare
// 65536 x 65536 pixels, past libFuzzer's 2 GB limit).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fuzz_util.h"
#include "render/image_io.h"

namespace {

// Walks the header(s) the way Header::readFrom reads them; false for a header it cannot
// follow (a name past 255 characters, or cut short).
class HeaderWalk {
 public:
  HeaderWalk(const uint8_t* data, size_t size) : d_(data), n_(size) {}

  bool fits() {
    if (n_ < 8) return true;
    const bool multipart = d_[5] & 0x10;
    p_ = 8;
    while (p_ < n_) {
      if (d_[p_] == 0) {  // the end of one header; multipart files end with an empty one
        ++p_;
        if (!multipart || p_ >= n_ || d_[p_] == 0) return small();
        continue;
      }
      std::string name, type;
      int32_t size = 0;
      if (!string(&name) || !string(&type) || !int32(&size)) return false;
      if (size < 0 || !left(static_cast<size_t>(size))) return false;
      const size_t end = p_ + static_cast<size_t>(size);
      if (type == "chlist") {  // read up to its empty name, whatever the size says
        while (p_ < n_ && d_[p_] != 0) {
          if (!string() || !left(16)) return false;
          p_ += 16;  // pixel type, linear, reserved, x and y sampling
          ++channels_;
        }
        ++p_;
        continue;
      }
      if (type == "preview") {
        int32_t w = 0, h = 0;
        if (!int32(&w) || !int32(&h)) return false;
        const uint64_t bytes = 4ull * static_cast<uint32_t>(w) * static_cast<uint32_t>(h);
        if (bytes > n_ - p_) return false;
      }
      if (name == "dataWindow" && type == "box2i") {
        int32_t box[4];
        for (int32_t& v : box)
          if (!int32(&v)) return false;
        pixels_ = (double(box[2]) - box[0] + 1) * (double(box[3]) - box[1] + 1);
      }
      if (type == "stringvector") {
        for (int32_t len = 0; p_ < end && int32(&len);) {
          if (len < 0 || !left(static_cast<size_t>(len))) return false;
          p_ += static_cast<size_t>(len);
        }
      }
      p_ = end;
    }
    return small();
  }

 private:
  bool small() const {
    return pixels_ * double(std::max<int64_t>(channels_, 1)) * 4 <= 512.0 * (1 << 20);
  }
  bool left(size_t k) const { return k <= n_ - p_; }
  bool string(std::string* out = nullptr) {
    const size_t start = p_;
    while (p_ < n_ && d_[p_]) ++p_;
    if (p_ >= n_ || p_ - start > 255) return false;
    if (out) out->assign(reinterpret_cast<const char*>(d_ + start), p_ - start);
    ++p_;
    return true;
  }
  bool int32(int32_t* v) {
    if (!left(4)) return false;
    std::memcpy(v, d_ + p_, 4);  // little endian, as the file and x86
    p_ += 4;
    return true;
  }

  const uint8_t* d_;
  size_t n_, p_ = 0;
  double pixels_ = 0;     // the data window's pixels (double: two 32-bit extents)
  int64_t channels_ = 0;  // the channel list's length
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  if (!HeaderWalk(data, size).fits()) return -1;  // -1: not added to the corpus
  return fuzz::expectOnly<std::runtime_error>([&] { readExr(fuzz::asFile(data, size, ".exr")); });
}
