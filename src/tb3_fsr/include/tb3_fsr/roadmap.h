// An undirected graph of points joined by straight edges weighted by their length: the BiRRT's two trees
// and their connection edges form one roadmap that A* searches.
#pragma once

#include <vector>

#include "tb3_fsr/pose.h"

namespace tb3_fsr {

class Roadmap {
 public:
  struct Edge {
    int to;
    double length;
  };

  int addVertex(const Point2D& p);
  // Adds an undirected edge weighted by the Euclidean distance of its ends.
  void addEdge(int a, int b);
  // Adds an undirected edge with an explicit non-negative weight (used by tests of the search).
  void addEdge(int a, int b, double weight);

  int size() const { return static_cast<int>(vertices_.size()); }
  const Point2D& vertex(int i) const { return vertices_[i]; }
  const std::vector<Edge>& edges(int i) const { return adjacency_[i]; }

 private:
  std::vector<Point2D> vertices_;
  std::vector<std::vector<Edge>> adjacency_;
};

}  // namespace tb3_fsr
