# worlds/doorway.yaml with a person walking round the right room after a delay: up at x = 1.5, across the top,
# down at x = 3.5 and back along the bottom, so that it crosses the way of a robot coming through the door
# from the left room (to x = 2.5) once.
name: doorway_mover
base: ../../../tb3_sim2d/worlds/doorway.yaml
movers:
  - {radius: 0.2, speed: 0.4, route: [[1.5, -1.75], [1.5, 1.6], [3.5, 1.6], [3.5, -1.75]], loop: true, start_delay: 8.0}
