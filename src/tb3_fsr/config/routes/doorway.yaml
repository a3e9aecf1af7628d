# Mapping route through tb3_sim2d/worlds/doorway.yaml (map frame, metres), from the world's start (-2, 0): round
# the left room, through the door, round the right room and back through the door. Every leg keeps the
# Burger's footprint at least 0.15 m from the walls and tables.
waypoints:
  - [-3.0, -1.2]
  - [-3.4, 0.5]
  - [-1.8, 0.6]     # below the table
  - [-1.0, 0.0]
  - [1.0, 0.0]      # through the door
  - [2.0, 1.2]
  - [3.4, -0.3]
  - [3.4, -1.75]    # right of the table, then below it
  - [1.8, -1.75]
  - [1.0, 0.0]
  - [-1.0, 0.0]     # back through the door
  - [-1.8, -1.5]
  - [-3.2, -1.5]
