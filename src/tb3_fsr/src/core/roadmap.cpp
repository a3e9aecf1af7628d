#include "tb3_fsr/roadmap.h"

#include <algorithm>
#include <stdexcept>

namespace tb3_fsr {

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

bool Roadmap::isChecked(int a, int b) const {
  for (const Edge& e : adjacency_.at(a)) {
    if (e.to == b && e.checked) return true;
  }
  return false;
}

void Roadmap::setChecked(int a, int b) {
  for (Edge& e : adjacency_.at(a)) e.checked = e.checked || e.to == b;
  for (Edge& e : adjacency_.at(b)) e.checked = e.checked || e.to == a;
}

void Roadmap::removeEdge(int a, int b) {
  auto drop = [](std::vector<Edge>& edges, int to) {
    edges.erase(std::remove_if(edges.begin(), edges.end(), [to](const Edge& e) { return e.to == to; }), edges.end());
  };
  drop(adjacency_.at(a), b);
  drop(adjacency_.at(b), a);
}

}  // namespace tb3_fsr
