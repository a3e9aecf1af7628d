// An undirected graph of points joined by straight edges weighted by their length: the BiRRT's two trees
// and their connection edges form one roadmap that A* searches, with candidate links between close
// vertices that are not collision-checked yet (A* checks those it would use).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

class Roadmap {
 public:
  struct Edge {
    int to;
    double length;
    bool checked;  // known collision-free
  };

  // Capacity for `vertices` vertices, and for `degree` added edges at vertex v (no reallocation while adding).
  void reserve(int vertices);
  void reserveEdges(int v, size_t degree) { adjacency_.at(v).reserve(degree); }
  // Throws std::logic_error once the vertices are linked.
  int addVertex(const Point2D& p);
  // Adds an undirected edge weighted by the Euclidean distance of its ends.
  void addEdge(int a, int b);
  // Adds an undirected edge with an explicit non-negative weight (used by tests of the search).
  void addEdge(int a, int b, double weight);
  // Joins every two vertices at most `radius` apart that no added edge joins by a candidate edge (its
  // segment not checked yet). Links are implicit: a bucket grid of `radius` cells finds them when
  // forEachEdge visits a vertex, so a search pays only for the vertices it expands. Call it after the
  // last vertex is added.
  void link(double radius);

  int size() const { return static_cast<int>(vertices_.size()); }
  const Point2D& vertex(int i) const { return vertices_[i]; }
  // Calls f(const Edge&) for every edge at vertex v: the added edges in order, then the links.
  template <typename F>
  void forEachEdge(int v, F&& f) const;

 private:
  void insert(int a, int b, double weight);
  int bucketX(double x) const { return std::clamp(static_cast<int>((x - bucket_origin_.x) / bucket_size_), 0, buckets_x_ - 1); }
  int bucketY(double y) const { return std::clamp(static_cast<int>((y - bucket_origin_.y) / bucket_size_), 0, buckets_y_ - 1); }

  std::vector<Point2D> vertices_;
  std::vector<std::vector<Edge>> adjacency_;  // added edges
  double link_radius_ = 0.0;
  double bucket_size_ = 0.0;  // a little over the radius, so rounding never puts linked vertices two buckets apart
  Point2D bucket_origin_;
  int buckets_x_ = 0, buckets_y_ = 0;
  std::vector<int> bucket_start_;     // per bucket (row-major), its first entry in bucket_vertices_; one more at the end
  std::vector<int> bucket_vertices_;  // vertex ids, bucket by bucket
};

template <typename F>
void Roadmap::forEachEdge(int v, F&& f) const {
  const std::vector<Edge>& added = adjacency_[v];
  for (const Edge& e : added) f(e);
  if (link_radius_ <= 0.0) return;
  const Point2D& p = vertices_[v];
  const double radius2 = link_radius_ * link_radius_;
  const int bx = bucketX(p.x), by = bucketY(p.y);
  for (int y = std::max(0, by - 1); y <= std::min(buckets_y_ - 1, by + 1); ++y) {
    for (int x = std::max(0, bx - 1); x <= std::min(buckets_x_ - 1, bx + 1); ++x) {
      const int bucket = y * buckets_x_ + x;
      for (int k = bucket_start_[bucket]; k < bucket_start_[bucket + 1]; ++k) {
        const int u = bucket_vertices_[k];
        const double dx = vertices_[u].x - p.x, dy = vertices_[u].y - p.y, d2 = dx * dx + dy * dy;
        if (u == v || d2 > radius2) continue;
        if (std::any_of(added.begin(), added.end(), [u](const Edge& e) { return e.to == u; })) continue;
        f(Edge{u, std::sqrt(d2), false});
      }
    }
  }
}

}  // namespace tb3_fsr
