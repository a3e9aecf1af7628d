# Mapping route through tb3_sim2d/worlds/bookstore.yaml (map frame, metres), from the world's start (0, 0):
# the upper aisles and the table block first, then the right wing, then the lower store in north-south
# passes, ending in the gap behind the long shelf. Every leg keeps the Burger's footprint at least 0.15 m
# from the obstacles.
waypoints:
  - [-0.1, 2.1]     # up through the gap between the middle shelves
  - [-3.6, 2.15]    # west along the aisle between the long shelves
  - [-4.5, 2.6]     # out between the table legs
  - [-5.3, 2.7]
  - [-5.3, 6.3]     # north between the two columns of tables
  - [-7.0, 6.5]     # top-left corner
  - [-7.0, -0.6]    # down the left wall, past the tables
  - [-5.5, -0.2]
  - [-5.3, 2.7]     # back up between the table columns
  - [-5.3, 4.15]
  - [-3.9, 4.4]     # east between the table rows, above the top shelf
  - [-0.4, 6.3]     # east along the top wall
  - [1.2, 6.85]     # into the pocket above the round alcove
  - [-0.4, 6.3]
  - [-0.3, 4.4]     # down past the top shelf's end
  - [1.0, 2.75]     # below the round alcove
  - [1.2, 1.75]     # aisle above the right-hand shelf
  - [4.6, 1.75]
  - [4.4, 0.8]      # past the shelf's right end
  - [6.6, 1.2]      # top of the right wing
  - [5.85, 0.3]
  - [5.85, -4.6]    # south between the posts and the right-hand tables
  - [5.0, -4.6]
  - [5.0, 0.12]     # north between the left-hand tables and the posts
  - [3.7, 0.12]     # west between the shelf and the first table
  - [3.7, -6.1]     # south between the displays and the tables
  - [6.4, -6.4]     # bottom-right corner
  - [3.7, -6.1]
  - [0.15, -6.0]    # west along the bottom wall
  - [0.15, -0.2]    # north past the circular obstacle
  - [-1.9, -0.2]
  - [-1.9, -6.0]    # south between the circle and the narrow displays
  - [-3.7, -6.0]
  - [-3.7, -0.2]    # north between the displays and the squares
  - [-5.6, -0.2]
  - [-5.6, -1.5]
  - [-5.7, -5.9]    # south between the long shelf and the squares
  - [-7.3, -5.95]
  - [-7.42, -5.0]   # north up the gap between the left wall and the long shelf
  - [-7.3, -1.5]
