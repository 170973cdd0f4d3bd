#include "accel/lists/fragment_lists.h"

#include <sys/mman.h>

#include <algorithm>
#include <new>
#include <stdexcept>

namespace igacast {

// Under AddressSanitizer from operator new, whose bounds it checks (mmap's it does not).
#if defined(__SANITIZE_ADDRESS__)
#define IGACAST_LARGE_BUFFER_NEW 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IGACAST_LARGE_BUFFER_NEW 1
#endif
#endif

LargeBuffer::LargeBuffer(size_t bytes) : bytes_(std::max<size_t>(bytes, 1)) {
#ifdef IGACAST_LARGE_BUFFER_NEW
  data_ = ::operator new(bytes_);
#else
  data_ = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (data_ == MAP_FAILED) {
    data_ = nullptr;
    throw std::bad_alloc();
  }
  madvise(data_, bytes_, MADV_HUGEPAGE);  // a hint: without it, 4 kB pages
#endif
}

LargeBuffer::~LargeBuffer() {
#ifdef IGACAST_LARGE_BUFFER_NEW
  ::operator delete(data_);
#else
  if (data_) munmap(data_, bytes_);
#endif
}

namespace {

size_t checkedPagesPerCounter(size_t budgetBytes, int pageSize, int gridX, int gridY) {
  if (pageSize < 1 || gridX < 1 || gridY < 1)
    throw std::invalid_argument("lists: page size and allocation grid must be positive");
  const size_t G = static_cast<size_t>(gridX) * gridY;
  const size_t pages = budgetBytes / (sizeof(Fragment) * pageSize + sizeof(uint32_t));
  if (pages / G == 0)
    throw std::invalid_argument("lists: the fragment budget holds less than one page per counter");
  return pages / G;
}

}  // namespace

FragmentLists::FragmentLists(int width, int height, int pageSize, int gridX, int gridY,
                             size_t budgetBytes, int row0, int col0)
    : width_(width),
      pageSize_(pageSize),
      gx_(gridX),
      gy_(gridY),
      row0_(row0),
      col0_(col0),
      pixels_(static_cast<size_t>(width) * height),
      pagesPerCounter_(checkedPagesPerCounter(budgetBytes, pageSize, gridX, gridY)),
      heads_(2 * pixels_ * sizeof(uint32_t)),
      head_(heads_.as<uint32_t>()),
      headCount_(head_ + pixels_),
      poolSize_(pagesPerCounter_ * gridX * gridY * pageSize),
      poolBuffer_(poolSize_ * sizeof(Fragment)),
      nextBuffer_(pagesPerCounter_ * gridX * gridY * sizeof(uint32_t)),
      pool_(poolBuffer_.as<Fragment>()),
      next_(nextBuffer_.as<uint32_t>()),
      counters_(std::make_unique<std::atomic<uint32_t>[]>(static_cast<size_t>(gridX) * gridY)) {
  reset();
}

void FragmentLists::reset() {
  std::fill_n(head_, pixels_, kNone);
  std::fill_n(headCount_, pixels_, 0u);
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
