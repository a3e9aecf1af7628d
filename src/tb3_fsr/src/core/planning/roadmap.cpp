#include "tb3_fsr/planning/roadmap.h"

#include <cmath>
#include <stdexcept>

namespace tb3_fsr {

void Roadmap::reserve(int vertices) {
  vertices_.reserve(vertices);
  adjacency_.reserve(vertices);
}

int Roadmap::addVertex(const Point2D& p) {
  if (link_radius_ > 0.0) throw std::logic_error("roadmap: vertex added after link()");
  vertices_.push_back(p);
  adjacency_.emplace_back();
  return size() - 1;
}

void Roadmap::addEdge(int a, int b) { addEdge(a, b, distance(vertices_.at(a), vertices_.at(b))); }

void Roadmap::addEdge(int a, int b, double weight) { insert(a, b, weight); }

void Roadmap::insert(int a, int b, double weight) {
  if (a < 0 || b < 0 || a >= size() || b >= size() || !(weight >= 0.0)) {
    throw std::invalid_argument("roadmap: edge between unknown vertices or with a negative weight");
  }
  adjacency_[a].push_back({b, weight, true});
  adjacency_[b].push_back({a, weight, true});
}

void Roadmap::link(double radius, int neighbours) {
  if (!(radius > 0.0) || vertices_.empty()) return;
  Point2D lo = vertices_.front(), hi = lo;
  for (const Point2D& p : vertices_) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  link_radius_ = radius;
  bucket_size_ = radius / kBucketsPerRadius * (1.0 + 1e-9);
  bucket_origin_ = lo;
  buckets_x_ = static_cast<int>((hi.x - lo.x) / bucket_size_) + 1;
  buckets_y_ = static_cast<int>((hi.y - lo.y) / bucket_size_) + 1;
  // Counting sort of the vertex ids by bucket.
  std::vector<int> bucket_of(vertices_.size());
  bucket_start_.assign(static_cast<size_t>(buckets_x_) * buckets_y_ + 1, 0);
  for (size_t v = 0; v < vertices_.size(); ++v) {
    bucket_of[v] = bucketY(vertices_[v].y) * buckets_x_ + bucketX(vertices_[v].x);
    ++bucket_start_[bucket_of[v] + 1];
  }
  for (size_t b = 1; b < bucket_start_.size(); ++b) bucket_start_[b] += bucket_start_[b - 1];
  bucket_vertices_.resize(vertices_.size());
  std::vector<int> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (size_t v = 0; v < vertices_.size(); ++v) bucket_vertices_[fill[bucket_of[v]]++] = static_cast<int>(v);
  radius_.assign(vertices_.size(), radius);
  if (neighbours <= 0) return;
  // The vertices in the square of buckets within the full radius give the local density.
  const double square = (2 * kBucketsPerRadius + 1) * bucket_size_;
  for (size_t v = 0; v < vertices_.size(); ++v) {
    const int bx = bucketX(vertices_[v].x), by = bucketY(vertices_[v].y);
    int count = 0;
    for (int y = std::max(0, by - kBucketsPerRadius); y <= std::min(buckets_y_ - 1, by + kBucketsPerRadius); ++y) {
      const int row = y * buckets_x_;
      const int x0 = std::max(0, bx - kBucketsPerRadius), x1 = std::min(buckets_x_ - 1, bx + kBucketsPerRadius);
      count += bucket_start_[row + x1 + 1] - bucket_start_[row + x0];
    }
    const double density = count / (square * square);
    radius_[v] = std::min(radius, std::sqrt(neighbours / (M_PI * density)));
  }
}

}  // namespace tb3_fsr
