# Parameters of the planner node (loaded into its private namespace by launch/planner.launch).
planner: birrt                 # birrt | ompl_rrtconnect | ompl_rrtstar | ompl_prmstar
global_frame: map
robot_frame: base_footprint    # where the robot is at each scan (the obstacle layer's footprint clearing)
tf_timeout: 0.5                # s to wait for a transform of a request pose given in another frame

# Costmap
inflation_radius: 0.20         # m: Burger radius 0.105 + grid discretisation + tracking margin
footprint_radius: 0.105        # m: a start inside the inflation whose footprint is free is accepted
allow_unknown: false           # unknown cells block (a goal there is GOAL_OCCUPIED)

# BiRRT (seed sections 2.2 and 4)
tree_size: 50                  # nodes per tree before the connection phase
step: 0.8                      # m, edge length while growing
max_connect_edge: 0.8          # m, longest edge of the greedy connection
connections: 8                 # 1 = the seed's single connection; K = multiple connections before the improvement rounds
balance: true                  # the smaller tree explores (false = the seed's alternation)
local_share: 0.5               # share of the exploring tree's samples drawn around it (0 = the seed's uniform samples)
local_margin: 2.0              # m, around the tree's bounding box
roadmap_link_radius: 1.6       # m, also join tree nodes this close before A* (0 = the seed's roadmap)
roadmap_link_neighbours: 24    # the link radius shrinks where more nodes than this would lie within it (0 = never)
improve_rounds: 8              # informed densification rounds after the first K connections (0 = the seed's pipeline)
improve_tolerance: 0.03        # a round shortening the path by less than this share ends them
improve_density: 2.0           # samples per m2 of the ellipse of shorter paths, per round
improve_dense_samples: 1000    # a round's samples beyond this many at half the density (0: never): large maps
shortcut: true                 # collision-checked shortcutting of the A* route
shortcut_spacing: 0.1          # m, resampling of the route before it is pulled tight
seed: 1                        # random seed: the same seed gives the same path

time_budget: 1.0               # s per request (TIMEOUT beyond it; only a safety cap for the improvement rounds)
anytime_budget: 0.25           # s, fixed planning time of ompl_rrtstar / ompl_prmstar
ompl_range: 0.8                # m, OMPL tree step

# Obstacle layer: marks from /scan on top of the static map (the combined costmap the planner plans on)
obstacles:
  enabled: true                # false: the static map alone (no /scan needed)
  obstacle_range: 3.0          # m: returns up to this far mark an obstacle
  raytrace_range: 3.5          # m: beams clear the cells they cross up to their return or this far
  persistence: 30.0            # s: a still obstacle's mark not seen again for this long is forgotten
  moving_persistence: 1.0      # s: the same for a moving obstacle's marks (its wake clears)
  moving_window: 1.0           # s: a return on a cell seen free this recently is a moving obstacle
  moving_clearance: 0.15       # m: cells within this of a return are not seen free (range noise, pose error)
  moving_evidence: 3           # returns on cells seen free that make a blob of marks a moving obstacle
  static_margin: 0.15          # m: returns this close to a mapped obstacle are that obstacle (pose, map error)
  footprint_clearing: 0.13     # m: marks this close to the robot are cleared at every scan (costmap_2d's footprint
                               # clearing): something against the robot must not make its start occupied
  tf_wait: 0.5                 # s a scan waits for its map -> laser transform, then it is dropped
