#include "tb3_fsr/roadmap.h"

#include <stdexcept>

namespace tb3_fsr {

void Roadmap::reserve(int vertices) {
  vertices_.reserve(vertices);
  adjacency_.reserve(vertices);
}

int Roadmap::addVertex(const Point2D& p) {
  vertices_.push_back(p);
  adjacency_.emplace_back();
  return size() - 1;
}

void Roadmap::addEdge(int a, int b) { addEdge(a, b, planarDistance(vertices_.at(a), vertices_.at(b))); }

void Roadmap::addEdge(int a, int b, double weight) { insert(a, b, weight, true); }

void Roadmap::addCandidateEdge(int a, int b) { insert(a, b, planarDistance(vertices_.at(a), vertices_.at(b)), false); }

void Roadmap::insert(int a, int b, double weight, bool checked) {
  if (a < 0 || b < 0 || a >= size() || b >= size() || !(weight >= 0.0)) {
    throw std::invalid_argument("roadmap: edge between unknown vertices or with a negative weight");
  }
  adjacency_[a].push_back({b, weight, checked});
  adjacency_[b].push_back({a, weight, checked});
}

}  // namespace tb3_fsr
