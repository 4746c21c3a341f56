#pragma once
// TileDirectory: the layout of a sparse grid. A virtual width x height grid of cells is cut
// into square tiles of 2^bits x 2^bits cells; a tile's storage exists only once it has been
// allocated (a cell of it written or searched). The directory is one int32 per tile of the
// whole virtual grid (2^15 x 2^15 cells in tiles of 64 x 64: 256 K tiles, 1 MB), the slot
// of the tile's storage or 0: not allocated. Slots are numbered 1, 2, ... in allocation
// order; slot 0 is the owner's read-only tile of default values, so that reading a cell of
// an unallocated tile needs no branch. The owner keeps its per-cell arrays as pools of
// whole tiles: a cell's *address* is slot << 2 bits | ly << bits | lx (lx, ly its place in
// the tile), flat inside a tile (the neighbour in direction d is address + dy 2^bits + dx
// unless the cell is on the tile's border).
// Plain C++, no ROS types.
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace damn_planners {

class TileDirectory {
 public:
  TileDirectory(int width, int height, int bits) : b_(bits) {
    if (bits < 2 || bits > 10) throw std::invalid_argument("TileDirectory: tile bits must be in 2 .. 10");
    m_ = (1 << bits) - 1;
    tw_ = (width + m_) >> bits;
    th_ = (height + m_) >> bits;
    dir_.assign(static_cast<std::size_t>(tw_) * static_cast<std::size_t>(th_), 0);
    origin_.push_back({0, 0});  // slot 0: the default tile
  }
  int bits() const { return b_; }
  int tileSize() const { return m_ + 1; }
  int tileCells() const { return 1 << (2 * b_); }
  int tilesX() const { return tw_; }
  int tilesY() const { return th_; }
  // Slots in use, including the default one (0).
  int slots() const { return static_cast<int>(origin_.size()); }
  int allocatedTiles() const { return slots() - 1; }
  // The slot of the tile holding cell (x, y) (inside the grid), 0 if not allocated.
  int slot(int x, int y) const { return dir_[static_cast<std::size_t>((y >> b_) * tw_ + (x >> b_))]; }
  int local(int x, int y) const { return ((y & m_) << b_) | (x & m_); }
  // The address of cell (x, y): in the default tile (slot 0) if its tile is not allocated.
  int address(int x, int y) const { return (slot(x, y) << (2 * b_)) | local(x, y); }
  // Allocates the tile of cell (x, y) if it has none; returns its slot. The owner grows its
  // pools by tileCells() when slots() grows.
  int allocate(int x, int y) {
    int& s = dir_[static_cast<std::size_t>((y >> b_) * tw_ + (x >> b_))];
    if (s == 0) {
      if (slots() >= (1 << (30 - 2 * b_))) throw std::length_error("TileDirectory: too many tiles");
      s = slots();
      origin_.push_back({x & ~m_, y & ~m_});
    }
    return s;
  }
  // The tile slot, place and cell of an address.
  int slotOf(int a) const { return a >> (2 * b_); }
  int lx(int a) const { return a & m_; }
  int ly(int a) const { return (a >> b_) & m_; }
  int x(int a) const { return origin_[static_cast<std::size_t>(slotOf(a))].x + lx(a); }
  int y(int a) const { return origin_[static_cast<std::size_t>(slotOf(a))].y + ly(a); }
  int originX(int slot) const { return origin_[static_cast<std::size_t>(slot)].x; }
  int originY(int slot) const { return origin_[static_cast<std::size_t>(slot)].y; }
  // Not on its tile's border: its eight neighbours are in the same tile, at address + offset.
  bool tileInterior(int a) const {
    return static_cast<unsigned>(lx(a) - 1) < static_cast<unsigned>(m_ - 1) &&
           static_cast<unsigned>(ly(a) - 1) < static_cast<unsigned>(m_ - 1);
  }
  std::size_t bytes() const { return dir_.capacity() * sizeof(std::int32_t) + origin_.capacity() * sizeof(Origin); }

 private:
  struct Origin {
    int x, y;
  };
  int b_, m_ = 0, tw_ = 0, th_ = 0;
  std::vector<std::int32_t> dir_;
  std::vector<Origin> origin_;
};

}  // namespace damn_planners
