# Mapping route through test/data/mapping_room.yaml from its start (-1.4, -0.9): once round the box and
# the pillar.
waypoints:
  - [1.6, -1.0]
  - [1.6, 1.05]
  - [-1.5, 1.1]
  - [-1.5, -0.9]
  - [-0.5, -0.9]
