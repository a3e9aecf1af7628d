# Our model of the seed's modified AWS RoboMaker bookstore (seed section 1.1.3, figure 1.3), drawn from
# the gmapping map of that store (../shared/maps/bookstore_gmapping.pgm) in the same frame, so maps built
# here line up with it. The floor spans about x -7.8..7.3, y -6.9..7.2 m around the origin.
# Units: metres and radians. Walls are `wall_thickness` wide, centred on the segment.
name: bookstore
# Free default start (the map builder and the demo start here): 0.6 m from the nearest shelf corner.
start: [0.0, 0.0, 0.0]
wall_thickness: 0.1

walls:
  # Outer walls, counter-clockwise from the top-left corner. The gmapping map is bent by a degree or two
  # (its walls are not quite parallel); the corners follow it so that both maps overlay.
  - {from: [-7.45, 7.27], to: [2.45, 7.19]}     # top
  - {from: [2.45, 7.19], to: [2.45, 6.45]}      # right of the round alcove, upper part
  - {from: [2.45, 6.45], to: [1.50, 6.45]}      # into the alcove (see the circle below)
  - {from: [1.50, 3.55], to: [2.45, 3.55]}
  - {from: [2.45, 3.55], to: [2.45, 2.19]}      # right of the round alcove, lower part
  - {from: [2.45, 2.19], to: [7.29, 2.17]}      # top of the right wing
  - {from: [7.29, 2.17], to: [7.18, -7.08]}     # right
  - {from: [7.18, -7.08], to: [-5.30, -6.76]}   # bottom
  - {from: [-5.30, -6.76], to: [-5.30, -6.53]}  # step of the bottom-left corner
  - {from: [-5.30, -6.53], to: [-7.90, -6.28]}
  - {from: [-7.90, -6.28], to: [-7.45, 7.27]}   # left

rectangles:
  # Long shelves (top half).
  - {center: [-2.30, 3.23], size: [3.50, 0.85]}
  - {center: [-2.40, 0.92], size: [3.53, 0.82], yaw: -0.033}
  - {center: [2.18, 0.82], size: [3.46, 0.88], yaw: -0.021}
  # Long shelf along the left wall.
  - {center: [-6.47, -3.69], size: [0.86, 3.52], yaw: -0.047}
  # Narrow displays.
  - {center: [-2.70, -1.35], size: [0.80, 1.50]}
  - {center: [1.23, -1.45], size: [0.75, 1.60]}
  - {center: [-2.87, -4.62], size: [0.80, 1.56], yaw: -0.035}
  - {center: [1.13, -4.77], size: [0.80, 1.57], yaw: -0.035}
  # Square displays.
  - {center: [-4.62, -1.08], size: [0.95, 0.95]}
  - {center: [2.73, -1.36], size: [0.92, 0.96], yaw: -0.059}
  - {center: [-4.88, -4.52], size: [0.95, 0.95]}
  - {center: [2.68, -4.80], size: [0.95, 0.90]}
  - {center: [5.45, -5.42], size: [0.80, 0.85]}

circles:
  # The circular obstacle the seed added near the centre.
  - {center: [-0.95, -3.03], radius: 0.50}
  # The round alcove in the top wall (outside the store: solid).
  - {center: [1.51, 5.00], radius: 1.51}
  # Half-round pillar on the bottom wall.
  - {center: [-4.38, -6.78], radius: 0.40}
  # Three posts between the right-hand table groups.
  - {center: [5.45, -0.95], radius: 0.08}
  - {center: [5.40, -2.55], radius: 0.08}
  - {center: [5.40, -4.12], radius: 0.08}
  # Table groups: tables and chairs stand on legs, so the laser (and the robot) meets only the legs,
  # three per table. Left block: two columns of four tables.
  - {center: [-6.22, 5.20], radius: 0.03}
  - {center: [-5.85, 5.15], radius: 0.03}
  - {center: [-6.09, 4.86], radius: 0.03}
  - {center: [-4.74, 5.18], radius: 0.03}
  - {center: [-4.39, 5.12], radius: 0.03}
  - {center: [-4.60, 4.83], radius: 0.03}
  - {center: [-6.22, 3.50], radius: 0.03}
  - {center: [-5.85, 3.45], radius: 0.03}
  - {center: [-6.07, 3.18], radius: 0.03}
  - {center: [-4.76, 3.44], radius: 0.03}
  - {center: [-4.39, 3.41], radius: 0.03}
  - {center: [-4.62, 3.15], radius: 0.03}
  - {center: [-6.30, 2.04], radius: 0.03}
  - {center: [-5.92, 1.98], radius: 0.03}
  - {center: [-6.18, 1.78], radius: 0.03}
  - {center: [-4.76, 2.03], radius: 0.03}
  - {center: [-4.40, 1.98], radius: 0.03}
  - {center: [-4.61, 1.71], radius: 0.03}
  - {center: [-6.35, 0.55], radius: 0.03}
  - {center: [-5.99, 0.51], radius: 0.03}
  - {center: [-6.22, 0.23], radius: 0.03}
  - {center: [-4.86, 0.51], radius: 0.03}
  - {center: [-4.47, 0.45], radius: 0.03}
  - {center: [-4.72, 0.15], radius: 0.03}
  # Right block: two columns of four tables.
  - {center: [4.28, -0.20], radius: 0.03}
  - {center: [4.64, -0.24], radius: 0.03}
  - {center: [4.40, -0.53], radius: 0.03}
  - {center: [6.25, -0.22], radius: 0.03}
  - {center: [6.62, -0.25], radius: 0.03}
  - {center: [6.41, -0.54], radius: 0.03}
  - {center: [4.25, -1.60], radius: 0.03}
  - {center: [4.64, -1.64], radius: 0.03}
  - {center: [4.40, -1.95], radius: 0.03}
  - {center: [6.25, -1.62], radius: 0.03}
  - {center: [6.61, -1.66], radius: 0.03}
  - {center: [6.39, -1.96], radius: 0.03}
  - {center: [4.23, -3.20], radius: 0.03}
  - {center: [4.60, -3.25], radius: 0.03}
  - {center: [4.39, -3.54], radius: 0.03}
  - {center: [6.23, -3.25], radius: 0.03}
  - {center: [6.57, -3.30], radius: 0.03}
  - {center: [6.38, -3.57], radius: 0.03}
  - {center: [4.20, -4.65], radius: 0.03}
  - {center: [4.58, -4.70], radius: 0.03}
  - {center: [4.36, -4.99], radius: 0.03}
  - {center: [6.20, -4.68], radius: 0.03}
  - {center: [6.54, -4.71], radius: 0.03}
  - {center: [6.32, -5.00], radius: 0.03}
