// The seed's Bidirectional RRT (section 2.2, parameters of section 4): two trees rooted at start and goal
// grown to tree_size nodes with straight edges of `step`, then the connection phase, alternating: one
// tree extends toward a random sample, the other extends greedily toward the new node with straight edges
// no longer than max_connect_edge. The seed stops after `connections` connections (1: its single
// connection; more: its "multiple connection" improvement).
// Beyond the seed (each switchable): the smaller tree explores, part of its samples are drawn around it,
// and once a path is known the trees can be densified with samples drawn only where a shorter path could
// pass (informed sampling); samples no tree could grow toward join the roadmap as vertices of their own.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tb3_fsr/planning/deadline.h"
#include "tb3_fsr/planning/motion_check.h"
#include "tb3_fsr/planning/nearest_index.h"
#include "tb3_fsr/planning/roadmap.h"

namespace tb3_fsr {

struct BiRRTParams {
  int tree_size = 50;
  double step = 0.8;              // m
  double max_connect_edge = 0.8;  // m
  int connections = 8;  // the multiple-connection default chosen with bench_planner
  // The smaller tree explores in the connection phase (the seed alternates): a tree shut in a room gets
  // the samples until it finds the door, instead of the other tree filling the map meanwhile.
  bool balance = true;
  // This share of the exploring tree's samples is drawn around it, in its nodes' bounding box grown by
  // local_margin (a dynamic domain), the rest from the whole map (0: the seed's uniform sampling).
  double local_share = 0.5;
  double local_margin = 2.0;  // m

  // The trees grown as the seed grows them: alternating, from uniform samples.
  void useSeedGrowth() {
    balance = false;
    local_share = 0.0;
  }
};

// Empty when valid, else what is wrong.
std::string validate(const BiRRTParams& params);

struct RRTTree {
  std::vector<Point2D> nodes;  // nodes[0] is the root
  std::vector<int> parent;     // -1 for the root
};

struct BiRRTResult {
  RRTTree start_tree;
  RRTTree goal_tree;
  // Connection edges as (start-tree node, goal-tree node).
  std::vector<std::pair<int, int>> connections;
  // Free samples of densify() that no tree could grow toward: roadmap vertices joined by links only.
  std::vector<Point2D> free_samples;
  bool timed_out = false;
  size_t nodeCount() const { return start_tree.nodes.size() + goal_tree.nodes.size() + free_samples.size(); }
};

class BiRRT {
 public:
  // Samples with the seeded mt19937_64 (the same seed gives the same trees). Throws std::invalid_argument for
  // invalid parameters (validate).
  BiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal, const BiRRTParams& params, uint64_t seed);
  BiRRT(const BiRRT&) = delete;
  BiRRT& operator=(const BiRRT&) = delete;

  // Phase 1 (the first time), then the connection phase until `connections` connections in all. False
  // when the deadline came first (result().timed_out is set).
  bool connect(int connections, Deadline deadline);
  // Samples only inside the ellipse of the points p with |start p| + |p goal| < cost from now on: no path
  // through a point outside it is shorter. False (and nothing changed) when no path can be shorter.
  bool restrictSamples(double cost);
  // Draws `samples` samples (from the ellipse once restricted): the smaller tree extends toward each, and
  // a free sample it cannot extend toward at all joins result().free_samples. False at the deadline.
  bool densify(long samples, Deadline deadline);
  // Area (m2) samples are drawn from: the free cells' bounding box, or the part of it the ellipse covers.
  double samplingArea() const;

  const BiRRTResult& result() const { return r_; }

 private:
  enum class Extend { kTrapped, kAdvanced, kReached };
  // A tree, the index of its nodes and their bounding box.
  struct Tree {
    RRTTree& nodes;
    NearestIndex& index;
    Point2D& lo;
    Point2D& hi;
  };
  Tree tree(bool start) {
    return start ? Tree{r_.start_tree, start_index_, start_lo_, start_hi_} : Tree{r_.goal_tree, goal_index_, goal_lo_, goal_hi_};
  }
  bool startExplores();
  // A sample for the given tree to extend toward.
  Point2D sample(bool start_tree);
  bool insideEllipse(const Point2D& p) const;
  static int add(Tree t, const Point2D& p, int parent);
  Extend extend(Tree t, const Point2D& q, int* added);
  int connectGreedily(Tree t, const Point2D& target, Deadline deadline);
  // Reads the clock every 16th call: a read costs about as much as an extension.
  bool timeUp(Deadline deadline) { return ++iteration_ % 16 == 0 && expired(deadline); }

  const MotionCheck& check_;
  BiRRTParams params_;
  Point2D start_, goal_;
  std::mt19937_64 rng_;
  Point2D lo_, hi_;  // the free cells' bounding box
  // Informed sampling: the ellipse's centre, unit major axis and half axes, and the box samples come from.
  bool restricted_ = false;
  Point2D centre_, axis_;
  double half_major_ = 0.0, half_minor_ = 0.0;
  Point2D sample_lo_, sample_hi_;
  BiRRTResult r_;
  NearestIndex start_index_, goal_index_;
  Point2D start_lo_, start_hi_, goal_lo_, goal_hi_;
  bool grown_ = false;  // phase 1 done
  bool start_explores_ = true;
  long iteration_ = 0;
};

// Phase 1 and the connection phase until params.connections connections (with useSeedGrowth(): the seed's
// BiRRT).
BiRRTResult growBiRRT(const MotionCheck& check, const Point2D& start, const Point2D& goal,
                      const BiRRTParams& params, uint64_t seed, Deadline deadline);

// Both trees and all connection edges as one graph: vertex 0 is the start, vertex start_tree.size() the goal,
// the free samples after the goal tree's nodes. With link_radius > 0 (beyond the seed) any two vertices closer
// than it are joined as well by candidate edges (checked only when A* would use them), so that A* can leave a
// tree's branch for a shorter way round an obstacle; with link_neighbours > 0 the radius shrinks where
// vertices crowd (Roadmap::link).
Roadmap buildRoadmap(const BiRRTResult& result, double link_radius, int link_neighbours = 0);

}  // namespace tb3_fsr
