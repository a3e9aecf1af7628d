# Size caps every node applies to what it takes from messages and files (loaded into the private namespace
# of the planner, the controllers, the simulator, the map server and the localizer; must match
# include/tb3_fsr/common/caps.h, checked by test_core).
max_plan_poses: 10000      # poses of a /plan (controllers)
max_map_cells: 16000000    # cells of a map: /map (planner), map files (map_server, simulator bitmap worlds)
