# Parameters of the localizer node (private namespace): tb3_fsr::LocalizerParams and the node's frames.
# ~initial_pose [x, y, yaw] (map frame) comes from the launch file; without it the node waits for /initialpose.
map_frame: map
odom_frame: odom
base_frame: base_footprint
transform_tolerance: 0.1  # s, map -> odom is stamped this far past each /odom it goes out with (amcl's value)
max_beams: 360            # returns matched per scan (evenly thinned); the LDS-01 has 360

field:                    # signed distance field of the static map
  occupied_threshold: 50  # cells >= this (0..100) are obstacles
  unknown_is_obstacle: true  # the surface is the edge of the known free space (where the laser stopped)
  surface_depth: 0.5      # surface inside its cells, fraction of a cell: 0.5 for maps built from scans
  max_distance: 1.0       # m, distances are clamped here
matcher:                  # Levenberg-Marquardt scan-to-map optimiser
  max_iterations: 20
  sigma: 0.03             # m, a return's spread about the surface: LDS-01 noise plus the map's 5 cm cells
  robust_scale: 0.05      # m, Cauchy kernel
  inlier_distance: 0.05   # m, returns this close to a surface count as matched
  heading_length: 1.0     # m per rad when comparing the constraint on heading with that on position
  tolerance: 1.0e-5       # m and rad: a smaller step ends the iterations
odometry:                 # prediction noise (amcl's differential model; a real Burger's wheels are worse
  alpha1: 0.04            # than the simulator's config/noise.yaml, whose values these double)
  alpha2: 0.02
  alpha3: 0.04
  alpha4: 0.01
min_stddev_xy: 0.002      # m, added per scan: the map's own error keeps the estimate open to new scans
min_stddev_yaw: 0.002     # rad
initial_stddev_xy: 0.3    # m, uncertainty of an initial pose
initial_stddev_yaw: 0.2   # rad
min_returns: 30           # fewer usable returns: odometry only (DEGRADED)
min_quality: 0.5          # fraction of returns on the map below which a match is rejected
min_constraint: 15.0      # returns' worth in the weakest direction below which the state is DEGRADED
lost_timeout: 2.0         # s without an accepted match -> LOST
search:                   # correlative search after an initial pose and while LOST
  linear: 0.5             # m, half-width of the window in x and y
  angular: 0.35           # rad, half-width in heading (20 degrees)
  step: 0.05              # m, translation step (the map's cell if coarser); cost goes with 1/step^3
  points: 90              # returns scored per candidate
  truncation: 0.1         # m, a return farther from a surface scores nothing
