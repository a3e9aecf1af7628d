# A 6 m x 6 m room with nothing inside: the walls' inner faces at x, y = +-3 m.
name: empty_room
start: [0.0, 0.0, 0.0]
wall_thickness: 0.1
walls:
  - {from: [-3.05, -3.05], to: [3.05, -3.05]}
  - {from: [3.05, -3.05], to: [3.05, 3.05]}
  - {from: [3.05, 3.05], to: [-3.05, 3.05]}
  - {from: [-3.05, 3.05], to: [-3.05, -3.05]}
