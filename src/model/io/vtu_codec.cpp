#include "model/io/vtu_codec.h"

#include <zlib.h>

#include <array>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast::vtu {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr size_t kBlockSize = 32768;

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

void putWord(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int b = 0; b < bytes; ++b) out.push_back(static_cast<uint8_t>(v >> (8 * b)));
}

}  // namespace

std::string base64Encode(const uint8_t* d, size_t n) {
  std::string s;
  s.reserve((n + 2) / 3 * 4);
  for (size_t i = 0; i < n; i += 3) {
    const uint32_t v = (uint32_t(d[i]) << 16) | (i + 1 < n ? uint32_t(d[i + 1]) << 8 : 0u) |
                       (i + 2 < n ? uint32_t(d[i + 2]) : 0u);
    s += kAlphabet[(v >> 18) & 63];
    s += kAlphabet[(v >> 12) & 63];
    s += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    s += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return s;
}

bool base64Decode(std::string_view text, size_t start, std::optional<size_t> count,
                  std::vector<uint8_t>& out, std::string& error) {
  out.clear();
  if (count) out.reserve(*count);
  std::array<int, 4> group{};
  int filled = 0;
  for (size_t i = start; i < text.size(); ++i) {
    if (count && out.size() >= *count) break;
    const char c = text[i];
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') {
      // Padding: the group ends with the bytes its characters so far hold.
      if (filled < 2) {
        error = fmt::format("misplaced '=' at character {}", i - start);
        return false;
      }
      const uint32_t v = (uint32_t(group[0]) << 18) | (uint32_t(group[1]) << 12) |
                         (filled > 2 ? uint32_t(group[2]) << 6 : 0u);
      out.push_back(static_cast<uint8_t>(v >> 16));
      if (filled == 3) out.push_back(static_cast<uint8_t>(v >> 8));
      filled = 0;
      // Skip the rest of the padding.
      while (i + 1 < text.size() && text[i + 1] == '=') ++i;
      continue;
    }
    const int s = sextet(c);
    if (s < 0) {
      error = fmt::format("'{}' at character {} is not base64", c == '\0' ? '?' : c, i - start);
      return false;
    }
    group[filled++] = s;
    if (filled == 4) {
      const uint32_t v = (uint32_t(group[0]) << 18) | (uint32_t(group[1]) << 12) |
                         (uint32_t(group[2]) << 6) | uint32_t(group[3]);
      out.push_back(static_cast<uint8_t>(v >> 16));
      out.push_back(static_cast<uint8_t>(v >> 8));
      out.push_back(static_cast<uint8_t>(v));
      filled = 0;
    }
  }
  if (filled == 1) {
    error = "the base64 text ends inside a group";
    return false;
  }
  if (filled >= 2) {  // unpadded end
    const uint32_t v = (uint32_t(group[0]) << 18) | (uint32_t(group[1]) << 12) |
                       (filled > 2 ? uint32_t(group[2]) << 6 : 0u);
    out.push_back(static_cast<uint8_t>(v >> 16));
    if (filled == 3) out.push_back(static_cast<uint8_t>(v >> 8));
  }
  if (count) {
    if (out.size() < *count) {
      error = fmt::format("the base64 data ends after {} of {} bytes", out.size(), *count);
      return false;
    }
    out.resize(*count);
  }
  return true;
}

EncodedArray encodeBlocks(const uint8_t* data, size_t n, bool compressed, int headerBytes) {
  EncodedArray out;
  if (!compressed) {
    putWord(out.header, n, headerBytes);
    out.data.assign(data, data + n);
    return out;
  }
  const size_t blocks = (n + kBlockSize - 1) / kBlockSize;
  std::vector<std::vector<uint8_t>> z(blocks);
  for (size_t b = 0; b < blocks; ++b) {
    const size_t len = std::min(kBlockSize, n - b * kBlockSize);
    uLongf zlen = compressBound(len);
    z[b].resize(zlen);
    if (compress2(z[b].data(), &zlen, data + b * kBlockSize, len, Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("zlib compress2 failed");
    z[b].resize(zlen);
  }
  putWord(out.header, blocks, headerBytes);
  putWord(out.header, kBlockSize, headerBytes);
  putWord(out.header, n % kBlockSize, headerBytes);
  for (const auto& b : z) putWord(out.header, b.size(), headerBytes);
  for (const auto& b : z) out.data.insert(out.data.end(), b.begin(), b.end());
  return out;
}

}  // namespace igacast::vtu
