# The empty room with one mover walking along y = 0 towards the robot's start (0, 0): it stops against the
# robot, 0.355 m short of its centre, 3.29 s after its start.
name: movers_room
base: ../../worlds/empty_room.yaml
movers:
  - {radius: 0.25, speed: 0.5, route: [[-2.0, 0.0], [2.0, 0.0]], loop: false}
