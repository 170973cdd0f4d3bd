// Screen tiles: the unit of parallel work of every front end. The pixel window cut
// into size x size tiles, row-major (the last row and column of tiles may be
// smaller); each tile is itself a PixelWindow.
#pragma once

#include <algorithm>
#include <cstddef>

#include "kernel/camera.h"

namespace igacast {

struct ScreenTiles {
  PixelWindow window;
  int size = 1;
  int tilesX = 0, tilesY = 0;

  ScreenTiles(const PixelWindow& w, int tileSize)
      : window(w),
        size(std::max(1, tileSize)),
        tilesX(std::max(0, (w.col1 - w.col0 + size - 1) / size)),
        tilesY(std::max(0, (w.row1 - w.row0 + size - 1) / size)) {}

  size_t count() const { return static_cast<size_t>(tilesX) * static_cast<size_t>(tilesY); }
  // The tile holding pixel (row, col) of the window: its row and column of tiles.
  int tileRow(int row) const { return (row - window.row0) / size; }
  int tileCol(int col) const { return (col - window.col0) / size; }
  size_t index(int tileRow, int tileCol) const {
    return static_cast<size_t>(tileRow) * static_cast<size_t>(tilesX) + tileCol;
  }
  PixelWindow tile(size_t i) const {
    PixelWindow t;
    t.row0 = window.row0 + static_cast<int>(i / static_cast<size_t>(tilesX)) * size;
    t.col0 = window.col0 + static_cast<int>(i % static_cast<size_t>(tilesX)) * size;
    t.row1 = std::min(window.row1, t.row0 + size);
    t.col1 = std::min(window.col1, t.col0 + size);
    return t;
  }
};

}  // namespace igacast
