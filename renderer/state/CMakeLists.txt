# libribfarm_state: the graphics-state machine (to be filled in).
