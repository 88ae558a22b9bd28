// Cell-linked list with cells of size 2h (the kernel support), particles sorted by cell.
//
// Cells are numbered row by row (cell = iz * nx + ix), so the three cells of one row around a
// particle are contiguous in the sorted arrays: a neighbour search visits three ranges.
// Sorting by cell every pass keeps neighbours close in memory. The counting sort is stable, so
// sorting an already sorted array leaves it unchanged (results do not depend on extra sorts).
//
// The walk over the candidates of a cell's 3 x 3 block is one HF_HD template (for_each_candidate)
// over a raw view of the grid, shared by the gather form of the interaction pass and the
// sampling at points; the CPU's pass walks the forward half of it (for_each_forward_candidate).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "common.hpp"

namespace hf {

HF_HD int imin(int a, int b) { return a < b ? a : b; }
HF_HD int imax(int a, int b) { return a > b ? a : b; }

// What a neighbour walk reads of the grid.
struct CellView {
    const uint32_t* begin;  // begin[c] .. begin[c+1]: the sorted particles of cell c
    int nx, nz;
    double x0, z0, size;
};

// Calls visit(b) for every particle b in the cells around cell (cx, cz), cells outside the
// grid left out (a point may lie outside it; a particle's own cell never does).
template <class Visit>
HF_HD void for_each_candidate(const CellView& g, int cx, int cz, Visit& visit) {
    const int c_lo = imax(cx - 1, 0), c_hi = imin(cx + 1, g.nx - 1);
    if (c_lo > c_hi) return;
    for (int row = imax(cz - 1, 0); row <= imin(cz + 1, g.nz - 1); ++row) {
        const uint32_t b1 = g.begin[row * g.nx + c_hi + 1];
        for (uint32_t b = g.begin[row * g.nx + c_lo]; b < b1; ++b) visit(b);
    }
}

// Calls visit(b) once for every particle b of the 3 x 3 block around particle a's cell
// (cx, cz) that follows a in this order: the rest of a's own cell and the cell to its right
// (contiguous in the sorted arrays), then the three cells of the row above. Over all particles
// this visits each pair of the 3 x 3 search exactly once.
template <class Visit>
inline void for_each_forward_candidate(const CellView& g, uint32_t a, int cx, int cz,
                                       Visit& visit) {
    const uint32_t same_row_end = g.begin[cz * g.nx + imin(cx + 1, g.nx - 1) + 1];
    for (uint32_t b = a + 1; b < same_row_end; ++b) visit(b);
    if (cz + 1 >= g.nz) return;
    const int row = (cz + 1) * g.nx;
    const uint32_t b1 = g.begin[row + imin(cx + 1, g.nx - 1) + 1];
    for (uint32_t b = g.begin[row + imax(cx - 1, 0)]; b < b1; ++b) visit(b);
}

struct CellGrid {
    double x0 = 0, z0 = 0;   // lower-left corner
    double size = 1;         // cell size 2h
    int nx = 1, nz = 1;
    std::vector<uint32_t> begin;  // begin[c] .. begin[c+1]: particles of cell c; last = excluded

    void setup(double xmin, double xmax, double zmin, double zmax, double cell_size) {
        x0 = xmin;
        z0 = zmin;
        size = cell_size;
        nx = std::max(1, (int)std::ceil((xmax - xmin) / size));
        nz = std::max(1, (int)std::ceil((zmax - zmin) / size));
        begin.assign((size_t)nx * nz + 2, 0);
    }
    int ncells() const { return nx * nz; }
    CellView view() const { return {begin.data(), nx, nz, x0, z0, size}; }

    // Cell of a point, or ncells() (the excluded bucket) when it is outside the grid.
    uint32_t cell_of(double x, double z) const {
        const double fx = (x - x0) / size, fz = (z - z0) / size;
        if (!(fx >= 0.0 && fz >= 0.0 && fx < nx && fz < nz)) return (uint32_t)ncells();
        return (uint32_t)((int)fz * nx + (int)fx);
    }
};

}  // namespace hf
