# One axis of a discrete command space: `count` options evenly spaced from min to max.
string name              # the space it is, e.g. "turn" (curvature, 1/m) or "speed" (m/s)
float32 min              # command value of option 0
float32 max              # command value of option count-1; must be > min
uint32 count             # >= 2
