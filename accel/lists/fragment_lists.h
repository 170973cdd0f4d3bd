// Per-pixel fragment lists stored as in paper section 7: one buffer of pages of
// `pageSize` fragments; a pixel's list is a chain of pages (newest first); pages are
// handed out by an allocation grid of gx x gy atomic counters, pixel (x, y) asking
// counter (x mod gx, y mod gy), counter c owning pages c, c + G, c + 2G, ... (G = gx
// gy): concurrent requests rarely meet on one counter, at the price of unused pages
// between the counters' high-water marks (Fig. 8), which memoryExtent() measures.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "accel/common/fragment.h"

namespace igacast {

// Memory for the lists, uninitialised, mapped only where touched and in 2 MB pages where
// the kernel allows them (mmap and madvise; operator new under AddressSanitizer): the
// lists are allocated for each frame, and the bridge's total view at 1024x1024 touches 8
// MB of list heads and 10 MB of pages, 4,500 page faults of 4 kB each frame (its generate
// pass 40 -> 30 ms, medians of 12 frames, 2 cores).
class LargeBuffer {
 public:
  explicit LargeBuffer(size_t bytes);
  ~LargeBuffer();
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;
  template <class T>
  T* as() const {
    return static_cast<T*>(data_);
  }

 private:
  void* data_ = nullptr;
  size_t bytes_ = 0;
};

class FragmentLists {
 public:
  // Lists for the pixels of [row0, row0 + height) x [col0, col0 + width).
  FragmentLists(int width, int height, int pageSize, int gridX, int gridY, size_t budgetBytes,
                int row0 = 0, int col0 = 0);

  // Empties every list and every counter (a new wave).
  void reset();
  // Appends to pixel (row, col); false if its counter has no page left (overflow).
  // Safe for concurrent calls on different pixels.
  bool append(int row, int col, const Fragment& f);

  template <class F>
  void forEach(int row, int col, F&& f) const {
    const size_t p = static_cast<size_t>(row - row0_) * width_ + (col - col0_);
    uint32_t page = head_[p];
    uint32_t n = headCount_[p];
    while (page != kNone) {
      const Fragment* base = &pool_[static_cast<size_t>(page) * pageSize_];
      for (uint32_t i = 0; i < n; ++i) f(base[i]);
      page = next_[page];
      n = pageSize_;
    }
  }
  uint32_t count(int row, int col) const;

  size_t capacityBytes() const { return poolSize_ * sizeof(Fragment); }
  // Bytes of the buffer up to the highest page any counter handed out: what a GPU
  // would have to reserve for this frame.
  size_t memoryExtent() const;
  size_t pagesUsed() const;
  int pageSize() const { return pageSize_; }
  int counterCount() const { return gx_ * gy_; }

 private:
  static constexpr uint32_t kNone = 0xffffffffu;

 public:
  // Per pixel of the image, beside the budget: the newest page and its fill (head_, headCount_).
  static constexpr size_t kBytesPerPixel = 2 * sizeof(uint32_t);

 private:
  int width_, pageSize_, gx_, gy_, row0_, col0_;
  size_t pixels_, pagesPerCounter_;
  LargeBuffer heads_;  // per pixel: newest page (head_), fragments in it (headCount_)
  uint32_t *head_, *headCount_;
  // The budget, allocated but not initialised: pages are touched only when used.
  size_t poolSize_;
  LargeBuffer poolBuffer_, nextBuffer_;
  Fragment* pool_;
  uint32_t* next_;  // per page: the pixel's previous page
  std::unique_ptr<std::atomic<uint32_t>[]> counters_;
};

}  // namespace igacast
