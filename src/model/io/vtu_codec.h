// The binary encodings of VTK's XML files (docs/toolchain.md "VTK's higher-order
// cells"): base64, and vtkZLibDataCompressor's blocks behind a header of
// [number of blocks, block size, last block size, compressed size of each block].
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace igacast::vtu {

std::string base64Encode(const uint8_t* data, size_t n);

// Decodes base64 from character `start` of `text`, skipping whitespace, until `count`
// bytes are out (all of it if count is nullopt). Padding ('=') ends a 4-character group
// and decoding goes on after it, as VTK encodes a compressed array's header and its
// blocks as two base64 streams one after the other. Returns false on a character that
// is not base64 or on fewer bytes than `count`; `error` says which.
bool base64Decode(std::string_view text, size_t start, std::optional<size_t> count,
                  std::vector<uint8_t>& out, std::string& error);

// A DataArray's bytes as VTK's binary formats hold them: with `compressed` the
// compression header and the zlib blocks (block size 32768, as VTK), else the byte
// count; header words of headerBytes (4 or 8), little-endian.
// VTK writes the header and the data of an inline binary array as two base64 streams
// when compressed, as one (header then data) when not.
struct EncodedArray {
  std::vector<uint8_t> header, data;
};
EncodedArray encodeBlocks(const uint8_t* data, size_t n, bool compressed, int headerBytes);

}  // namespace igacast::vtu
