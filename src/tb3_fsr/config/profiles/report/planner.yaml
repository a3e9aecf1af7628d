# Profile `report` (issue 15): the seed's planner as its code ran it (report section 4; FSR_PROJ
# mapper/src/navigate.cpp). Loaded over config/planner.yaml; docs/seed.md lists every parameter and why the
# default profile differs.
tree_size: 50              # nodes per tree before the connection phase
step: 0.8                  # m, edge length while growing
max_connect_edge: 0.8      # m, longest greedy connection edge
connections: 1             # the single connection: stop when the trees first meet
roadmap_link_radius: 0.0   # the trees and the connection edge only: A* cannot leave a branch
shortcut: false            # the A* route through the tree nodes as it is
balance: false             # the trees alternate, as the seed grows them
local_share: 0.0           # uniform samples only
improve_rounds: 0          # no informed rounds after the connection
roadmap_link_neighbours: 0 # (no links anyway)
