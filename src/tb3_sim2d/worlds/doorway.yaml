# Two rooms of 4 x 4 m side by side, joined by a 1 m door in the wall between them (x = 0, y -0.5..0.5).
# maps/doorway.yaml is its map; worlds/doorway_blocked.yaml closes the door with a box that map does not have.
name: doorway
start: [-2.0, 0.0, 0.0]
wall_thickness: 0.1

walls:
  - {from: [-4.05, -2.05], to: [4.05, -2.05]}   # outer walls, faces at x = +-4, y = +-2
  - {from: [4.05, -2.05], to: [4.05, 2.05]}
  - {from: [4.05, 2.05], to: [-4.05, 2.05]}
  - {from: [-4.05, 2.05], to: [-4.05, -2.05]}
  - {from: [0.0, -2.05], to: [0.0, -0.5]}      # the wall between the rooms, below the door
  - {from: [0.0, 0.5], to: [0.0, 2.05]}        # and above it

rectangles:
  # A table in each room, so that the rooms are not featureless for the localizer.
  - {center: [-2.8, 1.3], size: [0.6, 0.5]}
  - {center: [2.6, -1.1], size: [0.6, 0.8]}
