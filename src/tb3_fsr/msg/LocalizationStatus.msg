# State of the pose estimate (/localization/status, published by a localizer). The navigator aborts its goal
# with "localization lost" on LOST. Issue 13's localizer adds its match quality here.
uint8 OK=0
uint8 DEGRADED=1
uint8 LOST=2

Header header
uint8 state
string message
