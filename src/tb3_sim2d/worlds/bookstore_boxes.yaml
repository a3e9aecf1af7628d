# The bookstore with three boxes that its map (maps/bookstore.yaml) does not have, on routes that many plans
# take: in the gap between the two middle shelves, between the round obstacle and the lower displays, and
# on the way to the bottom-right corner. Each leaves a way round it.
name: bookstore_boxes
base: bookstore.yaml

rectangles:
  - {center: [0.10, 1.00], size: [0.40, 0.40]}              # the gap between the middle shelves
  - {center: [0.40, -2.80], size: [0.40, 0.40], yaw: 0.3}   # between the round obstacle and the displays
  - {center: [4.60, -5.80], size: [0.40, 0.40]}             # towards the bottom-right corner
