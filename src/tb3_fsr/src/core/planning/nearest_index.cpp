#include "tb3_fsr/planning/nearest_index.h"

#include <algorithm>
#include <limits>

namespace tb3_fsr {

namespace {
// Ranges this small are scanned instead of split; the newest points, fewer than kTail, are scanned too.
constexpr int kLeaf = 8;
constexpr int kTail = 32;
}  // namespace

void NearestIndex::add(const Point2D& p) {
  const int id = static_cast<int>(points_.size());
  points_.push_back(p);
  tree_.push_back({p.x, p.y, id});
  const int indexed = blocks_.empty() ? 0 : blocks_.back().begin + blocks_.back().size;
  if (id + 1 - indexed < kTail) return;
  blocks_.push_back({indexed, kTail, p, p});
  for (int k = indexed; k < indexed + kTail; ++k) {
    Block& b = blocks_.back();
    b.lo = {std::min(b.lo.x, tree_[k].x), std::min(b.lo.y, tree_[k].y)};
    b.hi = {std::max(b.hi.x, tree_[k].x), std::max(b.hi.y, tree_[k].y)};
  }
  build(indexed, indexed + kTail, true);
  // Blocks of equal size merge (their ids are adjacent), like the carries of a binary counter.
  while (blocks_.size() >= 2 && blocks_[blocks_.size() - 2].size == blocks_.back().size) {
    const Block newer = blocks_.back();
    blocks_.pop_back();
    Block& b = blocks_.back();
    b.size *= 2;
    b.lo = {std::min(b.lo.x, newer.lo.x), std::min(b.lo.y, newer.lo.y)};
    b.hi = {std::max(b.hi.x, newer.hi.x), std::max(b.hi.y, newer.hi.y)};
    build(blocks_.back().begin, blocks_.back().begin + blocks_.back().size, true);
  }
}

// The implicit 2-d tree of tree_[lo, hi): the median on the axis at the middle, each half split on the
// other axis.
void NearestIndex::build(int lo, int hi, bool by_x) {
  if (hi - lo <= kLeaf) return;
  const int mid = lo + (hi - lo) / 2;
  std::nth_element(tree_.begin() + lo, tree_.begin() + mid, tree_.begin() + hi, [by_x](const Entry& a, const Entry& b) {
    const double ka = by_x ? a.x : a.y, kb = by_x ? b.x : b.y;
    return ka < kb || (ka == kb && a.id < b.id);
  });
  build(lo, mid, !by_x);
  build(mid + 1, hi, !by_x);
}

void NearestIndex::search(int lo, int hi, bool by_x, const Point2D& q, int& best, double& best_d2) const {
  auto consider = [&](const Entry& e) {
    const double dx = e.x - q.x, dy = e.y - q.y, d2 = dx * dx + dy * dy;
    if (d2 < best_d2 || (d2 == best_d2 && e.id < best)) best_d2 = d2, best = e.id;
  };
  if (hi - lo <= kLeaf) {
    for (int k = lo; k < hi; ++k) consider(tree_[k]);
    return;
  }
  const int mid = lo + (hi - lo) / 2;
  const Entry& p = tree_[mid];
  const double gap = by_x ? q.x - p.x : q.y - p.y;
  consider(p);
  // The side holding q first; the other only if it may hold a point as near (ties count: lower ids).
  if (gap < 0.0) {
    search(lo, mid, !by_x, q, best, best_d2);
    if (gap * gap <= best_d2) search(mid + 1, hi, !by_x, q, best, best_d2);
  } else {
    search(mid + 1, hi, !by_x, q, best, best_d2);
    if (gap * gap <= best_d2) search(lo, mid, !by_x, q, best, best_d2);
  }
}

int NearestIndex::nearest(const Point2D& q) const {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const Block& b : blocks_) {
    const double dx = std::max({b.lo.x - q.x, 0.0, q.x - b.hi.x}), dy = std::max({b.lo.y - q.y, 0.0, q.y - b.hi.y});
    if (dx * dx + dy * dy <= best_d2) search(b.begin, b.begin + b.size, true, q, best, best_d2);
  }
  // The tail, in id order: scanned.
  for (size_t k = blocks_.empty() ? 0 : blocks_.back().begin + blocks_.back().size; k < tree_.size(); ++k) {
    const double dx = tree_[k].x - q.x, dy = tree_[k].y - q.y, d2 = dx * dx + dy * dy;
    if (d2 < best_d2 || (d2 == best_d2 && tree_[k].id < best)) best_d2 = d2, best = tree_[k].id;
  }
  return best;
}

}  // namespace tb3_fsr
