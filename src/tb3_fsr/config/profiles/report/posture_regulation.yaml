# Profile `report` (issue 15): the seed's posture regulation in waypoint mode as its code ran it (report
# sections 3.1 and 4.1.1): the book's law with k1 in omega (as that code has it; the report's text drops it),
# gains (0.2, 1.2, 0.8) on every leg and on the goal, no turn on the spot before a leg. Slow by design near a
# goal (v = k1 rho; the heading settles at -0.027 1/s): hence the long final approach. Loaded over
# controller_common.yaml and posture_regulation.yaml.
gains: {k1: 0.2, k2: 1.2, k3: 0.8}
final_gains: {k1: 0.2, k2: 1.2, k3: 0.8}
turn_first: false
final_approach_timeout: 400.0   # s
# The seed's code has no progress test; with its gains the robot creeps the last centimetres to a node at
# v = 0.2 rho (about 5 mm/s at 2.5 cm) while it turns, which the default 10 s test takes for a stall.
progress:
  timeout: 400.0        # s
