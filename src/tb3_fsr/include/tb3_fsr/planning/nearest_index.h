// Exact nearest-point queries on a growing point set (a tree's nodes): static 2-d trees over blocks of
// 1, 2, 4, ... points (the logarithmic method), rebuilt by merging equal blocks as points are added, so
// that a query visits O(log^2 n) entries wherever the query point lies.
#pragma once

#include <vector>

#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

class NearestIndex {
 public:
  // Adds the next point: its id is the number of points added before it.
  void add(const Point2D& p);
  size_t size() const { return points_.size(); }
  const Point2D& point(int id) const { return points_[id]; }

  // The id of the point nearest to q, the lowest id among equally near ones (as a scan in id order would
  // find it); -1 when empty.
  int nearest(const Point2D& q) const;

 private:
  struct Entry {
    double x, y;
    int id;
  };
  struct Block {
    int begin, size;  // ids [begin, begin + size), in 2-d tree order in tree_[begin, begin + size)
    Point2D lo, hi;   // bounding box
  };
  void build(int lo, int hi, bool by_x);
  void search(int lo, int hi, bool by_x, const Point2D& q, int& best, double& best_d2) const;

  std::vector<Point2D> points_;
  std::vector<Entry> tree_;  // the points with their ids, block by block in 2-d tree order
  std::vector<Block> blocks_;  // sizes strictly decreasing
};

}  // namespace tb3_fsr
