# worlds/doorway.yaml with its door closed by a box (0.2 x 1.1 m, standing in the doorway) that
# maps/doorway.yaml does not have: a goal in the other room cannot be reached.
name: doorway_blocked
base: doorway.yaml

rectangles:
  - {center: [0.0, 0.0], size: [0.2, 1.1]}
