# The empty room with a box 0.5 m in front of the start pose (0, 0, 0): its face at x = 0.5.
name: box_ahead
base: ../../../tb3_sim2d/worlds/empty_room.yaml
rectangles:
  - {center: [0.6, 0.0], size: [0.2, 0.4]}
