// The OpenEXR reader of `igacast diff` (readExr), whose documented error is
// std::runtime_error naming the file.
//
// readExr walks the header before OpenEXR reads it (render/exr_header.h) and refuses
// attributes that declare more than the file holds (Debian's OpenEXR 3.1.5 allocates what
// they declare: the 1.9 GB string this target found). Images whose channels would take
// more than 64 MB are skipped here: readExr allocates what the data window and channel
// list declare, as an image reader must, and a 100-byte file can declare 65536 x 65536
// pixels, past libFuzzer's 2 GB limit. 64 MB, not more: a 10-minute run with 512 MB ended
// at 2.4 GB of resident memory on an input that alone stays far below (the channels,
// OpenEXR's line buffers for them and what ASan holds freed add up).
#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "fuzz_util.h"
#include "render/exr_header.h"
#include "render/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  const ExrHeaderWalk walk = walkExrHeader(data, size, size);
  if (walk.pixels * double(std::max<int64_t>(walk.channels, 1)) * 4 > 64.0 * (1 << 20))
    return -1;  // -1: not added to the corpus
  return fuzz::expectOnly<std::runtime_error>([&] { readExr(fuzz::asFile(data, size, ".exr")); });
}
