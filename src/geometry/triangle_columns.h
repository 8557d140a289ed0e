// Triangles by component: column (v, k) holds axis k of vertex v of every triangle, so
// that the same component of consecutive triangles is one load. A view can permute the
// columns, which gives the triangles with their vertices rotated or reversed, or with the
// axes relabelled, without copying them.
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "geometry/triangle.h"

namespace wtcheck {

struct TriangleColumns {
  const float* c[3][3] = {};  // c[v][k][i]: axis k of vertex v of triangle i
  std::size_t size = 0;

  // Vertex v of the view is vertex `from[v]` of this one.
  TriangleColumns with_vertices(int from0, int from1, int from2) const {
    TriangleColumns t = *this;
    const int from[3] = {from0, from1, from2};
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) t.c[v][k] = c[from[v]][k];
    return t;
  }
  // Axis k of the view is axis `from[k]` of this one.
  TriangleColumns with_axes(int from0, int from1, int from2) const {
    TriangleColumns t = *this;
    const int from[3] = {from0, from1, from2};
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) t.c[v][k] = c[v][from[k]];
    return t;
  }
};

// Owns the columns of a list of triangles; reused from case to case.
class TriangleColumnStore {
 public:
  TriangleColumnStore() = default;
  // The view points into the store's own data: a move hands both over (the source is left
  // empty), a copy would leave the view pointing into the source.
  TriangleColumnStore(const TriangleColumnStore&) = delete;
  TriangleColumnStore& operator=(const TriangleColumnStore&) = delete;
  TriangleColumnStore(TriangleColumnStore&& o) noexcept : data_(std::move(o.data_)), view_(o.view_) { o.clear(); }
  TriangleColumnStore& operator=(TriangleColumnStore&& o) noexcept {
    data_ = std::move(o.data_);
    view_ = o.view_;
    o.clear();
    return *this;
  }

  void assign(std::span<const Triangle> tris) {
    const std::size_t n = tris.size();
    data_.resize(9 * n);
    view_.size = n;
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) {
        float* col = data_.data() + (3 * v + k) * n;
        for (std::size_t i = 0; i < n; ++i) col[i] = tris[i][v][k];
        view_.c[v][k] = col;
      }
  }
  const TriangleColumns& columns() const { return view_; }

 private:
  void clear() {
    data_.clear();
    view_ = {};
  }

  std::vector<float> data_;
  TriangleColumns view_;
};

// Triangles for a kernel: as a list, and by columns when the caller has them (a kernel may
// screen them lane by lane; its answers are those it gives on the list).
struct TriangleBatch {
  std::span<const Triangle> triangles;
  const TriangleColumns* columns = nullptr;
};

}  // namespace wtcheck
