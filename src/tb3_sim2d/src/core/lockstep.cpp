#include "tb3_sim2d/lockstep.h"

#include <algorithm>

namespace tb3_sim2d {

LockstepBarrier::LockstepBarrier(const std::vector<std::string>& nodes) : nodes_(nodes) {
  for (const std::string& n : nodes_) state_[n];
}

void LockstepBarrier::onAnswer(const std::string& node, int64_t stamp_ns, uint64_t commands) {
  const auto it = state_.find(node);
  if (it == state_.end()) return;
  it->second.answered = std::max(it->second.answered, stamp_ns);
  it->second.promised = std::max(it->second.promised, commands);
}

void LockstepBarrier::onCommand(const std::string& node) {
  const auto it = state_.find(node);
  if (it != state_.end()) ++it->second.received;
}

bool LockstepBarrier::complete(int64_t stamp_ns) const {
  return std::all_of(state_.begin(), state_.end(), [&](const auto& s) { return done(s.second, stamp_ns); });
}

void LockstepBarrier::forgetLostCommands() {
  for (auto& s : state_) s.second.received = std::max(s.second.received, s.second.promised);
}

std::vector<std::string> LockstepBarrier::missing(int64_t stamp_ns) const {
  std::vector<std::string> out;
  for (const std::string& n : nodes_)
    if (!done(state_.at(n), stamp_ns)) out.push_back(n);
  return out;
}

}  // namespace tb3_sim2d
