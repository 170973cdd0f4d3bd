// The OpenEXR reader of `igacast diff` (readExr), whose documented error is
// std::runtime_error naming the file.
//
// readExr walks the header before OpenEXR reads it (render/exr_header.h) and refuses
// attributes that declare more than the file holds (Debian's OpenEXR 3.1.5 allocates what
// they declare: the 1.9 GB string this target found). Images are skipped here where what
// OpenEXR allocates for them would pass 16 MB: readExr allocates what the data window and
// channel list declare, as an image reader must, and a 100-byte file can declare 65536 x
// 65536 pixels, past libFuzzer's 2 GB limit. OpenEXR's decompressors also hold a chunk of
// up to 256 lines (DWAB) or one tile, and a tiled file's reader a row of tiles across
// the image, whatever the image's height: a 1-line image 4M pixels wide took a 126 MB
// buffer (found with -malloc_limit_mb=100). With a bound of 64 MB on the pixels alone, a
// 90-second run (-seed=1) went past 2 GB of resident memory (CI's run of 70bf7aa failed
// so): what ASan holds freed and its allocator keeps add up.
#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.h"
#include "render/exr_header.h"
#include "render/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  const ExrHeaderWalk walk = walkExrHeader(data, size, size);
  const double values =
      std::max({walk.pixels, walk.width * 256, walk.tilePixels, walk.width * walk.tileHeight});
  if (values * double(std::max<int64_t>(walk.channels, 1)) * 4 > 16.0 * (1 << 20))
    return -1;  // -1: not added to the corpus
  return fuzz::expectOnly<std::runtime_error>([&] { readExr(fuzz::asFile(data, size, ".exr")); });
}
