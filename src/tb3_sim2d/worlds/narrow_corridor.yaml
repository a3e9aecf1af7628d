# A corridor 0.40 m wide (the Burger is 0.21 m across) and 8 m long between two rooms, with a 90-degree
# bend and a pillar in the left room: for planner and controller tests in tight space.
name: narrow_corridor
start: [-3.0, 0.0, 0.0]
wall_thickness: 0.1
walls:
  # Left room: x -4.5..-1.5, y -1.5..1.5, open on its right side between y -0.2 and 0.2.
  - {from: [-4.55, -1.55], to: [-1.45, -1.55]}
  - {from: [-4.55, 1.55], to: [-1.45, 1.55]}
  - {from: [-4.55, -1.55], to: [-4.55, 1.55]}
  - {from: [-1.45, 1.55], to: [-1.45, 0.25]}
  - {from: [-1.45, -0.25], to: [-1.45, -1.55]}
  # Corridor, straight part: y -0.2..0.2 from x -1.5 to 2.2.
  - {from: [-1.45, 0.25], to: [2.65, 0.25]}
  - {from: [-1.45, -0.25], to: [2.15, -0.25]}
  # Bend down: x 2.2..2.6 from y -0.2 to -4.
  - {from: [2.65, 0.25], to: [2.65, -3.95]}
  - {from: [2.15, -0.25], to: [2.15, -3.95]}
  # Bottom room: x 1.0..3.8, y -6.5..-4.0, open on its top between x 2.2 and 2.6.
  - {from: [0.95, -3.95], to: [2.15, -3.95]}
  - {from: [2.65, -3.95], to: [3.85, -3.95]}
  - {from: [0.95, -6.55], to: [3.85, -6.55]}
  - {from: [0.95, -3.95], to: [0.95, -6.55]}
  - {from: [3.85, -3.95], to: [3.85, -6.55]}
circles:
  - {center: [-3.5, 0.8], radius: 0.25}
