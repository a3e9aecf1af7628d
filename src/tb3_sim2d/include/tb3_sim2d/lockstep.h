// Lockstep (real_time_factor 0): after publishing step k the simulator waits until every node it was given
// has answered step k on /sim/lockstep_ack (std_msgs/Header, stamp = step k's stamp), and until every
// /cmd_vel a node had sent before answering has arrived, so step k+1 runs with exactly the commands computed
// from step k, however fast or slow the nodes are. An answer with frame_id "cmd_vel" carries in seq the
// number of /cmd_vel messages its node had published (roscpp keeps seq as set; rospy overwrites it, so a rospy
// node answers with another frame_id and publishes no /cmd_vel). The bookkeeping only: the node waits.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tb3_sim2d {

class LockstepBarrier {
 public:
  explicit LockstepBarrier(const std::vector<std::string>& nodes);

  // `node` answered the step stamped `stamp_ns` after publishing `commands` velocity commands in all.
  void onAnswer(const std::string& node, int64_t stamp_ns, uint64_t commands);
  // A velocity command from `node` arrived.
  void onCommand(const std::string& node);

  // Every node answered the step stamped `stamp_ns` (or a later one) and its commands arrived.
  bool complete(int64_t stamp_ns) const;
  // The nodes that keep complete(stamp_ns) false.
  std::vector<std::string> missing(int64_t stamp_ns) const;
  // After a step that timed out: commands promised but never delivered (sent before this node's subscription
  // was connected, or dropped) are given up, so the count does not hold every later step too.
  void forgetLostCommands();
  const std::vector<std::string>& nodes() const { return nodes_; }

 private:
  struct Node {
    int64_t answered = -1;   // stamp of the latest answer, ns
    uint64_t promised = 0;   // commands sent before that answer
    uint64_t received = 0;   // commands arrived
  };
  bool done(const Node& n, int64_t stamp_ns) const { return n.answered >= stamp_ns && n.received >= n.promised; }

  std::vector<std::string> nodes_;
  std::map<std::string, Node> state_;
};

}  // namespace tb3_sim2d
