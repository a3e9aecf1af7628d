# What the simulated robot touches (/sim/contact, latched, published when it changes). /collision is true
# whenever static_world or a mover is.
uint8 NONE=0
uint8 STATIC=1     # the world's fixed obstacles (walls, shelves, boxes the map may not have)
uint8 MOVER=2      # a mover
uint8 BOTH=3

Header header
uint8 kind           # NONE, STATIC, MOVER or BOTH
bool static_world
int32[] movers       # indices of the movers in contact (the world file's movers list, base files first); a
                     # mover's contact lasts until it is the simulator's mover_release (1 cm) from the robot
bool robot_at_rest   # the robot's footprint stood still when the contact began (turning on the spot at most):
                     # whatever touches it ran into it
