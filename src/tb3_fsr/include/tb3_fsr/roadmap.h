// An undirected graph of points joined by straight edges weighted by their length: the BiRRT's two trees
// and their connection edges form one roadmap that A* searches. Candidate edges are not collision-checked
// yet (A* checks those it would use).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "tb3_fsr/pose.h"

namespace tb3_fsr {

// distance() without std::hypot's overflow care, which costs more than the rest of a roadmap search on
// planar map coordinates.
inline double planarDistance(const Point2D& a, const Point2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

class Roadmap {
 public:
  struct Edge {
    int to;
    double length;
    bool checked;  // known collision-free
  };

  // Capacity for `vertices` vertices / for `degree` edges at vertex v (no reallocation while adding).
  void reserve(int vertices);
  void reserveEdges(int v, size_t degree) { adjacency_.at(v).reserve(degree); }

  int addVertex(const Point2D& p);
  // Adds an undirected edge weighted by the Euclidean distance of its ends.
  void addEdge(int a, int b);
  // Adds an undirected edge with an explicit non-negative weight (used by tests of the search).
  void addEdge(int a, int b, double weight);
  // An edge whose segment has not been checked yet.
  void addCandidateEdge(int a, int b);

  int size() const { return static_cast<int>(vertices_.size()); }
  const Point2D& vertex(int i) const { return vertices_[i]; }
  const std::vector<Edge>& edges(int i) const { return adjacency_[i]; }

 private:
  void insert(int a, int b, double weight, bool checked);

  std::vector<Point2D> vertices_;
  std::vector<std::vector<Edge>> adjacency_;
};

}  // namespace tb3_fsr
