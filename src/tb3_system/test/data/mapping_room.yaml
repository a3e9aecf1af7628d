# A small world (tb3_sim2d format) for the mapping rostests: a 4 m x 3 m room (inner faces at x -2..2,
# y -1.5..1.5) with a box, a pillar and a table leg.
name: mapping_room
start: [-1.4, -0.9, 0.0]
wall_thickness: 0.1
walls:
  - {from: [-2.05, -1.55], to: [2.05, -1.55]}
  - {from: [2.05, -1.55], to: [2.05, 1.55]}
  - {from: [2.05, 1.55], to: [-2.05, 1.55]}
  - {from: [-2.05, 1.55], to: [-2.05, -1.55]}
rectangles:
  - {center: [0.3, 0.35], size: [0.8, 0.5], yaw: 0.3}
circles:
  - {center: [-0.9, 0.6], radius: 0.2}
  - {center: [1.2, -0.6], radius: 0.03}
