# Parameters of the mapper node (private namespace): see scripts/mapper.
resolution: 0.05          # m per cell
grow_margin: 2.0          # m of unknown cells added around the area a scan reaches when the grid grows
max_range: 3.5            # m, the sensor model's range (LDS-01): beams count up to this whatever /scan's range_max
max_extent: 50.0          # m, widest and highest the grid grows; a scan beyond is rejected with a warning
publish_period: 0.5       # s (wall clock) between /map updates
tf_timeout: 0.5           # s to wait for the sensor pose of a scan
transform_tolerance: 0.3  # s, map -> odom is dated this far ahead (a scan period and a bit)
map_frame: map
odom_frame: odom
base_frame: base_footprint

# Inverse sensor model, as probabilities: a return hits, a beam passing through misses. Clamping keeps
# cells able to change. A cell is occupied above occupied_thresh, free below free_thresh (the saved YAML's
# thresholds, so the saved image reads back as the grid classified it).
p_hit: 0.7
p_miss: 0.4
p_min: 0.12
p_max: 0.97
occupied_thresh: 0.65
free_thresh: 0.196

# Scan matching (with ~scan_matching true): point-to-line ICP against the map's surface.
matcher:
  max_iterations: 15
  sigma: 0.02             # m, spread of the returns about the surface
  max_distance: 0.2       # m, returns farther from the map are new space, left out
  min_inliers: 60
  min_inlier_ratio: 0.5
  min_map_points: 150     # surface points near the robot before matching starts (odometry alone until then)
  normal_neighbours: 6
  normal_radius: 0.2      # m
  max_flatness: 0.3
  prior_xy: 0.02          # m, odometry's standard deviation over one scan (0.2 s), generously
  prior_yaw: 0.02         # rad
  max_correction_xy: 0.3  # m
  max_correction_yaw: 0.3  # rad
  convergence: 0.0001
