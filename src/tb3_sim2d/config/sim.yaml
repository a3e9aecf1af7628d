# Parameters of the sim2d node (private namespace). The Burger's velocity and acceleration limits and radius
# come from tb3_fsr/config/burger.yaml (loaded by launch/sim2d.launch under robot/); the world and start pose
# are launch arguments.
step: 0.01               # s, integration step: /odom, tf and /clock at 100 Hz
real_time_factor: 1.0    # simulated seconds per wall second (needs use_sim_time); 0: as fast as possible
lockstep_nodes: []       # nodes every step waits for (their /sim/lockstep_ack), at any real_time_factor: the
                         # controller then computes each command from the step before, however loaded the CPU
lockstep_timeout: 0.1    # wall s a step waits for their answers, then a warning and the next step
cmd_vel_timeout: 0.5     # s without /cmd_vel -> stop, like the real base's watchdog
contact_margin: 0.001    # m: /collision is true while the footprint is this close to an obstacle
mover_release: 0.01      # m: a mover's contact lasts until it is this far (it follows a robot that gives way)
publish_map_odom: true   # false when a localiser or scan matcher publishes map -> odom
teleport_on_initialpose: true  # false while a localizer runs: /initialpose is its estimate, not a teleport
marker_rate: 10.0        # Hz, footprint marker for RViz

map_frame: map
odom_frame: odom
base_frame: base_footprint
base_link_frame: base_link
laser_frame: base_scan
base_link_height: 0.010  # m, base_link above base_footprint (TurtleBot3 Burger URDF)

laser:                   # LDS-01
  beams: 360
  range_min: 0.12        # m
  range_max: 3.5         # m
  rate: 5.0              # Hz
  noise_stddev: 0.0      # m, Gaussian range noise; the LDS-01 is about 0.01 (config/noise.yaml)
  seed: 1
  x: -0.032              # m, base_scan in base_link (Burger URDF)
  y: 0.0
  z: 0.172

odom_noise:              # exact odometry unless enabled (defaults for noisy runs: config/noise.yaml)
  enabled: false
  seed: 1

movers:                  # the world file's movers (people, trolleys): they walk their routes and stop at the robot
  seed: 1
  random_phase: false    # true: each starts at a seeded random point of its route (launch: random_movers:=true)
