# The bookstore with four people walking across its main aisles, back and forth (they do not avoid the
# robot; they stop where they would run into it). The map (maps/bookstore.yaml) has none of them.
name: bookstore_movers
base: bookstore.yaml

movers:
  # Up and down the gap between the middle shelves, across the aisles above and below them.
  - {radius: 0.25, speed: 0.5, route: [[-0.05, 4.00], [-0.05, -0.40]], loop: false}
  # Along the aisle between the two long shelves on the left.
  - {radius: 0.25, speed: 0.6, route: [[-3.90, 2.10], [-0.90, 2.10]], loop: false, start_delay: 3.0}
  # Across the lower store, between the round obstacle and the displays.
  - {radius: 0.20, speed: 0.4, route: [[-1.70, -2.00], [3.40, -3.10]], loop: false}
  # Up and down the aisle between the right-hand displays and the tables.
  - {radius: 0.25, speed: 0.5, route: [[3.70, 0.00], [3.70, -6.00]], loop: false, start_delay: 5.0}
