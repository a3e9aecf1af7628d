// bench_sim [--out DIR] [--seconds S]: real-time factor of the simulator.
//  1. core on the bookstore world and on a generated 100 m x 100 m bitmap world (100 Hz steps, the laser
//     at 5 Hz, a wandering robot driven by its own scans, collision checks every step);
//  2. the sim2d node as fast as it can go (real_time_factor 0) with every topic published to a subscriber
//     in this process (a private rosmaster on a free port).
// Targets: core >= 1000x, node >= 20x. Figures on stdout, a CSV in DIR.
#include <netinet/in.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <signal.h>
#include <std_msgs/Bool.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tb3_sim2d/bitmap_world.h"
#include "tb3_sim2d/simulator.h"
#include "tb3_sim2d/world_file.h"

using namespace tb3_sim2d;
using WallClock = std::chrono::steady_clock;

namespace {

struct Result {
  std::string name;
  double sim_seconds;
  double wall_seconds;
  double cpu_seconds = 0.0;  // this thread's CPU time (core runs): robust to other load on the machine
  double factor() const { return sim_seconds / wall_seconds; }
};

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// A 100 m x 100 m grid at 0.05 m: a border wall and seeded random boxes and discs, the centre kept free.
tb3_fsr::OccupancyGrid largeGrid(uint32_t seed) {
  const int n = 2000;
  tb3_fsr::OccupancyGrid g(n, n, 0.05, {-50.0, -50.0, 0.0}, tb3_fsr::OccupancyGrid::kFree);
  auto set = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < n && y < n) g.at({x, y}) = tb3_fsr::OccupancyGrid::kOccupied;
  };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 4; ++k) set(i, k), set(i, n - 1 - k), set(k, i), set(n - 1 - k, i);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pos(0, n - 1), size(6, 40);
  for (int k = 0; k < 1500; ++k) {
    const int cx = pos(rng), cy = pos(rng), w = size(rng), h = size(rng);
    if (std::abs(cx - n / 2) < 60 && std::abs(cy - n / 2) < 60) continue;
    const bool disc = k % 2;
    for (int y = cy - h / 2; y <= cy + h / 2; ++y)
      for (int x = cx - w / 2; x <= cx + w / 2; ++x)
        if (!disc || std::hypot(x - cx, y - cy) <= w / 2.0) set(x, y);
  }
  return g;
}

// Steps the simulator for sim_seconds with a wandering robot: ahead while the front is clear, turning
// away otherwise; a few percent of the time it drives into things (contact checks on every step).
Result runCore(const std::string& name, std::shared_ptr<const World> world, double sim_seconds) {
  Simulator sim(world, {}, {0.0, 0.0, 0.0});
  const auto steps = static_cast<uint64_t>(std::llround(sim_seconds / sim.config().step));
  Twist2D cmd{0.22, 0.0};
  const double cpu0 = threadCpuSeconds();
  const auto t0 = WallClock::now();
  for (uint64_t i = 0; i < steps; ++i) {
    sim.setCommand(cmd);
    if (sim.step()) {
      const auto ranges = sim.scan();
      float front = INFINITY;
      for (int k = -30; k <= 30; ++k) front = std::min(front, std::abs(ranges[(k + 360) % 360]));
      cmd = front < 0.45f ? Twist2D{0.0, 2.0} : Twist2D{0.22, 0.3 * std::sin(0.05 * sim.time())};
    }
  }
  const double wall = std::chrono::duration<double>(WallClock::now() - t0).count();
  return {name, sim_seconds, wall, threadCpuSeconds() - cpu0};
}

int freePort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  socklen_t len = sizeof(addr);
  getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len);
  const int port = ntohs(addr.sin_port);
  close(s);
  return port;
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::perror(("bench_sim: cannot run " + args[0]).c_str());
    _exit(127);
  }
  return pid;
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGINT);
  for (int i = 0; i < 50; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

std::string folderOfExe() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  const std::string path(buf, n);
  return path.substr(0, path.find_last_of('/'));
}

struct NodeRun {
  double requested = 0.0;  // real-time factor asked for (0: as fast as possible)
  Result result;
  double odom_fraction = 0.0;  // /odom messages received per step simulated
  double scan_fraction = 0.0;  // /scan messages received per scan due
};

// The node with a subscriber on every topic, at each requested real-time factor for `wall_seconds`.
// A private rosmaster on a free port; the node is a child process.
bool runNode(const std::string& world, const std::vector<double>& factors, double wall_seconds,
             std::vector<NodeRun>& runs) {
  const int port = freePort();
  const std::string uri = "http://127.0.0.1:" + std::to_string(port) + "/";
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  const pid_t master = spawn({"rosmaster", "--core", "-p", std::to_string(port)});
  int argc = 1;
  char name[] = "bench_sim";
  char* argv[] = {name, nullptr};
  ros::init(argc, argv, "bench_sim", ros::init_options::NoSigintHandler);
  for (int i = 0; i < 100 && !ros::master::check(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!ros::master::check()) {
    std::fprintf(stderr, "bench_sim: rosmaster did not start\n");
    stop(master);
    return false;
  }
  ros::param::set("/use_sim_time", true);
  bool ok = true;
  {
    ros::NodeHandle nh;
    std::atomic<long> odom{0}, truth{0}, scans{0}, tfs{0}, collisions{0};
    std::atomic<double> sim_now{0.0};
    const auto hints = ros::TransportHints().tcpNoDelay();
    std::vector<ros::Subscriber> subs;
    // Typed subscribers: every message is deserialised, as a real consumer would.
    auto counter = [&](auto* type, const std::string& topic, std::atomic<long>& c) {
      using Msg = std::remove_pointer_t<decltype(type)>;
      subs.push_back(nh.subscribe<Msg>(topic, 10000, [&c](const typename Msg::ConstPtr&) { ++c; },
                                       ros::VoidConstPtr(), hints));
    };
    counter(static_cast<nav_msgs::Odometry*>(nullptr), "odom", odom);
    counter(static_cast<nav_msgs::Odometry*>(nullptr), "base_pose_ground_truth", truth);
    counter(static_cast<sensor_msgs::LaserScan*>(nullptr), "scan", scans);
    counter(static_cast<tf2_msgs::TFMessage*>(nullptr), "tf", tfs);
    counter(static_cast<std_msgs::Bool*>(nullptr), "collision", collisions);
    subs.push_back(nh.subscribe<rosgraph_msgs::Clock>(
        "/clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr& m) { sim_now = m->clock.toSec(); }, ros::VoidConstPtr(),
        hints));
    ros::AsyncSpinner spinner(1);
    spinner.start();
    for (double factor : factors) {
      odom = scans = 0;
      const pid_t node = spawn({folderOfExe() + "/sim2d", "__name:=sim2d", "_world:=" + world,
                                "_real_time_factor:=" + std::to_string(factor), "_laser/noise_stddev:=0.01",
                                "_odom_noise/enabled:=true", "_odom_noise/alpha3:=0.02"});
      // Wait until the topics flow, then measure.
      const auto deadline = WallClock::now() + std::chrono::seconds(20);
      while ((odom == 0 || scans == 0) && WallClock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (odom == 0 || scans == 0) {
        std::fprintf(stderr, "bench_sim: the node published nothing within 20 s\n");
        stop(node);
        ok = false;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      const double sim0 = sim_now;
      const long odom0 = odom, scans0 = scans;
      const auto t0 = WallClock::now();
      std::this_thread::sleep_for(std::chrono::duration<double>(wall_seconds));
      const double sim1 = sim_now;
      const long odom1 = odom, scans1 = scans;
      const double wall = std::chrono::duration<double>(WallClock::now() - t0).count();
      stop(node);
      NodeRun run;
      run.requested = factor;
      run.result = {factor > 0 ? "node x" + std::to_string(static_cast<int>(factor)) + " (all topics)"
                               : "node, fastest (all topics)",
                    sim1 - sim0, wall};
      run.odom_fraction = (odom1 - odom0) / ((sim1 - sim0) * 100.0);
      run.scan_fraction = (scans1 - scans0) / ((sim1 - sim0) * 5.0);
      runs.push_back(run);
    }
    spinner.stop();
  }
  ros::shutdown();
  stop(master);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  double seconds = 600.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--seconds" && i + 1 < argc) seconds = std::stod(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_sim [--out DIR] [--seconds SIMULATED_SECONDS]\n");
      return 2;
    }
  }
  const std::string bookstore = std::string(TB3_SIM2D_WORLDS_DIR) + "/bookstore.yaml";
  std::vector<Result> results;
  try {
    results.push_back(runCore("core, bookstore (primitives)", loadWorld(bookstore).world, seconds));
    const auto t0 = WallClock::now();
    auto large = std::make_shared<BitmapWorld>(largeGrid(42));
    const double build = std::chrono::duration<double>(WallClock::now() - t0).count();
    std::printf("generated 100 m x 100 m bitmap world (2000 x 2000 cells) in %.2f s\n", build);
    results.push_back(runCore("core, 100 m x 100 m bitmap", large, seconds));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 1;
  }
  std::vector<NodeRun> node_runs;
  const bool node_ok = runNode(bookstore, {20.0, 50.0, 100.0, 0.0}, 3.0, node_runs);

  std::printf("%-32s %12s %10s %14s\n", "case", "simulated s", "wall s", "real-time x");
  for (const auto& r : results)
    std::printf("%-32s %12.1f %10.3f %14.0f   (per CPU second %.0fx; target >= 1000x: %s)\n", r.name.c_str(),
                r.sim_seconds, r.wall_seconds, r.factor(), r.sim_seconds / r.cpu_seconds,
                r.factor() >= 1000 ? "met" : "NOT met");
  // A factor is sustained when the node reaches it and the subscriber gets (nearly) every message.
  double sustained = 0.0;
  for (const auto& n : node_runs) {
    const bool keeps_up = n.odom_fraction >= 0.99 && n.scan_fraction >= 0.99 &&
                          (n.requested == 0.0 || n.result.factor() >= 0.95 * n.requested);
    // A paced run that keeps up counts at the factor asked for; the fastest run at what it reached.
    if (keeps_up) sustained = std::max(sustained, n.requested > 0.0 ? n.requested : n.result.factor());
    std::printf("%-32s %12.1f %10.3f %14.0f   (/odom received %.1f %%, /scan %.1f %%)\n", n.result.name.c_str(),
                n.result.sim_seconds, n.result.wall_seconds, n.result.factor(), 100.0 * n.odom_fraction,
                100.0 * n.scan_fraction);
    results.push_back(n.result);
  }
  if (node_ok)
    std::printf("node: highest factor sustained with every topic delivered: %.0fx (target >= 20x: %s)\n", sustained,
                sustained >= 20 ? "met" : "NOT met");
  if (!out_dir.empty()) {
    std::ofstream csv(out_dir + "/bench_sim.csv");
    csv << "case,simulated_s,wall_s,cpu_s,real_time_factor\n";
    for (const auto& r : results)
      csv << '"' << r.name << "\"," << r.sim_seconds << ',' << r.wall_seconds << ',' << r.cpu_seconds << ','
          << r.factor() << '\n';
    std::printf("wrote %s/bench_sim.csv\n", out_dir.c_str());
  }
  return node_ok ? 0 : 1;
}
