// The OpenEXR reader of `igacast diff` (readExr), whose documented error is
// std::runtime_error naming the file.
//
// Debian's OpenEXR 3.1.5 allocates a header attribute's declared size (up to 2 GB)
// before reading it, so a 1 kB file can make it allocate 1.9 GB (Imf::StringAttribute
// and OpaqueAttribute::readValueFrom, under Imf::Header::readFrom): that is the
// library's, found by this target and reported in the README, not igacast's. Inputs
// whose header declares an attribute longer than the rest of the input are skipped,
// so that the fuzzer spends its time on what follows the header.
#include <cstring>
#include <stdexcept>

#include "fuzz_util.h"
#include "render/image_io.h"

namespace {

bool attributeSizesFit(const uint8_t* data, size_t size) {
  if (size < 8) return true;
  const bool multipart = data[5] & 0x10;
  size_t p = 8;
  const auto skipString = [&] {
    while (p < size && data[p]) ++p;
    ++p;
  };
  while (p < size) {
    if (data[p] == 0) {  // the end of one header; multipart files end with an empty one
      ++p;
      if (!multipart || p >= size || data[p] == 0) return true;
      continue;
    }
    skipString();  // name
    skipString();  // type
    if (p + 4 > size) return true;
    int32_t n;
    std::memcpy(&n, data + p, 4);  // little endian, as the file and x86
    p += 4;
    if (n < 0 || static_cast<size_t>(n) > size - p) return false;
    p += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  if (!attributeSizesFit(data, size)) return -1;  // -1: not added to the corpus
  return fuzz::expectOnly<std::runtime_error>([&] { readExr(fuzz::asFile(data, size, ".exr")); });
}
