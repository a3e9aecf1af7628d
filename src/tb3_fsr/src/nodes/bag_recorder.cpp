// bag_recorder: records topics into a bag without losing messages, for the missions' analysis.
//   rosrun tb3_fsr bag_recorder -O NAME.bag [--split --size=MB [--max-splits=N]] TOPIC...
// The options are those of `rosbag record`, which this replaces in the launch files: rosbag record subscribes
// with a fixed queue of 100 messages, and while it stalls under load a simulator in lockstep runs hundreds of
// steps (one of two rate-0 missions lost 2696 of 6870 ground-truth messages, which hid every acceleration).
// Here every subscription queue is unbounded (the publishers' queues bound a stall); messages are written with
// their receipt time and connection header (latched topics stay latched on replay), to NAME.bag.active,
// renamed NAME.bag when closed. With --split a new file NAME_<k>.bag starts when the current one reaches
// --size MB, and only the newest --max-splits files are kept. On simulated time it answers every /clock on
// /sim/lockstep_ack once it has written what arrived before: listed in the simulator's ~lockstep_nodes it keeps
// a simulation at any speed from running ahead of the bag (tb3_sim2d/lockstep.h).
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Header.h>
#include <topic_tools/shape_shifter.h>

#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr char kLog[] = "bag_recorder";

struct Options {
  std::string name;                 // NAME.bag
  bool split = false;
  uint64_t size_bytes = 0;          // 0: no limit
  std::size_t max_splits = 0;       // 0: keep every split
  std::vector<std::string> topics;
};

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

uint64_t positiveNumber(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  unsigned long long value = 0;
  try {
    value = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value == 0) throw std::invalid_argument(option + " needs a positive integer, got '" + text + "'");
  return value;
}

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-O" || a == "--output-name") {
      if (++i == args.size()) throw std::invalid_argument(a + " needs a file name");
      o.name = args[i];
    } else if (a == "--split") {
      o.split = true;
    } else if (startsWith(a, "--size=")) {
      o.size_bytes = positiveNumber("--size", a.substr(7)) * 1024 * 1024;
    } else if (startsWith(a, "--max-splits=")) {
      o.max_splits = positiveNumber("--max-splits", a.substr(13));
    } else if (startsWith(a, "-")) {
      throw std::invalid_argument("unknown option " + a);
    } else {
      o.topics.push_back(a);
    }
  }
  if (o.name.empty()) throw std::invalid_argument("-O NAME.bag is required");
  if (o.topics.empty()) throw std::invalid_argument("no topic to record");
  if (o.split && o.size_bytes == 0) throw std::invalid_argument("--split needs --size=MB");
  if (!o.split && (o.size_bytes > 0 || o.max_splits > 0))
    throw std::invalid_argument("--size and --max-splits need --split");
  if (o.name.size() < 4 || o.name.compare(o.name.size() - 4, 4, ".bag") != 0) o.name += ".bag";
  return o;
}

class Recorder {
 public:
  explicit Recorder(const Options& options) : options_(options) {
    open();
    ros::NodeHandle nh;
    using Event = const ros::MessageEvent<const topic_tools::ShapeShifter>&;
    for (const std::string& topic : options_.topics) {
      ros::SubscribeOptions ops;
      ops.topic = topic;
      ops.queue_size = 0;  // unbounded: nothing is dropped while this node catches up
      ops.md5sum = ros::message_traits::md5sum<topic_tools::ShapeShifter>();
      ops.datatype = ros::message_traits::datatype<topic_tools::ShapeShifter>();
      ops.helper = boost::make_shared<ros::SubscriptionCallbackHelperT<Event>>(
          [this, topic](Event e) { write(topic, e); });
      ops.transport_hints = ros::TransportHints().tcpNoDelay();
      subscribers_.push_back(nh.subscribe(ops));
    }
    ack_pub_ = nh.advertise<std_msgs::Header>("sim/lockstep_ack", 100);
    clock_sub_ = nh.subscribe("/clock", 0, &Recorder::onClock, this, ros::TransportHints().tcpNoDelay());
    ROS_INFO_NAMED(kLog, "%zu topics to %s%s", options_.topics.size(), path().c_str(),
             options_.split ? " (split)" : "");
  }

  ~Recorder() { close(); }

 private:
  std::string path() const {
    if (!options_.split) return options_.name;
    return options_.name.substr(0, options_.name.size() - 4) + "_" + std::to_string(index_) + ".bag";
  }

  void open() {
    bag_ = std::make_unique<rosbag::Bag>();
    bag_->open(path() + ".active", rosbag::bagmode::Write);
  }

  void close() {
    if (!bag_) return;
    bag_->close();
    bag_.reset();
    if (std::rename((path() + ".active").c_str(), path().c_str()) != 0)
      ROS_ERROR_NAMED(kLog, "cannot rename %s.active", path().c_str());
    kept_.push_back(path());
  }

  void onClock(const rosgraph_msgs::Clock& clock) {
    // Callbacks run in arrival order: what the simulator published before this step is written.
    std_msgs::Header answer;
    answer.stamp = clock.clock;
    ack_pub_.publish(answer);
  }

  void write(const std::string& topic, const ros::MessageEvent<const topic_tools::ShapeShifter>& event) {
    bag_->write(topic, event);
    if (!options_.split || bag_->getSize() < options_.size_bytes) return;
    close();
    while (options_.max_splits > 0 && kept_.size() >= options_.max_splits) {
      std::remove(kept_.front().c_str());
      kept_.pop_front();
    }
    ++index_;
    open();
  }

  Options options_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::size_t index_ = 0;
  std::deque<std::string> kept_;  // closed split files, oldest first
  std::vector<ros::Subscriber> subscribers_;
  ros::Subscriber clock_sub_;
  ros::Publisher ack_pub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bag_recorder");
  std::vector<std::string> args;
  ros::removeROSArgs(argc, argv, args);
  args.erase(args.begin());
  try {
    const Options options = parse(args);
    ros::NodeHandle nh;
    ros::Time::waitForValid();  // simulated time: a bag takes no message stamped before the first /clock
    Recorder recorder(options);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED(kLog, "%s", e.what());
    return 1;
  }
  return 0;
}
