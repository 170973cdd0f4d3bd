// The header of an OpenEXR file, walked before OpenEXR reads it (readExr): Debian's
// OpenEXR 3.1.5 allocates, and zero-fills, what a header attribute declares before
// reading it: a string's or an unknown type's size (up to 2 GB), a preview's width x
// height pixels, each string of a string vector. So a 1 kB file made `diff` take 1.9 GB
// (found by the exr fuzz target, fuzz/regression/exr/string_attribute_1.9GB.exr). The
// walk follows the layout of Imf::Header::readFrom (OpenEXR's file layout document) and
// refuses a header whose attributes declare more bytes than the file holds after them, or
// a size other than their type's where OpenEXR reads the value by its type (it would read
// the next attribute from the wrong byte: a v2d declared 24 bytes long gave a 1.65 GB
// size, fuzz/regression/exr/v2d_declared_24_bytes.exr).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace igacast {

struct ExrHeaderWalk {
  std::string problem;     // empty: every declared size fits in the file
  bool truncated = false;  // the walk ran past `available` while the file goes on
  // The largest over the headers (multipart files have several): data window's pixels
  // (double: two 32-bit extents) and width, tile description's x size times y size and
  // y size.
  double pixels = 0;
  double width = 0;
  double tilePixels = 0;
  double tileHeight = 0;
  int64_t channels = 0;  // the channel lists' entries
};

// data: the file's first `available` bytes; fileSize: its whole size (>= available). A
// header that runs past `available` while the file goes on is a problem too (the caller
// reads enough for any header it accepts). Files that are not EXR (no magic number) give
// no problem: OpenEXR names what is wrong with them.
ExrHeaderWalk walkExrHeader(const uint8_t* data, size_t available, uint64_t fileSize);

}  // namespace igacast
