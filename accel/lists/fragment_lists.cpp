#include "accel/lists/fragment_lists.h"

#include <algorithm>
#include <stdexcept>

namespace igacast {

FragmentLists::FragmentLists(int width, int height, int pageSize, int gridX, int gridY,
                             size_t budgetBytes, int row0, int col0)
    : width_(width),
      pageSize_(pageSize),
      gx_(gridX),
      gy_(gridY),
      row0_(row0),
      col0_(col0) {
  if (pageSize < 1 || gridX < 1 || gridY < 1)
    throw std::invalid_argument("lists: page size and allocation grid must be positive");
  const size_t G = static_cast<size_t>(gx_) * gy_;
  const size_t pages = budgetBytes / (sizeof(Fragment) * pageSize_ + sizeof(uint32_t));
  pagesPerCounter_ = pages / G;
  if (pagesPerCounter_ == 0)
    throw std::invalid_argument("lists: the fragment budget holds less than one page per counter");
  poolSize_ = pagesPerCounter_ * G * pageSize_;
  pool_.reset(new Fragment[poolSize_]);
  next_.reset(new uint32_t[pagesPerCounter_ * G]);
  head_.assign(static_cast<size_t>(width) * height, kNone);
  headCount_.assign(static_cast<size_t>(width) * height, 0);
  counters_ = std::make_unique<std::atomic<uint32_t>[]>(G);
  reset();
}

void FragmentLists::reset() {
  std::fill(head_.begin(), head_.end(), kNone);
  std::fill(headCount_.begin(), headCount_.end(), 0u);
  for (int c = 0; c < gx_ * gy_; ++c) counters_[c].store(0, std::memory_order_relaxed);
}

bool FragmentLists::append(int row, int col, const Fragment& f) {
  const size_t p = static_cast<size_t>(row - row0_) * width_ + (col - col0_);
  if (head_[p] == kNone || headCount_[p] == static_cast<uint32_t>(pageSize_)) {
    const int c = (col % gx_) + gx_ * (row % gy_);
    const uint32_t k = counters_[c].fetch_add(1, std::memory_order_relaxed);
    if (k >= pagesPerCounter_) return false;
    const uint32_t page = k * static_cast<uint32_t>(gx_ * gy_) + static_cast<uint32_t>(c);
    next_[page] = head_[p];
    head_[p] = page;
    headCount_[p] = 0;
  }
  pool_[static_cast<size_t>(head_[p]) * pageSize_ + headCount_[p]++] = f;
  return true;
}

uint32_t FragmentLists::count(int row, int col) const {
  uint32_t n = 0;
  forEach(row, col, [&](const Fragment&) { ++n; });
  return n;
}

size_t FragmentLists::memoryExtent() const {
  size_t top = 0;
  for (int c = 0; c < gx_ * gy_; ++c) {
    const size_t k = std::min<size_t>(counters_[c].load(), pagesPerCounter_);
    if (k > 0) top = std::max(top, (k - 1) * gx_ * gy_ + c + 1);
  }
  return top * pageSize_ * sizeof(Fragment);
}

size_t FragmentLists::pagesUsed() const {
  size_t n = 0;
  for (int c = 0; c < gx_ * gy_; ++c) n += std::min<size_t>(counters_[c].load(), pagesPerCounter_);
  return n;
}

}  // namespace igacast
